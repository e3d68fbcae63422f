package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.FuzzOracle;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.TestData;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated real and conformance files (bit flips, truncation, overwritten runs, seeded): the reader
 * throws nothing but a RecordingFormatException naming the file, which hides no IndexOutOfBounds-
 * or IllegalArgumentException of aerkit's own decoding ({@link FuzzOracle}); it never hangs, never
 * decodes more events than the data can hold, and allocates a bounded amount whatever the sizes in
 * the file say.
 *
 * <p>Allocation is measured as {@code LegacyFuzzTest} does, per thread, over every thread that
 * decodes: the AEDAT 4.0 reader decodes on its lanes (its own thread, and with {@code aedat4.lanes=2}
 * a background thread of the shared pool named {@code aerkit-aedat4-lane}), so the bytes allocated
 * by the reading thread and by every lane thread alive at the end are summed (a pool thread idles
 * 30 s before it ends, far longer than a try). Half the tries run with {@code aedat4.lanes=1},
 * where the reading thread does everything, so the measure cannot miss a thread there.
 */
@AddLifecycleHook(TestData.SkipWithoutSharedData.class)
class Aedat4FuzzTest {
    private static final String[] FILES = {"real/tonic_sample.aedat4", "conformance/dvp_synth_davis346_none.aedat4",
            "conformance/dvp_synth_davis346_lz4.aedat4", "conformance/dvp_synth_davis346_zstd.aedat4",
            "conformance/faery_davis346_20k_lz4.aedat4"};
    /**
     * Bound on the bytes one read of a mutated file allocates. The reader's parts, buffers and a
     * decoded batch take a few MiB for these files; a size field it trusted could ask for up to
     * Codec.MAX_PACKET_BYTES per packet, which this bound would catch.
     */
    static final long MAX_ALLOCATED = 64L << 20;
    static final String LANE_THREAD = LaneWorkers.THREAD_NAME;
    private static byte[][] originals;
    private static Path dir;
    private static long maxSeen;
    /** Format errors seen, and those of them converted from a runtime exception (the oracle's cases). */
    private static int errors, converted;

    @BeforeContainer
    static void load() throws IOException {
        if (!Recorded.dataPresent()) return; // the class is skipped (SkipWithoutSharedData)
        originals = new byte[FILES.length][];
        for (int i = 0; i < FILES.length; i++) originals[i] = Files.readAllBytes(Recorded.DATA.resolve(FILES[i]));
        dir = Files.createTempDirectory("aedat4fuzz");
    }

    @AfterContainer
    static void clean() throws IOException {
        if (dir == null) return;
        System.out.println("Aedat4FuzzTest: " + errors + " format errors, " + converted + " of them converted from a runtime exception"
                + " (the oracle checked where it was thrown); at most " + maxSeen + " bytes allocated by one read (bound " + MAX_ALLOCATED + ")");
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        }
    }

    @Provide
    Arbitrary<Integer> fileIndex() { return Arbitraries.integers().between(0, FILES.length - 1); }

    @Property(tries = 250, seed = "20261213")
    void mutatedFilesFailCleanly(@ForAll("fileIndex") int file, @ForAll long seed) throws IOException {
        byte[] b = mutate(originals[file], new Random(seed));
        Path p = dir.resolve("m.aedat4");
        Files.write(p, b);
        String lanes = (seed & 1) == 0 ? "1" : "2";
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            long events = 0;
            Allocation alloc = new Allocation();
            try (Aedat4Reader r = new Aedat4Reader(p, ReadOptions.byCount(4096).withFormatOptions(Map.of("aedat4.lanes", lanes)))) {
                Batch batch = new Batch();
                while (r.read(batch)) events += batch.events().size();
            } catch (RecordingFormatException e) {
                synchronized (Aedat4FuzzTest.class) {
                    errors++;
                    if (e.getCause() instanceof RuntimeException) converted++;
                }
                FuzzOracle.assertCleanFormatError(e, p);
            }
            long used = alloc.used();
            synchronized (Aedat4FuzzTest.class) { maxSeen = Math.max(maxSeen, used); }
            assertTrue(used < MAX_ALLOCATED, "allocated " + used + " bytes (lanes " + lanes + ")");
            // an event takes 16 bytes uncompressed: LZ4 cannot expand beyond ~255x, ZSTD far less for real data
            assertTrue(events <= (long) b.length * 256 / 16 + 1, "decoded " + events + " events from " + b.length + " bytes");
        }, () -> FILES[file] + " mutated with seed " + seed + ", lanes " + lanes);
    }

    /** Bytes allocated since construction by this thread and the lane threads (see the class comment). */
    static final class Allocation {
        private final com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        private final long self = Thread.currentThread().getId();
        private final Map<Long, Long> before = new HashMap<>();

        Allocation() {
            for (Thread t : laneThreads()) before.put(t.getId(), mx.getThreadAllocatedBytes(t.getId()));
            before.put(self, mx.getThreadAllocatedBytes(self));
        }

        long used() {
            long sum = mx.getThreadAllocatedBytes(self) - before.get(self);
            for (Thread t : laneThreads()) {
                long now = mx.getThreadAllocatedBytes(t.getId());
                if (now >= 0) sum += now - before.getOrDefault(t.getId(), 0L);
            }
            return sum;
        }

        static List<Thread> laneThreads() {
            List<Thread> l = new ArrayList<>();
            for (Thread t : Thread.getAllStackTraces().keySet()) if (t.getName().equals(LANE_THREAD)) l.add(t);
            return l;
        }
    }

    /** One to three mutations: bit flips, a truncation, or a run of random or 0xFF bytes. */
    static byte[] mutate(byte[] src, Random rnd) {
        byte[] b = src.clone();
        int len = b.length;
        int n = 1 + rnd.nextInt(3);
        for (int m = 0; m < n; m++) {
            switch (rnd.nextInt(4)) {
                case 0 -> {
                    for (int k = 1 + rnd.nextInt(8); k > 0; k--) {
                        int i = biasedOffset(rnd, len);
                        b[i] ^= (byte) (1 << rnd.nextInt(8));
                    }
                }
                case 1 -> len = 1 + rnd.nextInt(len);
                case 2 -> {
                    int i = biasedOffset(rnd, len);
                    for (int k = rnd.nextInt(16); k >= 0 && i + k < len; k--) b[i + k] = (byte) rnd.nextInt(256);
                }
                default -> {
                    int i = biasedOffset(rnd, len);
                    for (int k = 0; k < 4 && i + k < len; k++) b[i + k] = (byte) 0xFF;
                }
            }
        }
        return len == b.length ? b : java.util.Arrays.copyOf(b, len);
    }

    /** Offsets favour the header and the first packets, where the structure is. */
    private static int biasedOffset(Random rnd, int len) {
        return rnd.nextBoolean() ? rnd.nextInt(Math.min(len, 4096)) : rnd.nextInt(len);
    }
}
