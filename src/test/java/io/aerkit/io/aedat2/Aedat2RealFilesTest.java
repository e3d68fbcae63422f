package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The real jAER files of ../shared/data/real against the values in MANIFEST.md. */
class Aedat2RealFilesTest {
    static final Path REAL = Path.of("../shared/data/real");

    static Path real(String name) {
        assumeTrue(Files.isDirectory(REAL), "skipped: ../shared/data is absent");
        return REAL.resolve(name);
    }

    /** Totals over a whole file. */
    record Summary(long events, long on, long tFirst, long tLast, int xMax, int yMax, boolean monotonic,
                   long triggers, long frames, long imu) { }

    static Summary summarize(RecordingReader r) throws IOException {
        Batch b = new Batch();
        long n = 0, on = 0, first = Long.MAX_VALUE, last = Long.MIN_VALUE, trig = 0, fr = 0, imu = 0;
        int xMax = -1, yMax = -1;
        boolean mono = true;
        while (r.read(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) {
                long t = e.t(i);
                if (t < last) mono = false;
                first = Math.min(first, t);
                last = Math.max(last, t);
                xMax = Math.max(xMax, e.x(i));
                yMax = Math.max(yMax, e.y(i));
            }
            n += e.size();
            on += e.countOn();
            trig += b.triggers().size();
            fr += b.frames().size();
            imu += b.imu().size();
        }
        return new Summary(n, on, first, last, xMax, yMax, mono, trig, fr, imu);
    }

