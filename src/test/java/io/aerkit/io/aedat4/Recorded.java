package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Everything a recording holds, read in full (test helper). */
public record Recorded(String format, SensorGeometry geometry, EventPacket events, List<Frame> frames, ImuPacket imu,
                TriggerPacket triggers, Map<String, Long> dropped) {

    static final Path DATA = Path.of("..", "shared", "data");

    static boolean dataPresent() { return Files.isDirectory(DATA); }

    public static Recorded read(Path p) throws IOException { return read(p, ReadOptions.DEFAULT); }

    public static Recorded read(Path p, ReadOptions o) throws IOException {
        try (RecordingReader r = Formats.open(p, o)) {
            EventPacket ev = new EventPacket(1 << 16);
            List<Frame> fr = new ArrayList<>();
            ImuPacket imu = new ImuPacket();
            TriggerPacket tr = new TriggerPacket();
            Batch b = new Batch();
            while (r.read(b)) {
                ev.addAll(b.events());
                fr.addAll(b.frames());
                imu.addAll(b.imu());
                tr.addAll(b.triggers());
            }
            return new Recorded(r.format(), r.geometry(), ev, fr, imu, tr, Map.copyOf(r.dropped().asMap()));
        }
    }

    /** Asserts the same content (events, frames, IMU, triggers). */
    void assertSameContent(Recorded o) {
        assertEquals(events.size(), o.events.size(), "event count");
        assertTrue(events.contentEquals(o.events), "events differ");
        assertEquals(frames.size(), o.frames.size(), "frame count");
        for (int i = 0; i < frames.size(); i++) assertSameFrame(frames.get(i), o.frames.get(i));
        assertTrue(imu.contentEquals(o.imu), "IMU samples differ");
        assertTrue(triggers.contentEquals(o.triggers), "triggers differ");
    }

    static void assertSameFrame(Frame a, Frame b) {
        assertEquals(a.timestampUs(), b.timestampUs());
        assertEquals(a.exposureStartUs(), b.exposureStartUs());
        assertEquals(a.exposureEndUs(), b.exposureEndUs());
        assertEquals(a.width(), b.width());
        assertEquals(a.height(), b.height());
        assertEquals(a.channels(), b.channels());
        assertEquals(a.positionX(), b.positionX());
        assertEquals(a.positionY(), b.positionY());
        assertEquals(a.bitsPerSample(), b.bitsPerSample());
        if (a.bitsPerSample() == 8) assertArrayEquals(a.data8(), b.data8());
        else assertArrayEquals(a.data16(), b.data16());
    }
}
