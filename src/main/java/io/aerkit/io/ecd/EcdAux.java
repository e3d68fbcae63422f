package io.aerkit.io.ecd;

import io.aerkit.event.SensorGeometry;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.text.LineScanner;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

/** The small files of an Event Camera Dataset folder: imu.txt, calib.txt, groundtruth.txt, sensor.txt. */
public final class EcdAux {
    private EcdAux() { }

    /** IMU samples in aerkit's units (g, °/s), converted from the dataset's m/s² and rad/s. */
    static final class Imu {
        long[] t = new long[0];
        float[] ax = new float[0], ay = new float[0], az = new float[0];
        float[] gx = new float[0], gy = new float[0], gz = new float[0];
        int size;

        int size() { return size; }

        void add(long tUs, double[] v) {
            if (size == t.length) {
                int c = Math.max(16, size * 2);
                t = Arrays.copyOf(t, c);
                ax = Arrays.copyOf(ax, c); ay = Arrays.copyOf(ay, c); az = Arrays.copyOf(az, c);
                gx = Arrays.copyOf(gx, c); gy = Arrays.copyOf(gy, c); gz = Arrays.copyOf(gz, c);
            }
            t[size] = tUs;
            ax[size] = (float) (v[0] / EcdReader.STANDARD_GRAVITY);
            ay[size] = (float) (v[1] / EcdReader.STANDARD_GRAVITY);
            az[size] = (float) (v[2] / EcdReader.STANDARD_GRAVITY);
            gx[size] = (float) Math.toDegrees(v[3]);
            gy[size] = (float) Math.toDegrees(v[4]);
            gz[size] = (float) Math.toDegrees(v[5]);
            size++;
        }
    }

    /**
     * groundtruth.txt: time (µs), position (m) and orientation quaternion per line
     * ({@code t px py pz qx qy qz qw}), as parallel arrays.
     */
    public static final class Poses {
        private long[] t = new long[16];
        private double[] v = new double[16 * 7];
        private int size;

        public int size() { return size; }
        public long t(int i) { return t[i]; }
        /** Component c of pose i: 0..2 = px, py, pz; 3..6 = qx, qy, qz, qw. */
        public double get(int i, int c) { return v[i * 7 + c]; }

        void add(long tUs, double[] p) {
            if (size == t.length) {
                t = Arrays.copyOf(t, size * 2);
                v = Arrays.copyOf(v, size * 2 * 7);
            }
            t[size] = tUs;
            System.arraycopy(p, 0, v, size * 7, 7);
            size++;
        }
    }

    static Imu readImu(Path file) throws IOException {
        Imu imu = new Imu();
        if (!Files.exists(file)) return imu;
        double[] v = new double[6];
        try (LineScanner s = new LineScanner(file)) {
            String[] names = {"ax (m/s²)", "ay (m/s²)", "az (m/s²)", "gx (rad/s)", "gy (rad/s)", "gz (rad/s)"};
            while (s.next()) {
                if (s.isBlank() || s.startsWith('#')) continue;
                long t = s.nextSecondsAsMicros(' ', "a time in seconds");
                for (int k = 0; k < 6; k++) v[k] = s.nextDouble(' ', names[k]);
                s.expectEnd("t ax ay az gx gy gz");
                imu.add(t, v);
            }
        }
        return imu;
    }

    static double[] readCalibration(Path file) throws IOException {
        if (!Files.exists(file)) return null;
        double[] c = new double[9];
        int n = 0;
        try (LineScanner s = new LineScanner(file)) {
            while (s.next()) {
                if (s.isBlank() || s.startsWith('#')) continue;
                while (!s.atEnd()) {
                    if (n == c.length) throw s.error("more than 9 values (expected fx fy cx cy k1 k2 p1 p2 k3)");
                    c[n++] = s.nextDouble(' ', "a calibration value");
                }
            }
            if (n < 4) throw RecordingFormatException.atLine(file, Math.max(1, s.lineNumber()), "expected at least fx fy cx cy, found " + n + " values");
        }
        return Arrays.copyOf(c, n);
    }

    /** calib.txt's values as a calibration (radtan with the coefficients given; none with four values). */
    static io.aerkit.camera.CameraCalibration camera(double[] c, Path file) throws IOException {
        double[] d = Arrays.copyOfRange(c, 4, c.length);
        try {
            return io.aerkit.camera.CameraCalibration.of(c[0], c[1], c[2], c[3],
                    d.length == 0 ? io.aerkit.camera.CameraCalibration.Distortion.NONE : io.aerkit.camera.CameraCalibration.Distortion.RADTAN,
                    d, 0, 0, file + " (ECD calib.txt)");
        } catch (IllegalArgumentException e) {
            throw RecordingFormatException.atLine(file, 1, e.getMessage());
        }
    }

    static Poses readPoses(Path file) throws IOException {
        if (!Files.exists(file)) return null;
        Poses poses = new Poses();
        double[] p = new double[7];
        String[] names = {"px", "py", "pz", "qx", "qy", "qz", "qw"};
        try (LineScanner s = new LineScanner(file)) {
            while (s.next()) {
                if (s.isBlank() || s.startsWith('#')) continue;
                long t = s.nextSecondsAsMicros(' ', "a time in seconds");
                for (int k = 0; k < 7; k++) p[k] = s.nextDouble(' ', names[k]);
                s.expectEnd("t px py pz qx qy qz qw");
                poses.add(t, p);
            }
        }
        return poses;
    }

    /** aerkit's sensor.txt: {@code width height [camera]}, or null when absent. */
    static SensorGeometry readSensor(Path file) throws IOException {
        if (!Files.exists(file)) return null;
        try (LineScanner s = new LineScanner(file)) {
            while (s.next()) {
                if (s.isBlank() || s.startsWith('#')) continue;
                long w = s.nextLong(' ', "a width");
                long h = s.nextLong(' ', "a height");
                if (w <= 0 || h <= 0 || w > 32767 || h > 32767) throw s.error("impossible sensor size " + w + "x" + h);
                return new SensorGeometry((int) w, (int) h, s.rest());
            }
            throw RecordingFormatException.atLine(file, Math.max(1, s.lineNumber()), "expected 'width height [camera]'" + (s.lineNumber() == 0 ? " (the file is empty)" : ""));
        }
    }
}
