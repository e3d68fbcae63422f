package io.aerkit.camera;

import io.aerkit.event.SensorGeometry;

import java.util.Arrays;
import java.util.Locale;
import java.util.Optional;

/**
 * A camera's geometry, immutable: the pinhole intrinsics {@code fx, fy, cx, cy} in pixels (pixel
 * centres at integer coordinates, (0,0) the top-left pixel, as OpenCV and ROS), a lens distortion
 * model, the image size it was calibrated for, and optionally the rotation and time offset from
 * the IMU to the camera.
 *
 * <p>Distortion acts on normalised coordinates {@code (x, y) = ((u - cx)/fx, (v - cy)/fy)}:
 * <ul>
 * <li>{@link Distortion#RADTAN} (OpenCV's default model, ROS's plumb_bob, Kalibr's radtan), coefficients
 *     {@code k1, k2, p1, p2, k3}: {@code r² = x²+y²}, {@code x' = x(1+k1r²+k2r⁴+k3r⁶) + 2p1xy + p2(r²+2x²)},
 *     {@code y' = y(1+k1r²+k2r⁴+k3r⁶) + p1(r²+2y²) + 2p2xy};</li>
 * <li>{@link Distortion#EQUIDISTANT} (OpenCV's fisheye module, ROS's equidistant, Kalibr's
 *     equidistant), coefficients {@code k1..k4}: {@code θ = atan r}, {@code θd = θ(1+k1θ²+k2θ⁴+k3θ⁶+k4θ⁸)},
 *     {@code (x', y') = (θd/r)(x, y)};</li>
 * <li>{@link Distortion#NONE}.</li>
 * </ul>
 * {@link #undistort} inverts the distortion by Newton iterations (converged to 1e-12 in normalised
 * coordinates, far below 0.001 px), and maps back through the same K: the rectified image has the
 * camera matrix of the raw one (OpenCV's {@code undistortPoints} with {@code P = K}).
 *
 * <p>IMU to camera: {@link #imuToCamera()} is the rotation {@code R_cam_imu} (row-major 3×3) that
 * takes a vector in the IMU frame into the camera frame (Kalibr's {@code T_cam_imu} rotation part);
 * {@link #timeshiftCamImuUs()} follows Kalibr's {@code timeshift_cam_imu}: {@code t_imu = t_cam + shift}.
 */
public final class CameraCalibration {
    /** The lens distortion models. */
    public enum Distortion {
        NONE(0), RADTAN(5), EQUIDISTANT(4);

        /** How many coefficients the model has. */
        public final int coefficients;

        Distortion(int n) { coefficients = n; }
    }

    private final double fx, fy, cx, cy;
    private final Distortion distortion;
    private final double[] k;
    private final int width, height;
    private final double[] rImuToCam;
    private final double timeshiftUs;
    private final String source;

    private CameraCalibration(double fx, double fy, double cx, double cy, Distortion d, double[] k, int width, int height,
                              double[] r, double timeshiftUs, String source) {
        this.fx = fx;
        this.fy = fy;
        this.cx = cx;
        this.cy = cy;
        this.distortion = d;
        this.k = k;
        this.width = width;
        this.height = height;
        this.rImuToCam = r;
        this.timeshiftUs = timeshiftUs;
        this.source = source;
    }

