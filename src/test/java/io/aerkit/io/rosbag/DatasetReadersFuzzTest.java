package io.aerkit.io.rosbag;

import io.aerkit.event.Batch;
import io.aerkit.io.FormatProvider;
import io.aerkit.io.Formats;
import io.aerkit.io.FuzzMutations;
import io.aerkit.io.FuzzOracle;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterProperty;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Random;
import java.util.concurrent.atomic.AtomicLong;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The ROS 1, ROS 2 (.db3, MCAP) and HDF5 readers on mutated conformance files (bytes flipped,
 * ranges overwritten, cut, duplicated; seeded), as the other readers are fuzzed: events or a
 * {@link RecordingFormatException} that names the file and hides no decoding bug of aerkit's
 * ({@link FuzzOracle}), nothing else, within a time limit, in batches no larger than asked for.
 */
class DatasetReadersFuzzTest {
    private static final int MAX_EVENTS = 4096;
    private static final String[][] SEEDS = {
        // file, format, extension of the mutated copy
        {"conformance/datasets/rosbag1_davis346_none.bag", "ROSBAG1", ".bag"},
        {"conformance/datasets/rosbag1_davis346_lz4.bag", "ROSBAG1", ".bag"},
        {"conformance/datasets/rosbag1_evt3_packets.bag", "ROSBAG1", ".bag"},
        {"conformance/datasets/rosbag2_davis346_mcap/rosbag2_davis346_mcap.mcap", "ROSBAG2", ".mcap"},
        {"conformance/datasets/rosbag2_davis346_sqlite3/rosbag2_davis346_sqlite3.db3", "ROSBAG2", ".db3"},
        {"conformance/datasets/dsec_layout_davis346_gzip.h5", "HDF5", ".h5"},
        {"conformance/datasets/dsec_layout_davis346_blosc_zstd.h5", "HDF5", ".h5"},
    };
    private static final byte[][] BYTES = new byte[SEEDS.length][];
    private static final AtomicLong ERRORS = new AtomicLong();
    private Path work;

    private static synchronized byte[] seed(int which) {
        if (BYTES[which] == null) {
            try {
                BYTES[which] = Files.readAllBytes(TestData.file(SEEDS[which][0]));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return BYTES[which];
    }

    @Provide
    Arbitrary<Long> seeds() { return Arbitraries.longs(); }

    @Property(tries = 40, seed = "20261224")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void ros1None(@ForAll("seeds") long s) throws Exception { fuzz(0, s); }

    @Property(tries = 30, seed = "20261225")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void ros1Lz4(@ForAll("seeds") long s) throws Exception { fuzz(1, s); }

    @Property(tries = 40, seed = "20261226")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void ros1Evt3Packets(@ForAll("seeds") long s) throws Exception { fuzz(2, s); }

    @Property(tries = 40, seed = "20261227")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void ros2Mcap(@ForAll("seeds") long s) throws Exception { fuzz(3, s); }

    @Property(tries = 30, seed = "20261228")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void ros2Sqlite(@ForAll("seeds") long s) throws Exception { fuzz(4, s); }

    @Property(tries = 40, seed = "20261229")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void hdf5Gzip(@ForAll("seeds") long s) throws Exception { fuzz(5, s); }

    @Property(tries = 40, seed = "20261230")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void hdf5Blosc(@ForAll("seeds") long s) throws Exception { fuzz(6, s); }

    private void fuzz(int which, long s) throws Exception {
        byte[] data = FuzzMutations.mutate(seed(which), new Random(s));
        if (work == null) work = Files.createTempDirectory("aerkit-fuzz-datasets");
        Path f = work.resolve("f" + which + SEEDS[which][2]);
        Files.write(f, data);
        FormatProvider p = Formats.byName(SEEDS[which][1]);
        assertTimeoutPreemptively(Duration.ofSeconds(20), () -> {
            if (FuzzOracle.readOrCleanError(p, f, MAX_EVENTS, 1633953691000000L, true)) ERRORS.incrementAndGet();
        });
    }

    @AfterProperty
    void cleanUp() throws IOException {
        System.out.println("DatasetReadersFuzzTest: " + ERRORS.getAndSet(0) + " tries ended in a format error");
        if (work == null) return;
        try (var files = Files.list(work)) {
            for (Path q : (Iterable<Path>) files::iterator) Files.delete(q);
        }
        Files.delete(work);
        work = null;
    }
}
