package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.WriteOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

/** The writer and reader against each other, and the reader against hand-built DAVIS records. */
class Aedat2RoundTripTest {
    @TempDir Path dir;

    static Batch all(Aedat2Reader r) throws IOException {
        Batch acc = new Batch();
        Batch b = new Batch();
        while (r.read(b)) {
            acc.events().addAll(b.events());
            acc.frames().addAll(b.frames());
            acc.imu().addAll(b.imu());
            acc.triggers().addAll(b.triggers());
        }
        return acc;
    }

    /** Random sorted events over ~2.5 h of 64-bit Unix time (two 32-bit wraps) and every trigger type. */
    static Batch randomBatch(SensorGeometry g, long seed) {
        Random rnd = new Random(seed);
        Batch b = new Batch();
        long t = 1_633_953_690_975_950L;
        for (int i = 0; i < 50_000; i++) {
            t += rnd.nextInt(i % 1000 == 999 ? 400_000_000 : 50);
            b.events().add(t, rnd.nextInt(g.width()), rnd.nextInt(g.height()), rnd.nextBoolean());
            if (i % 3000 == 0) b.triggers().add(t, (i / 3000) % 10);
        }
        return b;
    }

    void roundTrip(SensorGeometry g, JaerChip expected) throws IOException {
        Batch in = randomBatch(g, g.width());
        Path f = dir.resolve("rt-" + g.width() + ".aedat");
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(g), Aedat2Options.DEFAULT, null)) {
            w.write(in);
        }
        try (Aedat2Reader r = new Aedat2Reader(f, ReadOptions.byCount(4096))) {
            assertEquals(expected, r.chip());
            assertEquals(g.width(), r.geometry().width());
            assertEquals(g.height(), r.geometry().height());
            Batch out = all(r);
            assertTrue(in.events().contentEquals(out.events()));
            assertTrue(in.triggers().contentEquals(out.triggers()));
            assertEquals(0, r.dropped().total(), r.dropped().toString());
        }
    }

    @Test void dvs128LayoutIsLosslessAcross32BitWraps() throws IOException { roundTrip(SensorGeometry.DVS128, JaerChip.DVS128); }

    @Test
    void aedatExtensionChoosesTheAedat2Writer() {
        assertEquals("AEDAT2.0", io.aerkit.io.Formats.forOutput(Path.of("out.aedat")).name());
        assertEquals("AEDAT2.0", io.aerkit.io.Formats.forOutput(Path.of("out.aedat2")).name());
    }

    @Test
    void triggerCodesOfForeignFilesAreNotReadAsAerkitTypes() throws IOException {
        Davis d = new Davis();
        d.rec(0x415, 10);                                   // 0x410 + 5 means a type only in aerkit's files
        try (Aedat2Reader r = new Aedat2Reader(d.save(dir.resolve("foreign.aedat")), ReadOptions.DEFAULT)) {
            assertEquals(0, all(r).triggers().size());
            assertEquals(1, r.dropped().get("special_unknown"));
        }
    }

    @Test void davis346LayoutIsLossless() throws IOException { roundTrip(SensorGeometry.DAVIS346, JaerChip.DAVIS346); }

    @Test void otherSizesUseTheDavisLayoutWithASizeLine() throws IOException { roundTrip(SensorGeometry.of(320, 240), JaerChip.DAVIS346); }

    @Test
    void davisImuAndFramesSurviveQuantised() throws IOException {
        SensorGeometry g = SensorGeometry.DAVIS240;
        Batch in = new Batch();
        short[] px = new short[g.pixels()];
        for (int i = 0; i < px.length; i++) px[i] = (short) ((i * 7 % 1024) << 6);
        in.frames().add(Frame.of16Bit(1000, 3000, g.width(), g.height(), 1, 0, 0, px));
        in.events().add(1500, 3, 4, true);
        in.imu().add(2000, 0.5f, -1f, 0.25f, 10f, -20f, 30f, 36f);
        Path f = dir.resolve("aps.aedat");
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(g), Aedat2Options.DEFAULT, null)) {
            w.write(in);
        }
        try (Aedat2Reader r = new Aedat2Reader(f, ReadOptions.DEFAULT)) {
            Batch out = all(r);
            assertEquals(1, out.frames().size());
            Frame fr = out.frames().get(0);
            assertEquals(1000, fr.exposureStartUs());
            assertEquals(3000, fr.exposureEndUs());
            assertEquals(2000, fr.timestampUs());
            assertArrayEquals(px, fr.data16());
            ImuPacket im = out.imu();
            assertEquals(1, im.size());
            assertEquals(2000, im.t(0));
            assertEquals(0.5f, im.ax(0), 1 / 8192f);
            assertEquals(-1f, im.ay(0), 1 / 8192f);
            assertEquals(30f, im.gz(0), 1 / 65.5f);
            assertEquals(36f, im.temperature(0), 1 / 340f);
            assertEquals(1, out.events().size());
            assertEquals(0, r.dropped().total(), r.dropped().toString());
        }
    }

    /** Hand-built DAVIS240 records, big-endian, after a minimal LF header. */
    static final class Davis {
        final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        final DataOutputStream out = new DataOutputStream(bytes);

        Davis() throws IOException {
            out.write("#!AER-DAT2.0\n# AEChip: eu.seebetter.ini.chips.davis.DAVIS240C\n".getBytes(StandardCharsets.US_ASCII));
        }

        Davis rec(int addr, int t) throws IOException { out.writeInt(addr); out.writeInt(t); return this; }

        Davis aps(int rx, int ry, int type, int adc, int t) throws IOException {
            return rec(0x80000000 | (ry << 22) | (rx << 12) | (type << 10) | adc, t);
        }

        Path save(Path p) throws IOException { Files.write(p, bytes.toByteArray()); return p; }
    }

    @Test
    void rollingShutterFrameIsAssembledAsResetMinusSignalWithFlippedOrientation() throws IOException {
        Davis d = new Davis();
        int t = 100;
        // rolling shutter: per pixel reset then signal, interleaved
        for (int ry = 0; ry < 180; ry++) for (int rx = 0; rx < 240; rx++) {
            d.aps(rx, ry, 0, 900, t);
            d.aps(rx, ry, 1, 900 - (rx + ry) % 512, t + 50);
            t++;
        }
        d.rec((5 << 22) | (7 << 12), t + 100);          // an OFF DVS event at raw (7, 5)
        d.rec(0x403, t + 101);                          // external input rising edge
        try (Aedat2Reader r = new Aedat2Reader(d.save(dir.resolve("roll.aedat")), ReadOptions.DEFAULT)) {
            Batch out = all(r);
            assertEquals(1, out.frames().size());
            Frame f = out.frames().get(0);
            assertEquals(100, f.exposureStartUs());
            assertEquals(t - 1 + 50, f.exposureEndUs());
            // top-left (x, y) holds raw (239 - x, 179 - y)
            for (int y = 0; y < 180; y += 17) for (int x = 0; x < 240; x += 13) {
                assertEquals(((239 - x + 179 - y) % 512) << 6, f.sample(x, y, 0));
            }
            assertEquals(1, out.events().size());
            assertEquals(239 - 7, out.events().x(0));
            assertEquals(179 - 5, out.events().y(0));
            assertFalse(out.events().on(0));
            assertEquals(1, out.triggers().size());
            assertEquals(TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE, out.triggers().type(0));
        }
    }

    @Test
    void outOfOrderAndOutsideSensorAreCountedAndIncompleteFramesToo() throws IOException {
        Davis d = new Davis();
        d.rec((1 << 22) | (1 << 12), 1000);
        d.rec((1 << 22) | (2 << 12), 999);                 // earlier: out_of_order
        d.rec((1 << 22) | (300 << 12), 1001);              // x 300 >= 240: outside_sensor
        d.aps(0, 0, 0, 10, 1002);                          // a frame that never completes
        d.rec(-1 >>> 1 & 0x7FC00000 | (5 << 12), 1003);    // raw y 511: outside
        try (Aedat2Reader r = new Aedat2Reader(d.save(dir.resolve("bad.aedat")), ReadOptions.DEFAULT)) {
            assertEquals(1, all(r).events().size());
            assertEquals(1, r.dropped().get("out_of_order"));
            assertEquals(2, r.dropped().get("outside_sensor"));
            assertEquals(1, r.dropped().get("aps_incomplete_frame"));
        }
    }

    @Test
    void truncatedFileYieldsEveryCompleteEventThenNamesTheOffset() throws IOException {
        Batch in = randomBatch(SensorGeometry.DVS128, 3);
        Path f = dir.resolve("full.aedat");
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(SensorGeometry.DVS128), Aedat2Options.DEFAULT, null)) {
            w.write(in);
        }
        byte[] all = Files.readAllBytes(f);
        Path cut = dir.resolve("cut.aedat");
        Files.write(cut, Arrays.copyOf(all, all.length - 8 * 1000 - 5));
        try (Aedat2Reader r = new Aedat2Reader(cut, ReadOptions.byCount(777))) {
            Batch b = new Batch();
            long n = 0;
            RecordingFormatException e = null;
            try {
                while (r.read(b)) n += b.events().size();
            } catch (RecordingFormatException x) {
                e = x;
            }
            assertNotNull(e, "a truncated file must end in an error");
            long records = in.events().size() + in.triggers().size() - 1001;
            assertEquals(records, n + in.triggers().size());
            assertEquals(all.length - 8 * 1000 - 5 - 3, e.offset());
            assertTrue(e.getMessage().contains(cut.toString()) && e.getMessage().contains("3 bytes into an 8-byte record"), e.getMessage());
        }
    }

    @Test
    void corruptHeadersHaveTheirOwnMessages() throws IOException {
        Path v = Files.write(dir.resolve("v.aedat"), "#!AER-DAT9.9\r\n".getBytes(StandardCharsets.US_ASCII));
        assertTrue(assertThrows(RecordingFormatException.class, () -> new Aedat2Reader(v, ReadOptions.DEFAULT))
                .getMessage().contains("version line says AER-DAT9.9"));
        Path c = Files.write(dir.resolve("c.aedat"), "#!AER-DAT2.0\r\n# AEChip: foo.Bar\r\n".getBytes(StandardCharsets.US_ASCII));
        assertTrue(assertThrows(RecordingFormatException.class, () -> new Aedat2Reader(c, ReadOptions.DEFAULT))
                .getMessage().contains("unsupported AEChip 'foo.Bar'"));
        Path z = Files.write(dir.resolve("z.aedat"), ("#!AER-DAT2.0\r\n# AEChip: eu.seebetter.ini.chips.davis.DAVIS240C\r\n"
                + Aedat2Header.SIZE_KEY + " 30000x30000\r\n").getBytes(StandardCharsets.US_ASCII));
        assertTrue(assertThrows(RecordingFormatException.class, () -> new Aedat2Reader(z, ReadOptions.DEFAULT))
                .getMessage().contains("exceeds what the DAVIS240 layout's address bits hold (1024x512)"));
        byte[] longLine = new byte[Aedat2Header.MAX_LINE + 10];
        Arrays.fill(longLine, (byte) 'a');
        longLine[0] = '#';
        Path l = Files.write(dir.resolve("l.aedat"), longLine);
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> new Aedat2Reader(l, ReadOptions.DEFAULT));
        assertTrue(e.getMessage().contains("corrupt header"), e.getMessage());
        assertEquals(0, e.offset());
    }

    @Test
    void seekByTimeStartsAtTheFirstDataAtOrAfterTheTarget() throws IOException {
        Batch in = randomBatch(SensorGeometry.DAVIS346, 9);
        Path f = dir.resolve("seek.aedat");
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(SensorGeometry.DAVIS346), Aedat2Options.DEFAULT, null)) {
            w.write(in);
        }
        try (Aedat2Reader r = new Aedat2Reader(f, ReadOptions.byCount(1000))) {
            long mid = in.events().t(40_000);
            for (long target : new long[] {mid, in.events().t(100), mid, in.events().t(0) - 5}) {
                r.seek(target);
                Batch b = new Batch();
                assertTrue(r.read(b));
                int k = in.events().lowerBound(target);
                assertEquals(in.events().t(k), b.events().t(0));
                assertTrue(in.events().slice(k, k + b.events().size()).contentEquals(b.events()));
            }
            assertEquals(0, r.dropped().total());
        }
    }
}
