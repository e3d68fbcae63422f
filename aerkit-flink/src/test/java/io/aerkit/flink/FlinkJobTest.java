package io.aerkit.flink;

import io.aerkit.cli.ReplayParts;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterRegistry;
import org.apache.flink.api.common.functions.RichMapFunction;
import org.apache.flink.api.common.state.CheckpointListener;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The job on a local MiniCluster writes what {@code aerkit run} writes, file for file. */
class FlinkJobTest {
    static final String CHAIN = "ba,elised";
    /** Small packets, so that a recording is many chunks and a checkpoint falls inside one. */
    static final int PACKET = 8192;

    @TempDir
    static Path tmp;
    static Path recordings;
    static Path runOut;

    @BeforeAll
    static void recordingsAndRun() throws Exception {
        recordings = Recordings.generate(tmp.resolve("rec"), 0.4);
        runOut = tmp.resolve("run");
        Recordings.aerkit("run", recordings.toString(), "--chain", CHAIN, "--out", runOut.toString(), "--jobs", "1", "--no-plots", "--packet-events", Integer.toString(PACKET));
    }

    static FlinkJob.Spec spec(Path out) throws Exception {
        String chainText = ChainFile.format(FilterRegistry.discover().chain(CHAIN, List.of()));
        return new FlinkJob.Spec(ReplayParts.expand(List.of(recordings.toString())), chainText, out, PACKET, null);
    }

    /** A MiniCluster of 2 subtasks that restarts a failed job twice at the most, checkpointing every {@code checkpointMs}. */
    static StreamExecutionEnvironment restartingEnvironment(long checkpointMs) {
        Configuration conf = new Configuration();
        conf.setString("restart-strategy.type", "fixed-delay");
        conf.setString("restart-strategy.fixed-delay.attempts", "2");
        conf.setString("restart-strategy.fixed-delay.delay", "200 ms");
        StreamExecutionEnvironment env = StreamExecutionEnvironment.createLocalEnvironment(2, conf);
        env.enableCheckpointing(checkpointMs);
        return env;
    }

    @Test
    void outputsEqualAerkitRunWithTwoSubtasks() throws Exception {
        Path out = tmp.resolve("flink2");
        StreamExecutionEnvironment env = StreamExecutionEnvironment.createLocalEnvironment(2, new Configuration());
        FlinkJob.build(env, spec(out));
        env.execute("aerkit test");
        for (String r : List.of("bar-slow.aedat4", "bar-fast.aedat4", "more/bars.aedat4")) assertTrue(Files.isRegularFile(out.resolve(r).resolve("summary.json")), r);
        assertTrue(Files.size(out.resolve("bar-fast.aedat4/segments.csv")) > 1000, "segments were written");
        Recordings.assertSameOutputs(runOut, out);
    }

    /**
     * A task fails once mid-job, after a checkpoint completed and while recordings are in
     * progress; the job restarts from that checkpoint (the chain operator restores recordings from
     * their keyed state) and the outputs are still those of aerkit run: nothing lost, nothing twice.
     */
    @Test
    void recoversFromACheckpointAfterAFailureWithTheSameOutputs() throws Exception {
        Path out = tmp.resolve("flink-failure");
        StreamExecutionEnvironment env = restartingEnvironment(150);
        FailOnce.reset();
        int restoresBefore = ChainOperator.RESTORES.get();
        int resumedBefore = ChainOperator.RESUMED.get();
        FlinkJob.build(env, spec(out), s -> s.map(new FailOnce()).name("fail once"));
        env.execute("aerkit failure test");
        assertTrue(FailOnce.FAILED.get(), "the injected failure happened");
        assertTrue(ChainOperator.RESTORES.get() > restoresBefore, "the chain operator started again from a checkpoint");
        assertTrue(ChainOperator.RESUMED.get() > resumedBefore, "a recording in progress was resumed from its keyed state");
        Recordings.assertSameOutputs(runOut, out);
    }

    /**
     * Passes chunks on, slowly until a checkpoint has completed, then fails once in the middle of
     * a recording (a batch after its first). The counters are static: the MiniCluster runs in this JVM.
     */
    static final class FailOnce extends RichMapFunction<Chunk, Chunk> implements CheckpointListener {
        static final AtomicBoolean FAILED = new AtomicBoolean();
        static final AtomicInteger COMPLETED = new AtomicInteger();

