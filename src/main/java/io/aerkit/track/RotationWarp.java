package io.aerkit.track;

import io.aerkit.camera.CameraCalibration;

/**
 * Where a still scene point's image goes when the camera rotates: {@code u1 = Nor(K·Rᵀ·K⁻¹·u0)} in
 * undistorted pixels, for the rotation R from the camera frame at t1 to the frame at t0 (what
 * {@link io.aerkit.camera.GyroIntegrator#relative} gives), with the lens distortion taken off
 * before and put back after when the calibration has one. Without a calibration the principal point
 * is the sensor centre and the focal length the sensor width (it matters only for rotations about
 * axes other than the optical one). Not thread-safe.
 */
final class RotationWarp {
    private final CameraCalibration calib;
    private final double fx;
    private final double fy;
    private final double cx;
    private final double cy;
    private final double[] hm = new double[9];
    private final double[] tmp = new double[2];

    RotationWarp(CameraCalibration c, int width, int height) {
        boolean distorted = c != null && c.distortion() != CameraCalibration.Distortion.NONE;
        calib = distorted ? c : null;
        fx = c != null ? c.fx() : width;
        fy = c != null ? c.fy() : width;
        cx = c != null ? c.cx() : (width - 1) / 2.0;
        cy = c != null ? c.cy() : (height - 1) / 2.0;
    }

    /** Sets the rotation (row-major 3×3 R, so that a still point X0 is X1 = Rᵀ X0). */
    void prepare(double[] r) {
        // H = K Rᵀ K⁻¹, K⁻¹ = [1/fx 0 -cx/fx; 0 1/fy -cy/fy; 0 0 1]
        double[] a = new double[9]; // Rᵀ
        for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) a[3 * i + j] = r[3 * j + i];
        double[] kr = new double[9]; // K·Rᵀ
        for (int j = 0; j < 3; j++) {
            kr[j] = fx * a[j] + cx * a[6 + j];
            kr[3 + j] = fy * a[3 + j] + cy * a[6 + j];
            kr[6 + j] = a[6 + j];
        }
        for (int i = 0; i < 3; i++) {
            hm[3 * i] = kr[3 * i] / fx;
            hm[3 * i + 1] = kr[3 * i + 1] / fy;
            hm[3 * i + 2] = -kr[3 * i] * cx / fx - kr[3 * i + 1] * cy / fy + kr[3 * i + 2];
        }
    }

    /** The image at t1 of raw pixel (u, v) at t0, into {@code out[0..1]}. */
    void map(double u, double v, double[] out) {
        if (calib != null) {
            calib.undistort(u, v, tmp);
            u = tmp[0];
            v = tmp[1];
        }
        double z = hm[6] * u + hm[7] * v + hm[8];
        double x = (hm[0] * u + hm[1] * v + hm[2]) / z;
        double y = (hm[3] * u + hm[4] * v + hm[5]) / z;
        if (calib != null) {
            calib.distort(x, y, out);
        } else {
            out[0] = x;
            out[1] = y;
        }
    }
}