    /**
     * A calibration without the IMU part. {@code coeffs} may be shorter than the model's count (the
     * rest are 0: OpenCV's 4-coefficient radtan has no k3); {@code width, height} of 0 mean the size is
     * not known (it is then the sensor's). {@code source} says where it came from ("--calib", a file).
     */
    public static CameraCalibration of(double fx, double fy, double cx, double cy, Distortion d, double[] coeffs,
                                       int width, int height, String source) {
        if (!(fx > 0) || !(fy > 0) || !Double.isFinite(fx) || !Double.isFinite(fy)) {
            throw new IllegalArgumentException("focal lengths must be positive and finite, got fx=" + fx + " fy=" + fy);
        }
        if (!Double.isFinite(cx) || !Double.isFinite(cy)) throw new IllegalArgumentException("principal point not finite: " + cx + ", " + cy);
        if (d == null) throw new IllegalArgumentException("no distortion model");
        double[] c = coeffs == null ? new double[0] : coeffs;
        if (c.length > d.coefficients) {
            throw new IllegalArgumentException(d.name().toLowerCase(Locale.ROOT) + " distortion takes at most " + d.coefficients
                    + " coefficients, got " + c.length);
        }
        for (double v : c) if (!Double.isFinite(v)) throw new IllegalArgumentException("distortion coefficient not finite: " + Arrays.toString(c));
        if (width < 0 || height < 0 || (width == 0) != (height == 0)) {
            throw new IllegalArgumentException("image size must be both positive or both 0 (unknown), got " + width + "x" + height);
        }
        return new CameraCalibration(fx, fy, cx, cy, d, Arrays.copyOf(c, d.coefficients), width, height, null, 0,
                source == null ? "" : source);
    }

    /**
     * This calibration with the IMU-to-camera rotation {@code rCamImu} (row-major 3×3, orthonormal
     * within 1e-6, determinant +1) and the time shift {@code t_imu = t_cam + shiftUs}.
     */
    public CameraCalibration withImu(double[] rCamImu, double shiftUs) {
        if (rCamImu == null || rCamImu.length != 9) throw new IllegalArgumentException("the IMU-to-camera rotation needs 9 values");
        Rotations.checkRotation(rCamImu);
        if (!Double.isFinite(shiftUs)) throw new IllegalArgumentException("time shift not finite: " + shiftUs);
        return new CameraCalibration(fx, fy, cx, cy, distortion, k, width, height, rCamImu.clone(), shiftUs, source);
    }

    /** This calibration said to come from {@code source}. */
    public CameraCalibration withSource(String s) {
        return new CameraCalibration(fx, fy, cx, cy, distortion, k, width, height, rImuToCam, timeshiftUs, s);
    }

    /** This calibration with the image size of {@code g} when its own is unknown. */
    public CameraCalibration withSizeOf(SensorGeometry g) {
        if (width != 0) return this;
        return new CameraCalibration(fx, fy, cx, cy, distortion, k, g.width(), g.height(), rImuToCam, timeshiftUs, source);
    }

    public double fx() { return fx; }
    public double fy() { return fy; }
    public double cx() { return cx; }
    public double cy() { return cy; }
    public Distortion distortion() { return distortion; }
    /** The model's coefficients (a copy): k1,k2,p1,p2,k3 for radtan, k1..k4 for equidistant, none for NONE. */
    public double[] coefficients() { return k.clone(); }
    /** Calibrated image width, 0 when unknown. */
    public int width() { return width; }
    public int height() { return height; }
    public boolean hasImageSize() { return width > 0; }
    /** Where the calibration came from, e.g. "--calib" or a file name. */
    public String source() { return source; }

    /** R_cam_imu, row-major (a copy), when the calibration has the IMU part. */
    public Optional<double[]> imuToCamera() { return rImuToCam == null ? Optional.empty() : Optional.of(rImuToCam.clone()); }

    /** Kalibr's timeshift_cam_imu in µs: {@code t_imu = t_cam + shift}; 0 without the IMU part. */
    public double timeshiftCamImuUs() { return timeshiftUs; }

    /** The camera matrix K, row-major 3×3. */
    public double[] cameraMatrix() { return new double[]{fx, 0, cx, 0, fy, cy, 0, 0, 1}; }

