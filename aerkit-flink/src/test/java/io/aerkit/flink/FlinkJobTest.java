package io.aerkit.flink;

import io.aerkit.cli.ReplayParts;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterRegistry;
import io.aerkit.io.ReadOptions;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** The job on a local MiniCluster writes what {@code aerkit run} writes, file for file. */
class FlinkJobTest {
    static final String CHAIN = "ba,elised";

    @TempDir
    static Path tmp;
    static Path recordings;
    static Path runOut;

    @BeforeAll
    static void recordingsAndRun() throws Exception {
        recordings = Recordings.generate(tmp.resolve("rec"), 0.6);
        runOut = tmp.resolve("run");
        Recordings.aerkit("run", recordings.toString(), "--chain", CHAIN, "--out", runOut.toString(), "--jobs", "1", "--no-plots");
    }

    static FlinkJob.Spec spec(Path out) throws Exception {
        String chainText = ChainFile.format(FilterRegistry.discover().chain(CHAIN, List.of()));
        return new FlinkJob.Spec(ReplayParts.expand(List.of(recordings.toString())), chainText, out, ReadOptions.DEFAULT.maxEvents(), null);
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
}
