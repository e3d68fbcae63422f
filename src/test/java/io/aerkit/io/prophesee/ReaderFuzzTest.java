package io.aerkit.io.prophesee;

import io.aerkit.event.Batch;
import io.aerkit.io.FormatProvider;
import io.aerkit.io.Formats;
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
import java.util.Arrays;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated real files (bytes flipped, ranges overwritten, cut, duplicated; seeded) must give events
 * or a {@link RecordingFormatException}, nothing else, within a time limit, in batches no larger
 * than asked for. The text readers are fuzzed the same way on a file the CSV writer produced.
 */
class ReaderFuzzTest {
    private static final int MAX_EVENTS = 4096;
    private static final byte[][] SEEDS = new byte[5][];
    private static final String[] FORMATS = {"EVT2", "EVT3", "DAT", "CSV", "ECD"};
    private Path work;

    private static synchronized byte[] seed(int which) {
        if (SEEDS[which] == null) {
            try {
                SEEDS[which] = switch (which) {
                    case 0 -> prefix("real/faery_evt2.raw", 40_000);
                    case 1 -> prefix("real/expelliarmus_evt3_sample.raw", 40_000);
                    case 2 -> prefix("conformance/faery_davis346_20k.dat", 40_000);
                    case 3 -> ("# aerkit CSV 1\n# width=346 height=260 camera=DAVIS346\nt_us,x,y,p\n"
                            + "1633953690975950,218,15,1\n1633953690975950,306,76,1\n1633953690975954,178,73,0\n"
                            + "1633953690975960,12,259,1\n-5,0,0,0\n").getBytes();
                    default -> "0.003811000 96 133 0\n0.003820001 127 171 1\n1.000000 5 6 1\n2.5 7 8 0\n".getBytes();
                };
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return SEEDS[which];
    }

    private static byte[] prefix(String file, int n) throws IOException {
        byte[] all = Files.readAllBytes(TestData.file(file));
        return Arrays.copyOf(all, Math.min(n, all.length));
    }

    @Provide
    Arbitrary<Long> seeds() { return Arbitraries.longs(); }

    @Property(tries = 60, seed = "20261213")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void evt2(@ForAll("seeds") long s) throws Exception { fuzz(0, s); }

    @Property(tries = 60, seed = "20261214")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void evt3(@ForAll("seeds") long s) throws Exception { fuzz(1, s); }

    @Property(tries = 60, seed = "20261215")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void dat(@ForAll("seeds") long s) throws Exception { fuzz(2, s); }

    @Property(tries = 60, seed = "20261216")
    void csv(@ForAll("seeds") long s) throws Exception { fuzz(3, s); }

    @Property(tries = 60, seed = "20261217")
    void ecd(@ForAll("seeds") long s) throws Exception { fuzz(4, s); }

    private void fuzz(int which, long s) throws Exception {
        byte[] data = mutate(seed(which), new Random(s));
        if (work == null) work = Files.createTempDirectory("aerkit-fuzz");
        Path f = which == 4 ? work.resolve("events.txt") : work.resolve("f" + which);
        Files.write(f, data);
        FormatProvider p = Formats.byName(FORMATS[which]);
        // the only exception a reader may throw for bad content is a format error hiding no bug of aerkit's
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> io.aerkit.io.FuzzOracle.readOrCleanError(p, f, MAX_EVENTS, 1000, false));
    }

    @AfterProperty
    void cleanUp() throws IOException {
        if (work == null) return;
        try (var files = Files.list(work)) {
            for (Path p : (Iterable<Path>) files::iterator) Files.delete(p);
        }
        Files.delete(work);
        work = null;
    }

    /** One to eight mutations of a copy of {@code src} ({@link io.aerkit.io.FuzzMutations#mutate}). */
    static byte[] mutate(byte[] src, Random r) { return io.aerkit.io.FuzzMutations.mutate(src, r); }
}
