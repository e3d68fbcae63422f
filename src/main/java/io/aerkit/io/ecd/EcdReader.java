package io.aerkit.io.ecd;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.text.LineScanner;
import io.aerkit.io.text.TextEventReader;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Event Camera Dataset (RPG, Mueggler et al.) folders: {@code events.txt} ({@code t x y p}, t in
 * seconds) streamed line by line; {@code images.txt} ({@code t path}) with the images decoded one
 * at a time as their time comes; {@code imu.txt} ({@code t ax ay az gx gy gz}, m/s² and rad/s,
 * converted to the g and °/s of {@link io.aerkit.event.ImuPacket}); {@code calib.txt} and
 * {@code groundtruth.txt} when present, exposed as {@link #calibration()} and {@link #groundTruth()}.
 *
 * <p>The dataset has no sensor size: it comes from aerkit's own {@code sensor.txt}
 * ({@code width height [camera]}, written by {@link EcdWriter}), else the first image, else one
 * pass over the events. Auxiliary files are small (thousands of lines) and are read at open.
 */
public final class EcdReader extends TextEventReader {
    static final double STANDARD_GRAVITY = 9.80665;

    private final Path dir;
    private final long[] imageT;
    private final Path[] imagePath;
    private final long[] imageLine;
    private int imagePos;
    private final EcdAux.Imu imu;
    private int imuPos;
    private final double[] calibration;
    private final io.aerkit.camera.CameraCalibration camera;
    private final EcdAux.Poses poses;

    EcdReader(Path dir, ReadOptions options) throws IOException {
        super(dir, options, dir.resolve("events.txt"), ' ', true);
        this.dir = dir;
        try {
            List<long[]> imgT = new ArrayList<>();
            List<Path> imgP = new ArrayList<>();
            Path images = dir.resolve("images.txt");
            if (Files.exists(images)) {
                try (LineScanner s = new LineScanner(images)) {
                    while (s.next()) {
                        if (s.isBlank() || s.startsWith('#')) continue;
                        long t = s.nextSecondsAsMicros(' ', "a time in seconds");
                        String rel = s.rest();
                        if (rel.isEmpty()) throw s.error("expected an image path after the time");
                        imgT.add(new long[] {t, s.lineNumber()});
                        imgP.add(dir.resolve(rel));
                    }
                }
            }
            imageT = new long[imgT.size()];
            imageLine = new long[imgT.size()];
            for (int i = 0; i < imageT.length; i++) {
                imageT[i] = imgT.get(i)[0];
                imageLine[i] = imgT.get(i)[1];
            }
            imagePath = imgP.toArray(new Path[0]);
            imu = EcdAux.readImu(dir.resolve("imu.txt"));
            calibration = EcdAux.readCalibration(dir.resolve("calib.txt"));
            camera = calibration == null ? null : EcdAux.camera(calibration, dir.resolve("calib.txt"));
            poses = EcdAux.readPoses(dir.resolve("groundtruth.txt"));
            SensorGeometry known = EcdAux.readSensor(dir.resolve("sensor.txt"));
            if (known == null && imagePath.length > 0) {
                Frame f = loadImage(0);
                known = SensorGeometry.of(f.width(), f.height());
            }
            initGeometry(known, "");
        } catch (IOException | RuntimeException e) {
            events.close();
            throw e;
        }
    }

    @Override public String format() { return "ECD"; }

    /** The folder. */
    public Path directory() { return dir; }

    /** calib.txt's values ({@code fx fy cx cy k1 k2 p1 p2 k3}, as many as the file has), or null. */
    public double[] calibrationValues() { return calibration == null ? null : calibration.clone(); }

    /**
     * calib.txt as a calibration: fx fy cx cy and the radtan coefficients k1 k2 p1 p2 k3 it has (four
     * values: no distortion); the image size is the sensor's.
     */
    @Override
    public java.util.Optional<io.aerkit.camera.CameraCalibration> calibration() { return java.util.Optional.ofNullable(camera); }

    /** groundtruth.txt's poses, or null when the folder has none. */
    public EcdAux.Poses groundTruth() { return poses; }

    @Override
    protected void appendAux(Batch chunk, long upToUs, boolean done) throws IOException {
        // in time order across the two, so that an image that cannot be read ends the chunk after
        // every IMU sample before it (an IMU sample at an image's time comes first)
        while (true) {
            boolean image = imagePos < imageT.length && (done || imageT[imagePos] <= upToUs);
            boolean sample = imuPos < imu.size() && (done || imu.t[imuPos] <= upToUs);
            if (sample && (!image || imu.t[imuPos] <= imageT[imagePos])) {
                int i = imuPos++;
                chunk.imu().add(imu.t[i], imu.ax[i], imu.ay[i], imu.az[i], imu.gx[i], imu.gy[i], imu.gz[i], Float.NaN);
            } else if (image) {
                chunk.frames().add(loadImage(imagePos++));
            } else {
                return;
            }
        }
    }

    @Override
    protected void seekAux(long timeUs) {
        imagePos = 0;
        while (imagePos < imageT.length && imageT[imagePos] < timeUs) imagePos++;
        imuPos = 0;
        while (imuPos < imu.size() && imu.t[imuPos] < timeUs) imuPos++;
    }

    /** Decodes image i as an 8- or 16-bit gray or 8-bit BGR frame stamped at its images.txt time. */
    private Frame loadImage(int i) throws IOException {
        Path p = imagePath[i];
        Path list = dir.resolve("images.txt");
        if (!Files.isRegularFile(p)) throw RecordingFormatException.atLine(list, imageLine[i], "image " + p + " does not exist");
        BufferedImage img;
        try {
            img = ImageIO.read(p.toFile());
        } catch (IOException | RuntimeException e) {
            throw RecordingFormatException.atLine(list, imageLine[i], "image " + p + " cannot be decoded: " + e.getMessage());
        }
        if (img == null) throw RecordingFormatException.atLine(list, imageLine[i], "image " + p + " is not in a format ImageIO reads");
        return EcdImages.toFrame(img, imageT[i]);
    }
}