    /**
     * Checks that the calibration was made for this sensor's size (a calibration without a size
     * fits any); throws {@link IllegalArgumentException} naming both sizes and the source.
     */
    public void checkFits(SensorGeometry g) {
        if (width != 0 && (width != g.width() || height != g.height())) {
            throw new IllegalArgumentException("the calibration" + (source.isEmpty() ? "" : " from " + source) + " is for a "
                    + width + "x" + height + " image, the sensor is " + g.width() + "x" + g.height());
        }
    }

    // ---- points ---------------------------------------------------------------------------

    /** Distorts normalised coordinates {@code (x, y)} into {@code out[0..1]} (normalised). */
    public void distortNormalized(double x, double y, double[] out) {
        switch (distortion) {
            case NONE -> { out[0] = x; out[1] = y; }
            case RADTAN -> {
                double r2 = x * x + y * y;
                double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
                out[0] = x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
                out[1] = y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
            }
            case EQUIDISTANT -> {
                double r = Math.sqrt(x * x + y * y);
                if (r < 1e-15) { out[0] = x; out[1] = y; return; }
                double th = Math.atan(r);
                double s = thetaDistorted(th) / r;
                out[0] = x * s;
                out[1] = y * s;
            }
        }
    }

    private double thetaDistorted(double th) {
        double t2 = th * th;
        return th * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
    }

    /**
     * Inverts {@link #distortNormalized}: the undistorted normalised coordinates whose distortion is
     * {@code (xd, yd)}, into {@code out[0..1]}. Returns false (and the best estimate) when the
     * iteration did not converge, which happens only far outside the calibrated field of view.
     */
    public boolean undistortNormalized(double xd, double yd, double[] out) {
        switch (distortion) {
            case NONE -> { out[0] = xd; out[1] = yd; return true; }
            case EQUIDISTANT -> { return undistortEquidistant(xd, yd, out); }
            default -> { return undistortRadtan(xd, yd, out); }
        }
    }

    private boolean undistortEquidistant(double xd, double yd, double[] out) {
        double rd = Math.sqrt(xd * xd + yd * yd);
        if (rd < 1e-15) { out[0] = xd; out[1] = yd; return true; }
        // θd = θ(1 + k1θ² + …) solved for θ by Newton from θ = θd; θ stays inside (−π/2, π/2)
        double th = Math.min(rd, Math.PI / 2 - 1e-9);
        boolean ok = false;
        for (int it = 0; it < 50; it++) {
            double t2 = th * th;
            double f = thetaDistorted(th) - rd;
            double df = 1 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
            if (df == 0 || !Double.isFinite(df)) break;
            double step = f / df;
            th -= step;
            if (Math.abs(step) < 1e-14) { ok = true; break; }
        }
        ok &= th >= 0 && th < Math.PI / 2;
        double s = Math.tan(th) / rd;
        out[0] = xd * s;
        out[1] = yd * s;
        return ok;
    }

    private boolean undistortRadtan(double xd, double yd, double[] out) {
        // Newton on F(x, y) = distort(x, y) − (xd, yd), from the undistorted point itself
        double x = xd;
        double y = yd;
        double[] d = new double[2];
        for (int it = 0; it < 100; it++) {
            distortNormalized(x, y, d);
            double ex = d[0] - xd;
            double ey = d[1] - yd;
            if (Math.abs(ex) < 1e-13 && Math.abs(ey) < 1e-13) { out[0] = x; out[1] = y; return true; }
            double r2 = x * x + y * y;
            double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
            double dRadial = k[0] + r2 * (2 * k[1] + r2 * 3 * k[4]); // d radial / d r², times 2x or 2y below
            double j00 = radial + 2 * x * x * dRadial + 2 * k[2] * y + 6 * k[3] * x;
            double j01 = 2 * x * y * dRadial + 2 * k[2] * x + 2 * k[3] * y;
            double j10 = 2 * x * y * dRadial + 2 * k[2] * x + 2 * k[3] * y;
            double j11 = radial + 2 * y * y * dRadial + 6 * k[2] * y + 2 * k[3] * x;
            double det = j00 * j11 - j01 * j10;
            if (det == 0 || !Double.isFinite(det)) break;
            x -= (j11 * ex - j01 * ey) / det;
            y -= (j00 * ey - j10 * ex) / det;
            if (!Double.isFinite(x) || !Double.isFinite(y)) break;
        }
        out[0] = x;
        out[1] = y;
        return false;
    }