        static void reset() {
            FAILED.set(false);
            COMPLETED.set(0);
        }

        @Override
        public Chunk map(Chunk c) throws Exception {
            if (!FAILED.get()) {
                if (COMPLETED.get() > 0 && c.kind == Chunk.BATCH && c.seq >= 3) {
                    FAILED.set(true);
                    throw new IllegalStateException("injected failure at " + c.recording + " chunk " + c.seq);
                }
                Thread.sleep(20);
            }
            return c;
        }

        @Override
        public void notifyCheckpointComplete(long checkpointId) {
            COMPLETED.incrementAndGet();
        }
    }

    /**
     * A recording whose chain fails mid-way (a chunk of it damaged on the way to the chain), then a
     * checkpoint, then a task failure while its later chunks still arrive: after the restore the
     * failed recording's chain is not rebuilt from the keyed state (the state holds only that it
     * failed), its summary says "failed" once, and the other recordings' outputs are still aerkit run's.
     */
    @Test
    void aRecordingWhoseChainFailedKeepsNoChainStateAcrossARestore() throws Exception {
        Path out = tmp.resolve("flink-chain-failure");
        StreamExecutionEnvironment env = restartingEnvironment(100);
        DamageThenFail.reset();
        ChainOperator.RESUMED_RECORDINGS.clear();
        int restoresBefore = ChainOperator.RESTORES.get();
        FlinkJob.build(env, spec(out), s -> s.map(new DamageThenFail()).name("damage, then fail"));
        env.execute("aerkit chain failure test");
        assertTrue(DamageThenFail.FAILED.get(), "the task failure after the damage and a checkpoint happened");
        assertTrue(ChainOperator.RESTORES.get() > restoresBefore, "the chain operator started again from a checkpoint");
        assertFalse(ChainOperator.RESUMED_RECORDINGS.contains(DamageThenFail.DAMAGED),
                "the failed recording's chain was not rebuilt from keyed state: " + ChainOperator.RESUMED_RECORDINGS);
        String summary = Files.readString(out.resolve(DamageThenFail.DAMAGED).resolve("summary.json"));
        assertTrue(summary.contains("\"status\": \"failed\"") && summary.contains("chunk 2"), summary);
        for (String other : List.of("bar-slow.aedat4", "more/bars.aedat4")) {
            Path a = tmp.resolve("chain-failure-run").resolve(other);
            Path b = tmp.resolve("chain-failure-flink").resolve(other);
            Files.createDirectories(a.getParent());
            Files.createDirectories(b.getParent());
            copyTree(runOut.resolve(other), a);
            copyTree(out.resolve(other), b);
        }
        Recordings.assertSameOutputs(tmp.resolve("chain-failure-run"), tmp.resolve("chain-failure-flink"));
    }