    @ParameterizedTest
    @CsvSource({
        "dvs128_moving_dark_box_aedat2.aedat, AEDAT2.0, 489834, 246923, 946459683, 986269729, 127, 127",
        "dvs128_tmpdiff_2007_aedat1.dat,      AEDAT1.0, 121270, 49059,  679877510, 701768090, 127, 127",
        "dvs128_grasp_2007_aedat1.dat,        AEDAT1.0, 48100,  18729,  150978470, 151454560, 126, 127",
    })
    void realFileMatchesManifest(String file, String format, long events, long on, long tFirst, long tLast,
                                 int xRawMax, int yRawMax) throws IOException {
        Path p = real(file);
        assertEquals(format, Formats.detect(p).name());
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.byCount(10_000), Aedat2Options.RAW)) {
            assertEquals(format, r.format());
            assertEquals(216, r.header().bytes());
            assertEquals(JaerChip.DVS128, r.chip());
            Summary s = summarize(r);
            assertEquals(new Summary(events, on, tFirst, tLast, xRawMax, yRawMax, true, 0, 0, 0), s);
            assertEquals(0, r.dropped().total(), () -> r.dropped().toString());
        }
        // the default (jAER display, top-left origin) flips both axes: same counts, mirrored ranges
        try (RecordingReader r = Formats.open(p, ReadOptions.byTime(10_000))) {
            Summary s = summarize(r);
            assertEquals(events, s.events());
            assertEquals(on, s.on());
            assertEquals(tFirst, s.tFirst());
            assertEquals(tLast, s.tLast());
        }
    }

    @Test
    void conventionFlagsSwapAxesAndInvertPolarity() throws IOException {
        Path p = real("dvs128_grasp_2007_aedat1.dat");
        // tonic's swapped axes and the iniVation AEDAT 1.0 page's "bit 0 = 1 is ON", no flips
        Aedat2Options tonic = new Aedat2Options(null, false, false, true, 1);
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT, tonic);
             Aedat2Reader raw = new Aedat2Reader(p, ReadOptions.DEFAULT, Aedat2Options.RAW)) {
            Batch a = new Batch();
            Batch b = new Batch();
            long n = 0;
            while (r.read(a)) {
                assertTrue(raw.read(b));
                assertEquals(a.events().size(), b.events().size());
                for (int i = 0; i < a.events().size(); i++) {
                    assertEquals(b.events().x(i), a.events().y(i));
                    assertEquals(b.events().y(i), a.events().x(i));
                    assertEquals(!b.events().on(i), a.events().on(i));
                }
                n += a.events().size();
            }
            assertEquals(48_100, n);
        }
        // the default: jAER's x = 127 − rawX, and y = 127 − rawY for a top-left origin
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT);
             Aedat2Reader raw = new Aedat2Reader(p, ReadOptions.DEFAULT, Aedat2Options.RAW)) {
            Batch a = new Batch();
            Batch b = new Batch();
            assertTrue(r.read(a) && raw.read(b));
            for (int i = 0; i < a.events().size(); i++) {
                assertEquals(127 - b.events().x(i), a.events().x(i));
                assertEquals(127 - b.events().y(i), a.events().y(i));
                assertEquals(b.events().on(i), a.events().on(i));
            }
        }
    }

    @Test
    void davis240cHeaderOf300KbParsesAndStrayBytesAreATruncationError() throws IOException {
        Path p = real("mibblez_davis240c_aedat2_header_only.aedat");
        assertEquals("AEDAT2.0", Formats.detect(p).name());
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT)) {
            assertEquals(303_869, r.header().bytes());
            assertEquals(JaerChip.DAVIS240, r.chip());
            assertEquals(240, r.geometry().width());
            assertEquals(180, r.geometry().height());
            Batch b = new Batch();
            // the 3 records 0x24242424 have bit 10 set (a DAVIS special event) with an unknown code 0x024:
            // counted, then the 4 stray bytes
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> { while (r.read(b)) { } });
            assertEquals(303_869 + 24, e.offset());
            assertTrue(e.getMessage().contains("truncated"), e.getMessage());
            assertEquals(3, r.dropped().get("special_unknown"));
        }
    }

    @Test
    void dvs128HeaderOnlyFileReturnsItsFourRecordsThenTheTruncation() throws IOException {
        Path p = real("mibblez_dvs128_aedat2_header_only.aedat");
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT, Aedat2Options.RAW)) {
            assertEquals(4241, r.header().bytes());
            assertEquals(JaerChip.DVS128, r.chip());
            Batch b = new Batch();
            assertTrue(r.read(b));
            // 0x24242424: not special (bit 15 clear), raw y = 0x24, raw x = 0x12, bit 0 = 0 (ON as jAER)
            assertEquals(4, b.events().size());
            assertEquals(0x12, b.events().x(0));
            assertEquals(0x24, b.events().y(0));
            assertTrue(b.events().on(0));
            assertEquals(0x24242424L, b.events().t(0));
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(b));
            assertEquals(4241 + 32, e.offset());
        }
    }

    @Test
    void lfOnlyDavis346HeaderParsesToTheEndOfTheFile() throws IOException {
        Path p = real("tonic_sample_aedat_header.aedat");
        assertEquals("AEDAT2.0", Formats.detect(p).name());
        try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT)) {
            assertEquals(599, r.header().bytes());
            assertEquals("eu.seebetter.ini.chips.davis.Davis346red", r.header().aeChip());
            assertEquals(JaerChip.DAVIS346, r.chip());
            assertEquals(346, r.geometry().width());
            assertFalse(r.read(new Batch()));
        }
    }

    /** A file cut inside its '#' header is truncated (an error naming where), not a file with no events. */
    @ParameterizedTest
    @CsvSource({"dvs128_moving_dark_box_aedat2.aedat, 20", "dvs128_moving_dark_box_aedat2.aedat, 100",
            "tonic_sample_aedat_header.aedat, 598", "dvs128_tmpdiff_2007_aedat1.dat, 40"})
    void fileCutInsideItsHeaderIsTruncated(String name, int cut, @org.junit.jupiter.api.io.TempDir Path dir) throws IOException {
        byte[] all = Files.readAllBytes(real(name));
        Path broken = dir.resolve("cut" + name.substring(name.lastIndexOf('.')));
        Files.write(broken, java.util.Arrays.copyOf(all, cut));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
            try (RecordingReader r = Formats.open(broken)) {
                Batch b = new Batch();
                while (r.read(b)) { }
            }
        });
        assertTrue(e.getMessage().contains("truncated: the file ends inside its '#' header"), e.getMessage());
        assertEquals(cut, e.offset());
    }
}
