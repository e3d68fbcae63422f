package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.aedat4.Aedat4Reader;
import io.aerkit.io.aedat4.Aedat4Writer;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

/**
 * A DAVIS-like recording whose IMU samples and first frame come before the first event, stored in
 * AEDAT 4.0 with each stream in one packet (events first, as DV writes them), so that the reader's
 * first batch holds only events and the earlier IMU samples and frame arrive in later batches.
 * AEDAT 2.0 used to refuse it ("timestamp 0 is before the file's first timestamp ..."); now
 * AEDAT 4.0 → AEDAT 2.0 → AEDAT 4.0 keeps every event exactly, every frame with its exposure times,
 * and every IMU sample with its time and values within AEDAT 2.0's int16 quantisation and range.
 */
class LeadingFrameAndImuTest {
    @TempDir Path dir;

    /**
     * The marker scene on a DAVIS240 without noise: the marker enters the sensor at about 48 ms,
     * after the IMU sample at 0 and the first frame (exposure 22.5..27.5 ms). Noisy IMU values,
     * some beyond AEDAT 2.0's ±4 g and ±500 °/s, exercise the clamping. One batch of 0.2 s, so each
     * stream is one packet.
     */
    static Batch simulate(Path aedat4) throws IOException {
        Simulator sim = new Simulator(Scenes.create("marker"));
        for (String s : new String[]{"sim.noiseRateHz=0", "sim.batchUs=200000", "sim.accelNoiseG=2.5", "sim.gyroNoiseDegPerS=350"}) sim.set(s);
        sim.start(SensorGeometry.DAVIS240, 200_000);
        Batch all = new Batch();
        try (Aedat4Writer w = new Aedat4Writer(aedat4, new WriteOptions(sim.geometry(), "LZ4"))) {
            Batch b = new Batch();
            while (sim.next(b)) {
                w.write(b);
                Aedat4Aedat2RoundTripTest.append(all, b);
            }
        }
        return all;
    }

    static void assertFramesKept(Batch expected, Batch actual) {
        assertEquals(expected.frames().size(), actual.frames().size(), "frames");
        for (int i = 0; i < expected.frames().size(); i++) {
            Frame e = expected.frames().get(i);
            Frame a = actual.frames().get(i);
            assertEquals(e.exposureStartUs(), a.exposureStartUs(), "exposure start of frame " + i);
            assertEquals(e.exposureEndUs(), a.exposureEndUs(), "exposure end of frame " + i);
            assertEquals(e.timestampUs(), a.timestampUs(), "timestamp of frame " + i);
            for (int y = 0; y < e.height(); y++) for (int x = 0; x < e.width(); x++) {
                // 8-bit v is written as the 10-bit v << 2 and read back as the 16-bit v << 8
                int ev = e.bitsPerSample() == 8 ? e.sample(x, y, 0) << 8 : e.sample(x, y, 0) & ~0x3F;
                int av = a.bitsPerSample() == 8 ? a.sample(x, y, 0) << 8 : a.sample(x, y, 0);
                if (ev != av) fail("frame " + i + " pixel (" + x + ", " + y + "): " + ev + " vs " + av);
            }
        }
    }

