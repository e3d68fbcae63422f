package io.aerkit.flink;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.Json;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.aedat4.Compression;
import io.aerkit.io.dvnet.DvAddress;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterRegistry;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A live DV network stream as the job's source: aerkit's own server sends a generator recording
 * (in packets of 5000 events, unlike the file's 65,536) to the job's reader; the camera's folder
 * holds the segments {@code aerkit run} finds in the file, and its summary the same counts.
 */
class DvStreamSourceTest {
    @TempDir
    Path tmp;

    @Test
    void aStreamGivesTheFilesResults() throws Exception {
        Path file = tmp.resolve("bar.aedat4");
        Recordings.aerkit("simulate", "rotating-bar", "--out", file.toString(), "--truth", tmp.resolve("bar.json").toString(), "--duration", "0.3");
        Path fromFile = tmp.resolve("file");
        Recordings.aerkit("run", "--input", file.toString(), "--chain", FlinkJobTest.CHAIN, "--out", fromFile.toString(), "--no-plots", "-q");

        List<Batch> batches = new ArrayList<>();
        SensorGeometry g;
        try (RecordingReader r = Formats.open(file, ReadOptions.byCount(5000))) {
            g = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) {
                batches.add(b);
                b = new Batch();
            }
        }
        DvStreamServer server = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, g, Compression.LZ4);
        String address = server.address().toString();
        Thread feed = new Thread(() -> {
            try {
                long deadline = System.nanoTime() + 60_000_000_000L;
                while (server.clientCount() < 1 && System.nanoTime() < deadline) Thread.sleep(5);
                for (Batch b : batches) server.send(b, b.events());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } finally {
                server.close(10_000);
            }
        }, "dv-feed");
        feed.start();

        Path out = tmp.resolve("flink");
        String chainText = ChainFile.format(FilterRegistry.discover().chain(FlinkJobTest.CHAIN, List.of()));
        StreamExecutionEnvironment env = StreamExecutionEnvironment.createLocalEnvironment(1, new Configuration());
        FlinkJob.build(env, new FlinkJob.Spec(List.of(), List.of(address), 0, chainText, out, 65536, null));
        env.execute("aerkit live test");
        feed.join();

        Path camera = out.resolve(RecordingSource.folderName(address));
        assertArrayEquals(Files.readAllBytes(fromFile.resolve("segments.csv")), Files.readAllBytes(camera.resolve("segments.csv")));
        Map<?, ?> a = (Map<?, ?>) Json.parse(Files.readString(fromFile.resolve("summary.json")));
        Map<?, ?> b = (Map<?, ?>) Json.parse(Files.readString(camera.resolve("summary.json")));
        for (String k : List.of("status", "events", "events_out", "t_first_us", "t_last_us")) assertEquals(a.get(k), b.get(k), k);
        assertEquals("DV-NET", b.get("format"));
        assertEquals(address, b.get("input"));
        assertTrue(((Number) b.get("events")).longValue() > 10_000, "events came: " + b.get("events"));
    }

    /**
     * A camera that sends a few packets and then stalls (its connection open, nothing sent): the
     * job still completes checkpoints (the stream is read off the task's thread, so the barriers
     * pass) and cancels promptly.
     */
    @Test
    void aStalledCameraHoldsBackNeitherCheckpointsNorCancellation() throws Exception {
        DvStreamServer server = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, LiveReaderTest.SENSOR, Compression.NONE);
        String address = server.address().toString();
        org.apache.flink.core.execution.JobClient job = null;
        try {
            String chainText = ChainFile.format(FilterRegistry.discover().chain(FlinkJobTest.CHAIN, List.of()));
            StreamExecutionEnvironment env = StreamExecutionEnvironment.createLocalEnvironment(1, new Configuration());
            env.enableCheckpointing(100);
            Checkpoints.reset();
            // a stall is a lost connection only after 60 s: the camera stays silent, the stream open, all through the test
            io.aerkit.io.dvnet.LiveOptions live = io.aerkit.io.dvnet.LiveOptions.DEFAULT.withReconnectSeconds(0).withStallSeconds(60);
            FlinkJob.Spec spec = new FlinkJob.Spec(List.of(), List.of(address), live, chainText, tmp.resolve("stalled"), 65536, null);
            FlinkJob.build(env, spec,
                    s -> s.map(new Checkpoints()).name("count checkpoints"));
            job = env.executeAsync("aerkit stalled camera");
            LiveReaderTest.await(() -> server.clientCount() == 1, "the job's connection");
            for (int i = 0; i < 3; i++) LiveReaderTest.send(server, i * 1000L, 1000);
            LiveReaderTest.await(() -> Checkpoints.CHUNKS.get() >= 2, "the header and a batch through the job");
            int completed = Checkpoints.COMPLETED.get();
            // the camera is silent now: checkpoints go on
            LiveReaderTest.await(() -> Checkpoints.COMPLETED.get() >= completed + 3, "3 checkpoints completed while the camera is silent");
            assertEquals(org.apache.flink.api.common.JobStatus.RUNNING, job.getJobStatus().get(), "the job runs, waiting for the camera");
            long t0 = System.nanoTime();
            job.cancel().get(10, java.util.concurrent.TimeUnit.SECONDS);
            org.apache.flink.core.execution.JobClient j = job;
            // the terminal status as the poll saw it: once the job has ended, its local MiniCluster
            // shuts down and answers no more questions
            java.util.concurrent.atomic.AtomicReference<org.apache.flink.api.common.JobStatus> last = new java.util.concurrent.atomic.AtomicReference<>();
            LiveReaderTest.await(() -> {
                try {
                    last.set(j.getJobStatus().get());
                    return last.get().isGloballyTerminalState();
                } catch (Exception e) {
                    throw new AssertionError(e);
                }
            }, "the job cancelled");
            double seconds = (System.nanoTime() - t0) / 1e9;
            assertEquals(org.apache.flink.api.common.JobStatus.CANCELED, last.get());
            assertTrue(seconds < 5, "cancelled in " + seconds + " s");
            job = null;
        } finally {
            if (job != null) {
                // the job may have ended already (and its MiniCluster with it): the test's own failure is what counts
                try {
                    job.cancel().get(10, java.util.concurrent.TimeUnit.SECONDS);
                } catch (Exception | Error ignored) {
                    // nothing left to cancel
                }
            }
            server.close(0);
        }
    }

    /** Passes chunks on; counts them and the checkpoints completed (static: the MiniCluster runs in this JVM). */
    static final class Checkpoints extends org.apache.flink.api.common.functions.RichMapFunction<io.aerkit.flink.Chunk, io.aerkit.flink.Chunk>
            implements org.apache.flink.api.common.state.CheckpointListener {
        static final java.util.concurrent.atomic.AtomicInteger COMPLETED = new java.util.concurrent.atomic.AtomicInteger();
        static final java.util.concurrent.atomic.AtomicInteger CHUNKS = new java.util.concurrent.atomic.AtomicInteger();

        static void reset() {
            COMPLETED.set(0);
            CHUNKS.set(0);
        }

        @Override
        public io.aerkit.flink.Chunk map(io.aerkit.flink.Chunk c) {
            CHUNKS.incrementAndGet();
            return c;
        }

        @Override
        public void notifyCheckpointComplete(long id) {
            COMPLETED.incrementAndGet();
        }
    }
}