    private static void copyTree(Path from, Path to) throws java.io.IOException {
        try (java.util.stream.Stream<Path> s = Files.walk(from)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) Files.createDirectories(t);
                else Files.copy(p, t);
            }
        }
    }

    /**
     * Damages chunk 2 of one recording (its chain then fails on it), and once a checkpoint taken
     * after that has completed, fails the task at that recording's next chunk; its chunks go slowly
     * until then, so that the failure comes before its end.
     */
    static final class DamageThenFail extends RichMapFunction<Chunk, Chunk>
            implements CheckpointListener, org.apache.flink.streaming.api.checkpoint.CheckpointedFunction {
        static final String DAMAGED = "bar-fast.aedat4";
        static final AtomicBoolean DAMAGE_DONE = new AtomicBoolean();
        static final java.util.concurrent.atomic.AtomicLong CHECKPOINT_AFTER = new java.util.concurrent.atomic.AtomicLong(-1);
        static final AtomicBoolean READY = new AtomicBoolean();
        static final AtomicBoolean FAILED = new AtomicBoolean();
        /** the subtask that damaged the chunk: only its own checkpoint holds the chain's failure (another subtask's barrier may pass later) */
        static final AtomicInteger DAMAGED_BY = new AtomicInteger(-1);

        static void reset() {
            DAMAGED_BY.set(-1);
            DAMAGE_DONE.set(false);
            CHECKPOINT_AFTER.set(-1);
            READY.set(false);
            FAILED.set(false);
        }

        @Override
        public Chunk map(Chunk c) throws Exception {
            if (!c.recording.equals(DAMAGED) || FAILED.get()) return c;
            if (READY.get()) {
                FAILED.set(true);
                throw new IllegalStateException("injected failure at " + c.recording + " chunk " + c.seq);
            }
            if (c.kind == Chunk.BATCH && c.seq == 2 && DAMAGE_DONE.compareAndSet(false, true)) {
                DAMAGED_BY.set(getRuntimeContext().getTaskInfo().getIndexOfThisSubtask());
                Chunk damaged = new Chunk(c.recording, c.kind, c.seq, c.timeUs, new byte[]{1, 2, 3});
                // its key as the reader gave it: a key of another subtask's key groups would fail
                // the task on the chain's state access instead of failing the recording's chain
                damaged.route = c.route;
                return damaged;
            }
            Thread.sleep(20);
            return c;
        }

        @Override
        public void snapshotState(org.apache.flink.runtime.state.FunctionSnapshotContext ctx) {
            // the damaging subtask's snapshot, on its task thread after the damaged chunk went to the chain: a
            // checkpoint that holds the failure (another subtask snapshotting the same checkpoint later
            // would see DAMAGE_DONE while the damaging subtask's part of it was taken before the damage)
            if (DAMAGE_DONE.get() && DAMAGED_BY.get() == getRuntimeContext().getTaskInfo().getIndexOfThisSubtask()) {
                CHECKPOINT_AFTER.compareAndSet(-1, ctx.getCheckpointId());
            }
        }

        @Override
        public void initializeState(org.apache.flink.runtime.state.FunctionInitializationContext ctx) { }

        @Override
        public void notifyCheckpointComplete(long checkpointId) {
            long after = CHECKPOINT_AFTER.get();
            if (after >= 0 && checkpointId >= after) READY.set(true);
        }
    }

    /**
     * A recording cut in the middle of a packet and a file no reader can open, beside a whole one:
     * the cut one's summary says "truncated" with the byte offset and the events read, the other
     * "failed" with the reader's error, as aerkit run writes them; the whole one is unaffected.
     */
    @Test
    void truncatedAndUnreadableRecordingsGetTheSummariesAerkitRunWrites() throws Exception {
        Path dir = Files.createDirectories(tmp.resolve("damaged"));
        byte[] whole = Files.readAllBytes(recordings.resolve("bar-fast.aedat4"));
        Files.write(dir.resolve("whole.aedat4"), whole);
        Files.write(dir.resolve("cut.aedat4"), java.util.Arrays.copyOf(whole, whole.length / 2 + 17));
        Files.writeString(dir.resolve("junk.aedat4"), "not a recording at all\n");
        Path run = tmp.resolve("damaged-run");
        Recordings.aerkitExits(1, "run", dir.toString(), "--chain", CHAIN, "--out", run.toString(), "--jobs", "1", "--no-plots",
                "--packet-events", Integer.toString(PACKET));
        Path out = tmp.resolve("damaged-flink");
        String chainText = ChainFile.format(FilterRegistry.discover().chain(CHAIN, List.of()));
        StreamExecutionEnvironment env = StreamExecutionEnvironment.createLocalEnvironment(1, new Configuration());
        FlinkJob.build(env, new FlinkJob.Spec(ReplayParts.expand(List.of(dir.toString())), chainText, out, PACKET, null));
        env.execute("aerkit damaged recordings");
        Recordings.assertSameOutputs(run, out);
        String cut = Files.readString(out.resolve("cut.aedat4/summary.json"));
        String junk = Files.readString(out.resolve("junk.aedat4/summary.json"));
        assertTrue(cut.contains("\"truncated\"") && cut.contains("\"offset\""), cut);
        assertTrue(junk.contains("\"failed\"") && junk.contains("junk.aedat4"), junk);
    }
}