    @Test
    void aRecordingWhoseFrameAndImuPrecedeTheFirstEventConvertsToAedat2AndBack() throws IOException {
        Path a4 = dir.resolve("lead.aedat4");
        Batch orig = simulate(a4);
        long firstEvent = orig.events().firstTimestamp();
        assertTrue(orig.imu().t(0) < firstEvent && orig.frames().get(0).exposureStartUs() < firstEvent,
                "the scene must start with IMU and a frame before the first event at " + firstEvent);

        Path a2 = dir.resolve("lead.aedat");
        try (Aedat4Reader r = new Aedat4Reader(a4, ReadOptions.byCount(1 << 14));
             Aedat2Writer w = new Aedat2Writer(a2, WriteOptions.of(r.geometry()), Aedat2Options.DEFAULT, null)) {
            Batch b = new Batch();
            boolean first = true;
            while (r.read(b)) {
                // the case that failed: a later batch brings records earlier than ones written
                if (first) assertTrue(b.firstTimestamp() > orig.imu().t(0), "the first batch must not hold the first IMU sample");
                first = false;
                w.write(b);
            }
            assertEquals(0, w.skipped().total(), w.skipped().toString());
            assertEquals(beyondInt16(orig.imu()), w.adjusted().get("imu_clamped"), "IMU samples written clamped: " + w.adjusted());
        }
        Batch back2;
        try (Aedat2Reader r = new Aedat2Reader(a2, ReadOptions.byCount(5_000))) {
            back2 = Aedat4Aedat2RoundTripTest.all(r);
            assertEquals(0, r.dropped().total(), r.dropped().toString());
        }
        assertTrue(orig.events().contentEquals(back2.events()), "events after AEDAT 2.0");
        assertFramesKept(orig, back2);
        Aedat2Quantisation.assertKept(orig.imu(), back2.imu());
        boolean clamped = false;
        for (int i = 0; i < orig.imu().size(); i++) clamped |= Math.abs(orig.imu().az(i)) > 4 || Math.abs(orig.imu().gy(i)) > 500.3;
        assertTrue(clamped, "the noise must push some IMU values beyond AEDAT 2.0's range");

        Path again = dir.resolve("again.aedat4");
        try (Aedat2Reader r = new Aedat2Reader(a2, ReadOptions.byCount(1 << 16));
             Aedat4Writer w = new Aedat4Writer(again, new WriteOptions(r.geometry(), "ZSTD"))) {
            Aedat4Aedat2RoundTripTest.copy(r, w);
        }
        try (Aedat4Reader r = new Aedat4Reader(again, ReadOptions.byCount(1 << 16))) {
            Batch b = Aedat4Aedat2RoundTripTest.all(r);
            assertTrue(orig.events().contentEquals(b.events()), "events after AEDAT 2.0 and back");
            assertFramesKept(orig, b);
            assertTrue(back2.imu().contentEquals(b.imu()), "IMU after AEDAT 2.0 and back");
        }
    }

    /** Samples with some value whose raw int16 reading (the jAER scale factors) lies outside −32768..32767. */
    static long beyondInt16(io.aerkit.event.ImuPacket im) {
        long n = 0;
        for (int i = 0; i < im.size(); i++) {
            // the signs as jAER's axes: x and z of both sensors are negated
            double[] v = {im.ax(i) * -8192.0, im.ay(i) * 8192.0, im.az(i) * 8192.0, (double) (im.temperature(i) - 35f) * 340.0,
                    im.gx(i) * -65.5, im.gy(i) * 65.5, im.gz(i) * -65.5};
            boolean out = false;
            for (double x : v) out |= Math.round(x) > Short.MAX_VALUE || Math.round(x) < Short.MIN_VALUE;
            if (out) n++;
        }
        return n;
    }

    @Test
    void aStepOfMoreThan2To31UsBackToAnEarlierStreamIsRefused() throws IOException {
        Path f = dir.resolve("far.aedat");
        IOException e;
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(SensorGeometry.DAVIS240), Aedat2Options.DEFAULT, null)) {
            Batch b = new Batch();
            b.events().add(3_000_000_000L, 1, 1, true);
            w.write(b);
            b.clear();
            b.imu().add(1_000, 0, 0, 1, 0, 0, 0, 25);
            e = assertThrows(IOException.class, () -> w.write(b));
        }
        assertTrue(e.getMessage().contains("far.aedat") && e.getMessage().contains("before the previous record"), e.getMessage());
    }

    @Test
    void aStepBackAcrossA32BitWrapIsReadAtItsTime() throws IOException {
        Path f = dir.resolve("wrap.aedat");
        long t0 = 1_700_000_000_000_000L;
        long[] ev = {t0, t0 + 2_000_000_000L, t0 + 4_000_000_000L, t0 + (1L << 32) + 104};
        long imuT = t0 + (1L << 32) - 96;   // before the wrap, written after an event beyond it
        try (Aedat2Writer w = new Aedat2Writer(f, WriteOptions.of(SensorGeometry.DAVIS240), Aedat2Options.DEFAULT, null)) {
            Batch b = new Batch();
            for (long t : ev) b.events().add(t, 5, 6, true);
            w.write(b);
            b.clear();
            b.imu().add(imuT, 0.5f, 0, 1, 10, 0, 0, 25);
            b.events().add(imuT + 400, 7, 8, false);
            w.write(b);
        }
        try (Aedat2Reader r = new Aedat2Reader(f, ReadOptions.DEFAULT)) {
            Batch b = Aedat4Aedat2RoundTripTest.all(r);
            assertEquals(0, r.dropped().total(), r.dropped().toString());
            assertEquals(1, b.imu().size());
            assertEquals(imuT, b.imu().t(0));
            // and the reader's unwrap is back past the wrap for the event after it
            assertEquals(5, b.events().size());
            for (int i = 0; i < ev.length; i++) assertEquals(ev[i], b.events().t(i));
            assertEquals(imuT + 400, b.events().t(4));
        }
    }
}
