package io.aerkit.io.ecd;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.text.TextOut;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Writes an Event Camera Dataset folder: events.txt ({@code t x y p}, t in seconds with 6 decimals,
 * so µs read back exactly), images.txt with PNG images under {@code images/} (gray 8/16-bit and BGR
 * frames; PNG is lossless), imu.txt in m/s² and rad/s, calib.txt when {@link #setCalibration} was
 * given, and aerkit's sensor.txt ({@code width height camera}) so the size survives the round trip.
 *
 * <p>The format has no place for triggers, frame exposure times, frame positions, 4-channel frames,
 * temperature or magnetometer: what is not written is counted in {@link #skipped()}.
 */
public final class EcdWriter implements RecordingWriter {
    private final Path dir;
    private final TextOut events;
    private TextOut images;
    private TextOut imu;
    private int imageCount;
    private double[] calibration;
    private final DropCounts skipped = new DropCounts();

    EcdWriter(Path dir, WriteOptions options) throws IOException {
        this.dir = dir;
        // files left from another recording (images.txt, imu.txt, calib.txt, ...) would be read
        // back as part of this one; deleting them is not this writer's to decide
        if (Files.isDirectory(dir)) {
            try (java.util.stream.Stream<Path> entries = Files.list(dir)) {
                if (entries.findAny().isPresent()) {
                    throw new java.nio.file.FileAlreadyExistsException(dir.toString(), null,
                            "the folder is not empty (an Event Camera Dataset folder is written only into a new or empty folder, so that no file of another recording is mixed in)");
                }
            }
        }
        Files.createDirectories(dir);
        SensorGeometry g = options.geometry();
        try (TextOut s = new TextOut(dir.resolve("sensor.txt"))) {
            s.num(g.width()).ch(' ').num(g.height());
            if (!g.camera().isEmpty()) s.ch(' ').text(g.camera());
            s.newline();
        }
        events = new TextOut(dir.resolve("events.txt"));
    }

    /** Camera intrinsics for calib.txt: {@code fx fy cx cy [k1 k2 p1 p2 k3]}. */
    public void setCalibration(double... values) {
        if (values.length < 4 || values.length > 9) throw new IllegalArgumentException("calibration needs 4 to 9 values, got " + values.length);
        calibration = values.clone();
    }

    /** What the format could not hold, by kind. */
    @Override
    public DropCounts skipped() { return skipped; }

    @Override
    public void write(Batch batch) throws IOException {
        EventPacket e = batch.events();
        long[] ts = e.timestamps();
        short[] xs = e.xs();
        short[] ys = e.ys();
        byte[] ps = e.polarities();
        for (int i = e.offset(), end = e.offset() + e.size(); i < end; i++) {
            events.seconds(ts[i]).ch(' ').num(xs[i]).ch(' ').num(ys[i]).ch(' ').num(ps[i]).newline();
        }
        for (Frame f : batch.frames()) writeFrame(f);
        ImuPacket m = batch.imu();
        if (!m.isEmpty()) {
            if (imu == null) imu = new TextOut(dir.resolve("imu.txt"));
            for (int i = 0; i < m.size(); i++) {
                imu.seconds(m.t(i));
                imu.ch(' ').dbl(m.ax(i) * EcdReader.STANDARD_GRAVITY).ch(' ').dbl(m.ay(i) * EcdReader.STANDARD_GRAVITY)
                        .ch(' ').dbl(m.az(i) * EcdReader.STANDARD_GRAVITY);
                imu.ch(' ').dbl(Math.toRadians(m.gx(i))).ch(' ').dbl(Math.toRadians(m.gy(i))).ch(' ').dbl(Math.toRadians(m.gz(i)));
                imu.newline();
                if (!Float.isNaN(m.temperature(i))) skipped.increment("imu_temperature");
                if (!Float.isNaN(m.mx(i))) skipped.increment("imu_magnetometer");
            }
        }
        skipped.add("triggers", batch.triggers().size());
    }

    private void writeFrame(Frame f) throws IOException {
        BufferedImage img = EcdImages.toImage(f);
        if (img == null) {
            skipped.increment("frames_unsupported_layout");
            return;
        }
        if (f.exposureStartUs() != f.timestampUs() || f.exposureEndUs() != f.timestampUs()) skipped.increment("frame_exposure_times");
        if (f.positionX() != 0 || f.positionY() != 0) skipped.increment("frame_positions");
        if (images == null) {
            images = new TextOut(dir.resolve("images.txt"));
            Files.createDirectories(dir.resolve("images"));
        }
        String name = String.format(Locale.ROOT, "images/frame_%08d.png", imageCount++);
        if (!ImageIO.write(img, "png", dir.resolve(name).toFile())) throw new IOException("no PNG writer for " + f);
        images.seconds(f.timestampUs()).ch(' ').text(name).newline();
    }

    @Override
    public void close() throws IOException {
        events.close();
        if (images != null) images.close();
        if (imu != null) imu.close();
        if (calibration != null) {
            try (TextOut c = new TextOut(dir.resolve("calib.txt"))) {
                for (int i = 0; i < calibration.length; i++) {
                    if (i > 0) c.ch(' ');
                    c.dbl(calibration[i]);
                }
                c.newline();
            }
        }
    }
}
