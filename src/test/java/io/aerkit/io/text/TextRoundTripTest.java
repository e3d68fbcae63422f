package io.aerkit.io.text;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.TestData;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.ecd.EcdReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** CSV and Event Camera Dataset writers and readers give back exactly what was written. */
class TextRoundTripTest {
    @TempDir Path dir;

    static final SensorGeometry G = new SensorGeometry(346, 260, "DAVIS346_00000104");

    /** Seeded events with absolute µs timestamps (large values test the seconds formatting). */
    static EventPacket randomEvents(long seed, int n) {
        Random r = new Random(seed);
        EventPacket e = new EventPacket(n);
        long t = 1633953690975950L;
        for (int i = 0; i < n; i++) {
            t += r.nextInt(3) == 0 ? 0 : r.nextInt(40);
            e.add(t, r.nextInt(G.width()), r.nextInt(G.height()), r.nextBoolean());
        }
        return e;
    }

    static void write(RecordingWriter w, EventPacket e, int batch) throws Exception {
        for (int i = 0; i < e.size(); i += batch) {
            Batch b = new Batch();
            b.events().addAll(e.slice(i, Math.min(e.size(), i + batch)));
            w.write(b);
        }
        w.close();
    }

    @Test
    void csvIsLossless() throws Exception {
        EventPacket e = randomEvents(1, 50_000);
        Path f = dir.resolve("a.csv");
        write(Formats.forOutput(f).openWriter(f, WriteOptions.of(G)), e, 7000);
        assertEquals("CSV", Formats.detect(f).name());
        try (RecordingReader r = Formats.open(f)) {
            assertEquals(G, r.geometry());
            EventPacket back = TestData.readAll(r);
            assertTrue(e.contentEquals(back));
            assertEquals(0, r.dropped().total());
        }
    }

    @Test
    void ecdIsLosslessForEventsFramesAndImu() throws Exception {
        EventPacket e = randomEvents(2, 30_000);
        Random r = new Random(3);
        List<Frame> frames = new ArrayList<>();
        ImuPacket imu = new ImuPacket();
        long t0 = e.firstTimestamp();
        long t1 = e.lastTimestamp();
        for (int k = 0; k < 4; k++) {
            byte[] px = new byte[G.pixels()];
            r.nextBytes(px);
            long t = t0 + (t1 - t0) * k / 4;
            frames.add(Frame.of8Bit(t, t, t, G.width(), G.height(), 1, 0, 0, px));
        }
        short[] px16 = new short[G.pixels()];
        for (int i = 0; i < px16.length; i++) px16[i] = (short) r.nextInt(65536);
        frames.add(Frame.of16Bit(t1, t1, G.width(), G.height(), 1, 0, 0, px16));
        for (int k = 0; k < 200; k++) {
            imu.add(t0 + (t1 - t0) * k / 200, r.nextFloat() * 4 - 2, r.nextFloat() - 1, 1 + r.nextFloat() / 10,
                    r.nextFloat() * 500 - 250, r.nextFloat() * 90, -r.nextFloat() * 1e-3f, Float.NaN);
        }
        Path out = dir.resolve("ecd");
        try (RecordingWriter w = Formats.byName("ECD").openWriter(out, WriteOptions.of(G))) {
            Batch b = new Batch();
            b.events().addAll(e);
            b.frames().addAll(frames);
            b.imu().addAll(imu);
            w.write(b);
        }
        assertEquals("ECD", Formats.detect(out).name());
        assertEquals("ECD", Formats.detect(out.resolve("events.txt")).name());
        try (RecordingReader rd = Formats.open(out)) {
            assertEquals(G, rd.geometry());
            EventPacket ev = new EventPacket();
            List<Frame> fr = new ArrayList<>();
            ImuPacket im = new ImuPacket();
            Batch b = new Batch();
            long lastSeen = Long.MIN_VALUE;
            while (rd.read(b)) {
                ev.addAll(b.events());
                fr.addAll(b.frames());
                im.addAll(b.imu());
                assertTrue(b.firstTimestamp() >= lastSeen, "batches in time order");
                lastSeen = b.lastTimestamp();
            }
            assertTrue(e.contentEquals(ev), "events");
            assertTrue(imu.contentEquals(im), "IMU after g -> m/s² -> g and °/s -> rad/s -> °/s");
            assertEquals(frames.size(), fr.size());
            for (int k = 0; k < frames.size(); k++) {
                assertEquals(frames.get(k).timestampUs(), fr.get(k).timestampUs());
                assertEquals(frames.get(k).bitsPerSample(), fr.get(k).bitsPerSample());
                if (k < 4) assertArrayEquals(frames.get(k).data8(), fr.get(k).data8());
                else assertArrayEquals(frames.get(k).data16(), fr.get(k).data16());
            }
        }
    }

    /** A real EVT2 recording through ECD and through CSV comes back unchanged. */
    @Test
    void realRecordingThroughEcdAndCsv() throws Exception {
        Path src = TestData.file("real/faery_evt2.raw");
        EventPacket e;
        SensorGeometry g;
        try (RecordingReader r = Formats.open(src)) {
            e = TestData.readAll(r);
            g = r.geometry();
        }
        Path ecd = dir.resolve("real_ecd");
        write(Formats.byName("ECD").openWriter(ecd, WriteOptions.of(g)), e, 65536);
        Path csv = dir.resolve("real.csv");
        try (EcdReader r = (EcdReader) Formats.open(ecd)) {
            assertEquals(g, r.geometry());
            EventPacket back = TestData.readAll(r);
            assertTrue(e.contentEquals(back));
            write(Formats.forOutput(csv).openWriter(csv, WriteOptions.of(r.geometry())), back, 100_000);
        }
        try (RecordingReader r = Formats.open(csv)) {
            assertTrue(e.contentEquals(TestData.readAll(r)));
        }
    }

    @Test
    void csvSeekLandsOnTheFirstEventAtOrAfterTheTarget() throws Exception {
        EventPacket e = randomEvents(4, 60_000);
        Path f = dir.resolve("s.csv");
        write(Formats.forOutput(f).openWriter(f, WriteOptions.of(G)), e, 60_000);
        try (RecordingReader r = Formats.open(f)) {
            for (double frac : new double[] {0.8, 0.2, 0.0, 0.55}) {
                long target = e.firstTimestamp() + (long) ((e.lastTimestamp() - e.firstTimestamp()) * frac);
                r.seek(target);
                int first = e.lowerBound(target);
                assertTrue(e.slice(first, e.size()).contentEquals(TestData.readAll(r)), "after seek to " + target);
            }
        }
    }
}
