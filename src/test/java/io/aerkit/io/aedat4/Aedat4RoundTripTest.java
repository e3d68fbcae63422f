package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** AEDAT4 → AEDAT4 in every compression is lossless; the data table supports seeking by time. */
class Aedat4RoundTripTest {
    @TempDir Path tmp;

    /** A seeded recording with events, 8- and 16-bit frames, IMU (with magnetometer) and triggers. */
    static Recorded synthetic(long seed) {
        Random rnd = new Random(seed);
        SensorGeometry g = new SensorGeometry(346, 260, "synthetic_test");
        io.aerkit.event.EventPacket ev = new io.aerkit.event.EventPacket(100_000);
        long t = 1_700_000_000_000_000L;
        for (int i = 0; i < 100_000; i++) {
            t += rnd.nextInt(20);
            ev.add(t, rnd.nextInt(346), rnd.nextInt(260), rnd.nextBoolean());
        }
        java.util.List<Frame> frames = new java.util.ArrayList<>();
        for (int k = 0; k < 4; k++) {
            long es = 1_700_000_000_000_000L + k * 300_000L;
            if (k % 2 == 0) {
                byte[] px = new byte[346 * 260];
                rnd.nextBytes(px);
                frames.add(Frame.of8Bit(es + 1000, es, es + 2000, 346, 260, 1, 0, 0, px));
            } else {
                short[] px = new short[40 * 30 * 3];
                for (int i = 0; i < px.length; i++) px[i] = (short) rnd.nextInt(65536);
                frames.add(Frame.of16Bit(es + 1000, es, es + 2000, 40, 30, 3, 5, 7, px));
            }
        }
        io.aerkit.event.ImuPacket imu = new io.aerkit.event.ImuPacket();
        for (int i = 0; i < 200; i++) {
            imu.add(1_700_000_000_000_000L + i * 1000L, rnd.nextFloat(), -rnd.nextFloat(), 1f, rnd.nextFloat() * 100,
                    0f, -3.5f, 31.25f, i % 3 == 0 ? Float.NaN : rnd.nextFloat(), 2f, -2f);
        }
        io.aerkit.event.TriggerPacket tr = new io.aerkit.event.TriggerPacket();
        for (int i = 0; i < 50; i++) tr.add(1_700_000_000_000_000L + i * 20_000L, i % 10);
        return new Recorded("AEDAT4.0", g, ev, frames, imu, tr, java.util.Map.of());
    }

    /** Writes {@code r} in slices of 100 ms, each a batch. */
    static void write(Recorded r, Path out, String compression) throws IOException {
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(out, new WriteOptions(r.geometry(), compression))) {
            long t0 = 1_700_000_000_000_000L;
            for (long s = t0; s < r.events().lastTimestamp() + 1; s += 100_000) {
                Batch b = new Batch();
                b.events().addAll(r.events().sliceByTime(s, s + 100_000));
                for (Frame f : r.frames()) if (f.timestampUs() >= s && f.timestampUs() < s + 100_000) b.frames().add(f);
                for (int i = 0; i < r.imu().size(); i++) if (r.imu().t(i) >= s && r.imu().t(i) < s + 100_000) b.imu().addFrom(r.imu(), i);
                for (int i = 0; i < r.triggers().size(); i++) {
                    if (r.triggers().t(i) >= s && r.triggers().t(i) < s + 100_000) b.triggers().add(r.triggers().t(i), r.triggers().type(i));
                }
                w.write(b);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void syntheticRoundTripIsLossless(Compression c) throws IOException {
        Recorded src = synthetic(42);
        Path f = tmp.resolve("rt_" + c + ".aedat4");
        write(src, f, c.name());
        Recorded back = Recorded.read(f);
        assertEquals("AEDAT4.0", back.format());
        assertEquals(src.geometry(), back.geometry());
        src.assertSameContent(back);
        assertTrue(back.dropped().isEmpty(), back.dropped().toString());
        try (Aedat4Reader r = (Aedat4Reader) Formats.open(f)) {
            assertEquals(c, r.compression());
        }
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void realFileRoundTripIsLossless(Compression c) throws IOException {
        Path in = Aedat4ConformanceTest.file("real/aestream_davis.aedat4");
        Recorded src = Recorded.read(in);
        Path f = tmp.resolve("real_" + c + ".aedat4");
        try (RecordingReader r = Formats.open(in, ReadOptions.byCount(10_000));
             RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(f, new WriteOptions(r.geometry(), c.name()))) {
            Batch b = new Batch();
            while (r.read(b)) w.write(b);
        }
        Recorded back = Recorded.read(f);
        assertEquals(src.geometry(), back.geometry());
        src.assertSameContent(back);
    }

    @Test
    void seekByTimeUsesTheDataTable() throws IOException {
        Recorded src = synthetic(7);
        Path f = tmp.resolve("seek.aedat4");
        write(src, f, "LZ4");
        long[] targets = {src.events().firstTimestamp(), src.events().t(12_345), src.events().t(99_999), src.events().t(50_000) + 1};
        try (RecordingReader r = Formats.open(f, ReadOptions.byCount(4096))) {
            assertTrue(r.canSeek());
            for (long target : targets) {
                r.seek(target);
                Batch b = new Batch();
                assertTrue(r.read(b));
                int expect = src.events().lowerBound(target);
                assertEquals(src.events().t(expect), b.events().firstTimestamp(), "first event after seek to " + target);
                assertEquals(src.events().x(expect), b.events().x(0));
                long rest = b.events().size();
                while (r.read(b)) rest += b.events().size();
                assertEquals(src.events().size() - expect, rest, "events after seek to " + target);
            }
            r.seek(Long.MAX_VALUE);
            assertEquals(false, r.read(new Batch()));
        }
    }

    @ParameterizedTest
    @EnumSource(value = Compression.class, names = {"LZ4", "ZSTD_HIGH"})
    void parallelDecompressionLanesGiveTheSameContentAndErrors(Compression c) throws IOException {
        Recorded src = synthetic(5);
        Path f = tmp.resolve("lanes_" + c + ".aedat4");
        write(src, f, c.name());
        byte[] all = java.nio.file.Files.readAllBytes(f);
        Path cut = tmp.resolve("lanes_cut_" + c + ".aedat4");
        java.nio.file.Files.write(cut, java.util.Arrays.copyOf(all, all.length * 2 / 3));
        Aedat4BadInputTest.Outcome oneLane = Aedat4BadInputTest.readUntilError(cut, ReadOptions.byCount(1000));
        ReadOptions three = ReadOptions.byCount(1000).withFormatOptions(java.util.Map.of(PacketLanes.LANES_OPTION, "3"));
        src.assertSameContent(Recorded.read(f, three));
        Aedat4BadInputTest.Outcome threeLanes = Aedat4BadInputTest.readUntilError(cut, three);
        assertTrue(oneLane.events().contentEquals(threeLanes.events()));
        assertEquals(oneLane.error().getMessage(), threeLanes.error().getMessage());
    }
}
