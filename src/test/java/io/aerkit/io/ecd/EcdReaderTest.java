package io.aerkit.io.ecd;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.TestData;
import io.aerkit.io.RecordingReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** A hand-made dataset folder in the RPG layout, and broken ones. */
class EcdReaderTest {
    @TempDir Path dir;

    private Path folder(String events) throws Exception {
        Files.writeString(dir.resolve("events.txt"), events);
        return dir;
    }

    @Test
    void readsTheRpgLayout() throws Exception {
        folder("0.003811000 96 133 0\n0.003820001 127 171 1\r\n1468939993.067416275 100 100 1\n1468939993.0674165 5 6 0");
        BufferedImage img = new BufferedImage(240, 180, BufferedImage.TYPE_BYTE_GRAY);
        img.getRaster().setSample(3, 4, 0, 200);
        Files.createDirectories(dir.resolve("images"));
        ImageIO.write(img, "png", dir.resolve("images/frame_00000000.png").toFile());
        Files.writeString(dir.resolve("images.txt"), "0.000000 images/frame_00000000.png\n");
        Files.writeString(dir.resolve("imu.txt"), "0.001 0 0 9.80665 3.141592653589793 0 0\n");
        Files.writeString(dir.resolve("calib.txt"), "199.092366542 198.82882047 132.192071378 110.712660011 -0.368436311798 0.150947243557 -0.000296130534385 -0.000759431726241 0.0\n");
        Files.writeString(dir.resolve("groundtruth.txt"), "1.0 0.1 0.2 0.3 0 0 0 1\n2.5 0.4 0.5 0.6 0 0 1 0\n");
        try (EcdReader r = (EcdReader) Formats.open(dir)) {
            assertEquals(240, r.geometry().width(), "size from the first image");
            assertEquals(180, r.geometry().height());
            EventPacket ev = new EventPacket();
            Batch b = new Batch();
            int frames = 0;
            int imu = 0;
            while (r.read(b)) {
                ev.addAll(b.events());
                if (!b.frames().isEmpty()) {
                    assertEquals(200, b.frames().get(0).sample(3, 4, 0));
                    assertEquals(0, b.frames().get(0).timestampUs());
                }
                frames += b.frames().size();
                if (!b.imu().isEmpty()) {
                    assertEquals(1000, b.imu().t(0));
                    assertEquals(1.0f, b.imu().az(0), 1e-7f);
                    assertEquals(180.0f, b.imu().gx(0), 1e-4f);
                }
                imu += b.imu().size();
            }
            assertEquals(1, frames);
            assertEquals(1, imu);
            assertEquals(4, ev.size());
            assertEquals(3811, ev.t(0));
            assertEquals(3820, ev.t(1), "9 decimals: the digits below the µs round to nearest");
            assertEquals(1468939993067416L, ev.t(2));
            assertEquals(1468939993067417L, ev.t(3), "a half µs rounds up");
            assertEquals(127, ev.x(1));
            assertTrue(ev.on(1));
            assertEquals(9, r.calibrationValues().length);
            assertEquals(2, r.groundTruth().size());
            assertEquals(2_500_000, r.groundTruth().t(1));
            assertEquals(0.5, r.groundTruth().get(1, 1));
            assertEquals(0, r.dropped().total());
        }
    }

