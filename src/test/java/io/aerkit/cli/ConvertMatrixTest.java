package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.aedat2.Aedat2Quantisation;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

/**
 * {@code aerkit convert} from generator output to every writable format and back to AEDAT 4.0. The
 * recording starts the way DAVIS recordings often do: IMU samples and a frame before the first
 * event, stored (one packet per stream, events first) so that they reach the writer in a later
 * batch than events that are later than them. Events come back exactly from every format; frames
 * and IMU samples from the formats that hold them, with their times exact and their values as
 * each format keeps them.
 */
class ConvertMatrixTest {
    @TempDir static Path dir;
    static Path source;
    static Batch orig;

    @BeforeAll
    static void simulate() throws IOException {
        source = dir.resolve("lead.aedat4");
        CliTest.Out s = CliTest.cli("simulate", "marker", "--out", source.toString(), "--size", "240x180", "--duration", "0.2",
                "--set", "sim.noiseRateHz=0", "--set", "sim.batchUs=200000", "--set", "sim.accelNoiseG=2.5", "--set", "sim.gyroNoiseDegPerS=350");
        assertEquals(0, s.code(), s.err());
        orig = readAll(source);
        long firstEvent = orig.events().firstTimestamp();
        assertTrue(orig.imu().t(0) < firstEvent && orig.frames().get(0).exposureStartUs() < firstEvent,
                "IMU and a frame must precede the first event at " + firstEvent);
    }

    static Batch readAll(Path p) throws IOException {
        Batch acc = new Batch();
        try (RecordingReader r = Formats.open(p, ReadOptions.byCount(1 << 14))) {
            Batch b = new Batch();
            while (r.read(b)) {
                acc.events().addAll(b.events());
                acc.frames().addAll(b.frames());
                acc.imu().addAll(b.imu());
                acc.triggers().addAll(b.triggers());
            }
            assertEquals(0, r.dropped().total(), p + ": " + r.dropped());
        }
        return acc;
    }

    /** What each format keeps of frames and IMU samples. */
    enum Keeps { ALL, QUANTISED, FRAME_TIMES_AND_PIXELS, EVENTS_ONLY }

    @ParameterizedTest(name = "{0} {1}")
    @CsvSource({
        "AEDAT4.0, NONE,      m.aedat4, ALL",
        "AEDAT4.0, LZ4,       m.aedat4, ALL",
        "AEDAT4.0, LZ4_HIGH,  m.aedat4, ALL",
        "AEDAT4.0, ZSTD,      m.aedat4, ALL",
        "AEDAT4.0, ZSTD_HIGH, m.aedat4, ALL",
        "AEDAT2.0, -,         m.aedat,  QUANTISED",
        "ECD,      -,         m-ecd,    FRAME_TIMES_AND_PIXELS",
        "CSV,      -,         m.csv,    EVENTS_ONLY"})
    void convertsToTheFormatAndBack(String format, String compression, String name, Keeps keeps) throws IOException {
        Path out = dir.resolve(format + "-" + compression + "-" + name);
        CliTest.Out c = compression.equals("-")
                ? CliTest.cli("convert", source.toString(), out.toString(), "--format", format)
                : CliTest.cli("convert", source.toString(), out.toString(), "--format", format, "--compression", compression);
        assertEquals(0, c.code(), c.err());
        Path back = dir.resolve(format + "-" + compression + "-back.aedat4");
        CliTest.Out b = CliTest.cli("convert", out.toString(), back.toString());
        assertEquals(0, b.code(), b.err());

        Batch direct = readAll(out);
        Batch again = readAll(back);
        for (Batch got : new Batch[]{direct, again}) {
            assertTrue(orig.events().contentEquals(got.events()), format + ": events");
            switch (keeps) {
                case ALL -> {
                    assertEquals(orig.frames().size(), got.frames().size());
                    for (int i = 0; i < orig.frames().size(); i++) assertFrame(orig.frames().get(i), got.frames().get(i), true, 0);
                    assertTrue(orig.imu().contentEquals(got.imu()), format + ": IMU");
                }
                case QUANTISED -> {
                    assertEquals(orig.frames().size(), got.frames().size());
                    for (int i = 0; i < orig.frames().size(); i++) assertFrame(orig.frames().get(i), got.frames().get(i), true, 8);
                    Aedat2Quantisation.assertKept(orig.imu(), got.imu());
                }
                case FRAME_TIMES_AND_PIXELS -> {
                    assertEquals(orig.frames().size(), got.frames().size());
                    for (int i = 0; i < orig.frames().size(); i++) assertFrame(orig.frames().get(i), got.frames().get(i), false, 0);
                    assertEquals(orig.imu().size(), got.imu().size());
                    for (int i = 0; i < orig.imu().size(); i++) {
                        assertEquals(orig.imu().t(i), got.imu().t(i));
                        assertEquals(orig.imu().az(i), got.imu().az(i), 1e-5f);
                        assertEquals(orig.imu().gy(i), got.imu().gy(i), 1e-4f);
                    }
                    assertTrue(c.out().contains("cannot hold"), c.out());
                }
                case EVENTS_ONLY -> {
                    assertEquals(0, got.frames().size());
                    assertEquals(0, got.imu().size());
                    assertTrue(c.out().contains("cannot hold") && c.out().contains("frames=" + orig.frames().size())
                            && c.out().contains("imu=" + orig.imu().size()), c.out());
                }
            }
        }
    }

    /** Same time (and exposure when kept); pixels equal once widened to 16 bits (shift: low bits lost). */
    static void assertFrame(Frame e, Frame a, boolean exposure, int shift) {
        assertEquals(e.timestampUs(), a.timestampUs(), "frame time");
        if (exposure) {
            assertEquals(e.exposureStartUs(), a.exposureStartUs(), "exposure start");
            assertEquals(e.exposureEndUs(), a.exposureEndUs(), "exposure end");
        }
        for (int y = 0; y < e.height(); y++) for (int x = 0; x < e.width(); x++) {
            int ev = (e.bitsPerSample() == 8 ? e.sample(x, y, 0) << 8 : e.sample(x, y, 0)) >> shift;
            int av = (a.bitsPerSample() == 8 ? a.sample(x, y, 0) << 8 : a.sample(x, y, 0)) >> shift;
            if (ev != av) fail("frame at " + e.timestampUs() + ", pixel (" + x + ", " + y + "): " + ev + " vs " + av);
        }
    }
}