    /** Distorts pixel {@code (u, v)} of the rectified (undistorted) image into the raw image: {@code out[0..1]}. */
    public void distort(double u, double v, double[] out) {
        distortNormalized((u - cx) / fx, (v - cy) / fy, out);
        out[0] = fx * out[0] + cx;
        out[1] = fy * out[1] + cy;
    }

    /**
     * Undistorts raw pixel {@code (u, v)} into the rectified image (same K): {@code out[0..1]};
     * false when the inversion did not converge.
     */
    public boolean undistort(double u, double v, double[] out) {
        boolean ok = undistortNormalized((u - cx) / fx, (v - cy) / fy, out);
        out[0] = fx * out[0] + cx;
        out[1] = fy * out[1] + cy;
        return ok;
    }

    /** Projects the camera-frame point (X, Y, Z), Z &gt; 0, to a raw (distorted) pixel: {@code out[0..1]}. */
    public void project(double x, double y, double z, double[] out) {
        if (!(z > 0)) throw new IllegalArgumentException("a point behind or on the camera plane: Z=" + z);
        distortNormalized(x / z, y / z, out);
        out[0] = fx * out[0] + cx;
        out[1] = fy * out[1] + cy;
    }

    /** The ray of raw pixel (u, v): {@code out[0..2] = (x, y, 1)}, undistorted normalised coordinates; false as {@link #undistort}. */
    public boolean unproject(double u, double v, double[] out) {
        double[] n = new double[2];
        boolean ok = undistortNormalized((u - cx) / fx, (v - cy) / fy, n);
        out[0] = n[0];
        out[1] = n[1];
        out[2] = 1;
        return ok;
    }

    // ---- value semantics ----------------------------------------------------------------------

    /** Every value that shapes the geometry, for state checks and equality. */
    public double[] signature() {
        double[] s = new double[4 + 1 + k.length + 2 + 9 + 1];
        s[0] = fx; s[1] = fy; s[2] = cx; s[3] = cy;
        s[4] = distortion.ordinal();
        System.arraycopy(k, 0, s, 5, k.length);
        int i = 5 + k.length;
        s[i++] = width;
        s[i++] = height;
        if (rImuToCam != null) System.arraycopy(rImuToCam, 0, s, i, 9);
        s[i + 9] = timeshiftUs;
        return s;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CameraCalibration c && Arrays.equals(signature(), c.signature()) && (rImuToCam == null) == (c.rImuToCam == null);
    }

    @Override
    public int hashCode() { return Arrays.hashCode(signature()); }

    /** One line: "fx=… fy=… cx=… cy=…, radtan k1=… …, 346x260, from FILE". */
    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "fx=%.4f fy=%.4f cx=%.4f cy=%.4f, %s", fx, fy, cx, cy,
                distortion.name().toLowerCase(Locale.ROOT)));
        String[] names = distortion == Distortion.RADTAN ? new String[]{"k1", "k2", "p1", "p2", "k3"} : new String[]{"k1", "k2", "k3", "k4"};
        for (int i = 0; i < k.length; i++) sb.append(String.format(Locale.ROOT, " %s=%.6g", names[i], k[i]));
        sb.append(", ").append(width == 0 ? "image size not given" : width + "x" + height);
        if (rImuToCam != null) sb.append(String.format(Locale.ROOT, ", IMU-to-camera rotation, timeshift_cam_imu %.1f µs", timeshiftUs));
        if (!source.isEmpty()) sb.append(", from ").append(source);
        return sb.toString();
    }
}