    @Test
    void badLineIsNamedAfterTheEventsBeforeIt() throws Exception {
        folder("0.1 1 2 1\n0.2 3 4 0\n0.3 5 x 1\n0.4 1 1 1\n");
        try (RecordingReader r = Formats.open(dir)) {
            Batch b = new Batch();
            EventPacket got = new EventPacket();
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
                while (r.read(b)) got.addAll(b.events());
            });
            assertEquals(2, got.size());
            assertTrue(e.getMessage().contains("events.txt") && e.getMessage().contains("line 3")
                    && e.getMessage().contains("expected y, found 'x'"), e.getMessage());
        }
    }

    @Test
    void truncatedLastLine() throws Exception {
        folder("0.1 1 2 1\n0.2 3 4 0\n0.3 5");
        try (RecordingReader r = Formats.open(dir)) {
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(2, b.events().size());
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(b));
            assertTrue(e.getMessage().contains("line 3: expected y, found the end of the line"), e.getMessage());
        }
    }

    @Test
    void impossibleValuesHaveTheirOwnMessages() throws Exception {
        String[][] cases = {
            {"0.1 1 2 7\n", "impossible polarity 7"},
            {"0.1 -1 2 1\n", "impossible pixel address x=-1 y=2"},
            {"0.1 1 2 1 9\n", "unexpected text after the fields"},
            {"abc 1 2 1\n", "expected a time in seconds, found 'abc'"},
        };
        for (String[] c : cases) {
            folder(c[0]);
            Files.writeString(dir.resolve("sensor.txt"), "10 10\n");
            try (RecordingReader r = Formats.open(dir)) {
                RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(new Batch()));
                assertTrue(e.getMessage().contains("line 1: " + c[1]), e.getMessage());
            }
        }
    }

    @Test
    void outsideTheSensorIsCountedAndBackwardTimeClamped() throws Exception {
        folder("0.5 1 2 1\n0.4 20 2 1\n0.3 3 3 0\n");
        Files.writeString(dir.resolve("sensor.txt"), "10 10 test\n");
        try (EcdReader r = (EcdReader) Formats.open(dir)) {
            assertEquals("test", r.geometry().camera());
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(2, b.events().size());
            assertEquals(500_000, b.events().t(1), "time never goes back");
            assertEquals(1, r.dropped().get("outside_sensor"));
            assertEquals(1, r.timeClamped());
        }
    }

    /** An image that cannot be read ends the stream after every IMU sample before it (frames and IMU in time order). */
    @Test
    void aMissingImageKeepsTheImuSamplesBeforeIt() throws Exception {
        folder("0.1 1 2 1\n0.3 3 4 0\n0.7 5 6 1\n0.9 7 8 0\n");
        Files.writeString(dir.resolve("sensor.txt"), "240 180\n");
        BufferedImage img = new BufferedImage(240, 180, BufferedImage.TYPE_BYTE_GRAY);
        Files.createDirectories(dir.resolve("images"));
        ImageIO.write(img, "png", dir.resolve("images/a.png").toFile());
        ImageIO.write(img, "png", dir.resolve("images/b.png").toFile());
        Files.writeString(dir.resolve("images.txt"), "0.0 images/a.png\n0.5 images/b.png\n");
        Files.writeString(dir.resolve("imu.txt"), "0.2 0 0 9.8 0 0 0\n0.4 0 0 9.8 0 0 0\n0.6 0 0 9.8 0 0 0\n");
        try (var r = Formats.open(dir)) {
            Files.delete(dir.resolve("images/b.png"));
            Batch b = new Batch();
            int frames = 0, imu = 0;
            RecordingFormatException e = null;
            try {
                while (r.read(b)) {
                    frames += b.frames().size();
                    imu += b.imu().size();
                }
            } catch (RecordingFormatException x) {
                e = x;
            }
            assertTrue(e != null && e.getMessage().contains("images.txt: line 2: image"), String.valueOf(e));
            assertEquals(1, frames);
            assertEquals(2, imu, "the IMU samples at 0.2 and 0.4 s, before the missing image at 0.5 s");
        }
    }

    /** Exponent notation is read exactly whatever the mantissa's digits; without one, 13 integer digits are refused. */
    @Test
    void exponentNotationWithALongMantissa() throws Exception {
        folder("1633953691027209e-6 1 2 1\n1633953691027.210e-3 1 2 1\n");
        try (var r = Formats.open(dir)) {
            EventPacket ev = TestData.readAll(r);
            assertEquals(1633953691027209L, ev.t(0));
            assertEquals(1633953691027210L, ev.t(1));
        }
        folder("1234567890123 1 2 1\n");
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
            try (var r = Formats.open(dir)) {
                TestData.readAll(r);
            }
        });
        assertTrue(e.getMessage().contains("beyond 10^12 s"), e.getMessage());
    }

    @Test
    void badAuxiliaryFilesAreNamed() throws Exception {
        folder("0.1 1 2 1\n");
        Files.writeString(dir.resolve("imu.txt"), "0.1 1 2 3 4 5\n");
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(dir).close());
        assertTrue(e.getMessage().contains("imu.txt: line 1: expected gz (rad/s)"), e.getMessage());
        Files.delete(dir.resolve("imu.txt"));
        Files.writeString(dir.resolve("images.txt"), "0.0 images/missing.png\n");
        e = assertThrows(RecordingFormatException.class, () -> Formats.open(dir).close());
        assertTrue(e.getMessage().contains("images.txt: line 1: image") && e.getMessage().contains("does not exist"), e.getMessage());
    }

    @Test
    void sizeFromTheDataWhenNothingElseSaysIt() throws Exception {
        folder("0.1 17 2 1\n0.2 3 40 0\n");
        try (RecordingReader r = Formats.open(dir.resolve("events.txt"))) {
            assertEquals(18, r.geometry().width());
            assertEquals(41, r.geometry().height());
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(2, b.events().size(), "the size scan does not consume the events");
            assertEquals(100_000, b.events().t(0));
        }
    }
}
