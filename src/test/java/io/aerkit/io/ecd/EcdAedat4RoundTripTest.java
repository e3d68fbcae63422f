package io.aerkit.io.ecd;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.TestData;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.text.CsvFormat;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** AEDAT4 → ECD → AEDAT4 and AEDAT4 → CSV → AEDAT4 on the real DAVIS346 recording (events, frames, IMU, triggers). */
class EcdAedat4RoundTripTest {
    @TempDir Path dir;

    /** Everything a reader returns, kept in memory (the file is small). */
    record Content(SensorGeometry geometry, EventPacket events, List<Frame> frames, ImuPacket imu, TriggerPacket triggers) {
        static Content of(Path p) throws Exception {
            try (RecordingReader r = Formats.open(p)) {
                EventPacket e = new EventPacket();
                List<Frame> f = new ArrayList<>();
                ImuPacket m = new ImuPacket();
                TriggerPacket t = new TriggerPacket();
                Batch b = new Batch();
                while (r.read(b)) {
                    e.addAll(b.events());
                    f.addAll(b.frames());
                    m.addAll(b.imu());
                    t.addAll(b.triggers());
                }
                return new Content(r.geometry(), e, f, m, t);
            }
        }

        void writeTo(RecordingWriter w) throws Exception {
            Batch b = new Batch();
            b.events().addAll(events);
            b.frames().addAll(frames);
            b.imu().addAll(imu);
            b.triggers().addAll(triggers);
            w.write(b);
            w.close();
        }
    }

    @Test
    void aedat4ThroughEcdKeepsEventsFramesAndImu() throws Exception {
        Content src = Content.of(TestData.file("real/aestream_davis.aedat4"));
        assertEquals(117667, src.events().size());
        Path ecd = dir.resolve("ecd");
        EcdWriter w = (EcdWriter) Formats.byName("ECD").openWriter(ecd, WriteOptions.of(src.geometry()));
        src.writeTo(w);
        // what the dataset layout cannot hold is counted, not lost silently
        assertEquals(src.triggers().size(), w.skipped().get("triggers"));
        Content viaEcd = Content.of(ecd);
        Path back = dir.resolve("back.aedat4");
        viaEcd.writeTo(Formats.forOutput(back).openWriter(back, new WriteOptions(viaEcd.geometry(), "ZSTD")));
        Content out = Content.of(back);

        assertEquals(src.geometry(), out.geometry());
        assertTrue(src.events().contentEquals(out.events()), "events");
        assertEquals(src.frames().size(), out.frames().size());
        for (int i = 0; i < src.frames().size(); i++) {
            Frame a = src.frames().get(i);
            Frame b = out.frames().get(i);
            assertEquals(a.timestampUs(), b.timestampUs(), "frame time");
            assertEquals(a.width(), b.width());
            assertEquals(a.channels(), b.channels());
            assertArrayEquals(a.data8(), b.data8(), "frame pixels");
        }
        assertEquals(src.imu().size(), out.imu().size());
        for (int i = 0; i < src.imu().size(); i++) {
            assertEquals(src.imu().t(i), out.imu().t(i));
            for (int c = ImuPacket.AX; c <= ImuPacket.GZ; c++) {
                assertEquals(Float.floatToIntBits(src.imu().get(c, i)), Float.floatToIntBits(out.imu().get(c, i)), "IMU column " + c);
            }
        }
    }

    @Test
    void seekInAnEcdFolderMovesEveryStream() throws Exception {
        Content src = Content.of(TestData.file("real/aestream_davis.aedat4"));
        Path ecd = dir.resolve("ecd");
        src.writeTo(Formats.byName("ECD").openWriter(ecd, WriteOptions.of(src.geometry())));
        long target = src.frames().get(1).timestampUs();
        try (RecordingReader r = Formats.open(ecd)) {
            r.seek(target);
            EventPacket e = new EventPacket();
            int frames = 0;
            int imu = 0;
            Batch b = new Batch();
            while (r.read(b)) {
                e.addAll(b.events());
                frames += b.frames().size();
                imu += b.imu().size();
            }
            int first = src.events().lowerBound(target);
            assertTrue(src.events().slice(first, src.events().size()).contentEquals(e));
            assertEquals(src.frames().size() - 1, frames);
            int imuAfter = 0;
            for (int i = 0; i < src.imu().size(); i++) if (src.imu().t(i) >= target) imuAfter++;
            assertEquals(imuAfter, imu);
        }
    }

    @Test
    void aedat4ThroughCsvKeepsTheEvents() throws Exception {
        Content src = Content.of(TestData.file("real/aestream_davis.aedat4"));
        Path csv = dir.resolve("e.csv");
        CsvFormat.Writer w = (CsvFormat.Writer) Formats.forOutput(csv).openWriter(csv, WriteOptions.of(src.geometry()));
        src.writeTo(w);
        assertEquals(src.frames().size(), w.skipped().get("frames"));
        Content viaCsv = Content.of(csv);
        assertEquals(src.geometry(), viaCsv.geometry());
        Path back = dir.resolve("back.aedat4");
        viaCsv.writeTo(Formats.forOutput(back).openWriter(back, WriteOptions.of(viaCsv.geometry())));
        assertTrue(src.events().contentEquals(Content.of(back).events()));
    }
}
