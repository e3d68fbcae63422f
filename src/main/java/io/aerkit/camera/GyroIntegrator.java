package io.aerkit.camera;

/**
 * The camera's orientation from its gyroscope: the angular rates of the IMU, turned into the camera
 * frame by {@code R_cam_imu} and put on the camera's clock by Kalibr's time shift
 * ({@code t_cam = t_imu − shift}), integrated as a unit quaternion, bias-free (the rates are taken
 * as they come): between two samples the rate is the mean of the two (the trapezoid rule), after the
 * last sample it is held. The orientation is that of the camera relative to where it was at the
 * first sample (identity until then), {@code dq/dt = ½ q ⊗ (0, ω)} with ω in the camera frame.
 * Samples not after the previous one are ignored (counted). Not thread-safe.
 */
public final class GyroIntegrator {
    private final double[] rCamImu;
    private final double shiftUs;
    private final double[] q = {1, 0, 0, 0};
    private double tq = Double.NaN;
    private final double[] omega = new double[3]; // rad/µs, camera frame, of the last sample
    private long ignored;
    private final double[] tmp = new double[4];

    /** {@code rCamImu} row-major 3×3 (null: the IMU axes are the camera's), {@code shiftUs} Kalibr's timeshift_cam_imu. */
    public GyroIntegrator(double[] rCamImu, double shiftUs) {
        this.rCamImu = rCamImu == null ? null : rCamImu.clone();
        this.shiftUs = shiftUs;
    }

    /** A sample: IMU time {@code tImuUs}, rates in °/s about the IMU's axes. */
    public void add(long tImuUs, double gxDeg, double gyDeg, double gzDeg) {
        double t = tImuUs - shiftUs;
        double k = Math.toRadians(1) * 1e-6;
        double wx = gxDeg * k;
        double wy = gyDeg * k;
        double wz = gzDeg * k;
        if (rCamImu != null) {
            double[] r = rCamImu;
            double ax = r[0] * wx + r[1] * wy + r[2] * wz;
            double ay = r[3] * wx + r[4] * wy + r[5] * wz;
            double az = r[6] * wx + r[7] * wy + r[8] * wz;
            wx = ax;
            wy = ay;
            wz = az;
        }
        if (!Double.isNaN(tq)) {
            if (!(t > tq)) {
                ignored++;
                return;
            }
            double dt = t - tq;
            rotate(q, 0.5 * (omega[0] + wx) * dt, 0.5 * (omega[1] + wy) * dt, 0.5 * (omega[2] + wz) * dt, q);
        }
        tq = t;
        omega[0] = wx;
        omega[1] = wy;
        omega[2] = wz;
    }

    /** True once a sample came. */
    public boolean hasData() { return !Double.isNaN(tq); }

    /** Samples ignored for not coming after the previous one. */
    public long ignored() { return ignored; }

    /** The orientation at camera time {@code tUs} into {@code out} (w, x, y, z): the last sample's, the rate held since (or before). */
    public void orientationAt(double tUs, double[] out) {
        if (Double.isNaN(tq)) {
            out[0] = 1; out[1] = 0; out[2] = 0; out[3] = 0;
            return;
        }
        double dt = tUs - tq;
        rotate(q, omega[0] * dt, omega[1] * dt, omega[2] * dt, out);
    }

    /** out = q ⊗ exp(φ/2) for the rotation vector φ (rad), normalised; out may be q. */
    private void rotate(double[] a, double px, double py, double pz, double[] out) {
        double ang = Math.sqrt(px * px + py * py + pz * pz);
        double bw;
        double s;
        if (ang < 1e-12) {
            bw = 1;
            s = 0.5;
        } else {
            bw = Math.cos(ang / 2);
            s = Math.sin(ang / 2) / ang;
        }
        double bx = px * s;
        double by = py * s;
        double bz = pz * s;
        double[] r = tmp;
        r[0] = a[0] * bw - a[1] * bx - a[2] * by - a[3] * bz;
        r[1] = a[0] * bx + a[1] * bw + a[2] * bz - a[3] * by;
        r[2] = a[0] * by - a[1] * bz + a[2] * bw + a[3] * bx;
        r[3] = a[0] * bz + a[1] * by - a[2] * bx + a[3] * bw;
        double norm = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        for (int i = 0; i < 4; i++) out[i] = r[i] / norm;
    }

    /**
     * The rotation from orientation {@code q0} to {@code q1}, {@code R0ᵀ·R1} (row-major 3×3, into
     * {@code r9}): it takes a direction in the camera frame at q1 into the frame at q0, so a still
     * point X0 in the first frame is {@code X1 = (R0ᵀR1)ᵀ X0} in the second.
     */
    public static void relative(double[] q0, double[] q1, double[] r9) {
        // c = conj(q0) ⊗ q1
        double aw = q0[0], ax = -q0[1], ay = -q0[2], az = -q0[3];
        double bw = q1[0], bx = q1[1], by = q1[2], bz = q1[3];
        double w = aw * bw - ax * bx - ay * by - az * bz;
        double x = aw * bx + ax * bw + ay * bz - az * by;
        double y = aw * by - ax * bz + ay * bw + az * bx;
        double z = aw * bz + ax * by - ay * bx + az * bw;
        double[] r = Rotations.fromQuaternion(w, x, y, z);
        System.arraycopy(r, 0, r9, 0, 9);
    }

    /** The state: orientation, time, last rate, ignored count (for a filter's saveState). */
    public double[] state() {
        return new double[]{q[0], q[1], q[2], q[3], tq, omega[0], omega[1], omega[2], ignored};
    }

    /** Sets what {@link #state} gave. */
    public void restore(double[] s) {
        System.arraycopy(s, 0, q, 0, 4);
        tq = s[4];
        System.arraycopy(s, 5, omega, 0, 3);
        ignored = (long) s[8];
    }
}
