package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Comparator;
import java.util.Random;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated real and conformance files (bit flips, truncation, overwritten runs, seeded): the reader
 * throws nothing but RecordingFormatException, never hangs, and never decodes more than the data
 * can hold (memory bounded by the packet size).
 */
class Aedat4FuzzTest {
    private static final String[] FILES = {"real/tonic_sample.aedat4", "conformance/dvp_synth_davis346_none.aedat4",
            "conformance/dvp_synth_davis346_lz4.aedat4", "conformance/dvp_synth_davis346_zstd.aedat4",
            "conformance/faery_davis346_20k_lz4.aedat4"};
    private static byte[][] originals;
    private static Path dir;

    @BeforeContainer
    static void load() throws IOException {
        if (!Recorded.dataPresent()) return;
        originals = new byte[FILES.length][];
        for (int i = 0; i < FILES.length; i++) originals[i] = Files.readAllBytes(Recorded.DATA.resolve(FILES[i]));
        dir = Files.createTempDirectory("aedat4fuzz");
    }

    @AfterContainer
    static void clean() throws IOException {
        if (dir == null) return;
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        }
    }

    @Provide
    Arbitrary<Integer> fileIndex() { return Arbitraries.integers().between(0, FILES.length - 1); }

    @Property(tries = 250, seed = "20261213")
    void mutatedFilesFailCleanly(@ForAll("fileIndex") int file, @ForAll long seed) throws IOException {
        if (originals == null) return; // ../shared/data absent: nothing to mutate
        byte[] b = mutate(originals[file], new Random(seed));
        Path p = dir.resolve("m.aedat4");
        Files.write(p, b);
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            long events = 0;
            try (Aedat4Reader r = new Aedat4Reader(p, ReadOptions.byCount(4096))) {
                Batch batch = new Batch();
                while (r.read(batch)) events += batch.events().size();
            } catch (RecordingFormatException e) {
                assertTrue(e.getMessage().startsWith(p.toString()), e.getMessage());
            }
            // an event takes 16 bytes uncompressed: LZ4 cannot expand beyond ~255x, ZSTD far less for real data
            assertTrue(events <= (long) b.length * 256 / 16 + 1, "decoded " + events + " events from " + b.length + " bytes");
        }, () -> FILES[file] + " mutated with seed " + seed);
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
