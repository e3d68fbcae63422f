package io.aerkit.io.prophesee;

import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Seeking by time lands on the first event at or after the target, forwards and backwards. */
class PropheseeSeekTest {
    @TempDir Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"real/faery_evt2.raw", "real/expelliarmus_evt3_sample.raw", "real/expelliarmus_evt2_sample.raw",
            "real/tonic_sample_ncars.dat"})
    void seekMatchesTheFullRead(String file) throws Exception {
        checkSeeks(TestData.file(file));
    }

    /** Files of several MiB have many checkpoints; every format, with its decoder state restored. */
    @ParameterizedTest
    @CsvSource({"evt2, conformance/faery_davis346_20k.evt2.raw, 320", "evt3, conformance/faery_davis346_20k.evt3.raw, 5",
            "dat, conformance/faery_davis346_20k.dat, 20000"})
    void seekInTiledFiles(String kind, String file, String step) throws Exception {
        Path tiled = dir.resolve("tiled." + kind);
        TileForBench.main(new String[] {kind, TestData.file(file).toString(), tiled.toString(), "60", step});
        checkSeeks(tiled);
    }

    private static void checkSeeks(Path p) throws Exception {
        EventPacket all;
        try (RecordingReader r = Formats.open(p)) {
            all = TestData.readAll(r);
        }
        long t0 = all.firstTimestamp();
        long t1 = all.lastTimestamp();
        try (RecordingReader r = Formats.open(p, ReadOptions.byCount(5000))) {
            assertTrue(r.canSeek());
            // far target first (indexes forward), then back to earlier ones
            for (double frac : new double[] {0.9, 0.1, 0.5, 0.0, 1.0}) {
                long target = t0 + (long) ((t1 - t0) * frac);
                r.seek(target);
                int expectedFirst = all.lowerBound(target);
                EventPacket rest = TestData.readAll(r);
                assertEquals(all.size() - expectedFirst, rest.size(), "events after seek to " + target);
                assertTrue(all.slice(expectedFirst, all.size()).contentEquals(rest), "content after seek to " + target);
            }
        }
    }
}
