package io.aerkit.camera;

import io.aerkit.camera.CameraCalibration.Distortion;
import io.aerkit.marker.OpenCvNative;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.TermCriteria;

import java.util.Locale;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@link CameraCalibration#undistort} against OpenCV's {@code undistortPointsIter} (radtan) and
 * {@code fisheye.undistortPoints} (equidistant), both with R = I and P = K (rectified to the same
 * camera matrix), at every pixel of the sensor, for realistic and extreme lenses; and the round
 * trip distort(undistort(p)) = p. OpenCV is run with up to 200 iterations and a tight tolerance so
 * that its own answer is converged (its defaults of 5 and 10 iterations are not, for strong lenses).
 */
class CameraCalibrationOpenCvTest {
    private static final double TOLERANCE_PX = 0.01;

    @BeforeAll
    static void loadOpenCv() { OpenCvNative.load(); }

    static Stream<Arguments> models() {
        return Stream.of(
                Arguments.of("DAVIS346-like (4.5 mm lens)", CameraCalibration.of(320.5, 319.8, 171.2, 131.9, Distortion.RADTAN,
                        new double[]{-0.362, 0.161, 2.1e-4, -3.4e-4, -0.031}, 346, 260, "test")),
                Arguments.of("DVS128-like", CameraCalibration.of(122.4, 121.9, 63.1, 64.7, Distortion.RADTAN,
                        new double[]{-0.283, 0.094, -0.0011, 0.0007}, 128, 128, "test")),
                Arguments.of("mild barrel", CameraCalibration.of(200, 200, 119.5, 89.5, Distortion.RADTAN,
                        new double[]{-0.1}, 240, 180, "test")),
                Arguments.of("strong barrel", CameraCalibration.of(250, 250, 172.5, 129.5, Distortion.RADTAN,
                        new double[]{-0.35, 0.12, 0, 0, 0}, 346, 260, "test")),
                Arguments.of("pincushion", CameraCalibration.of(200, 201, 121.0, 88.0, Distortion.RADTAN,
                        new double[]{0.15, 0.02, 0, 0, 0.004}, 240, 180, "test")),
                Arguments.of("tangential", CameraCalibration.of(210, 208, 118.2, 91.6, Distortion.RADTAN,
                        new double[]{-0.05, 0, 0.01, -0.008, 0}, 240, 180, "test")),
                Arguments.of("fisheye (Kalibr-like, DAVIS346)", CameraCalibration.of(180.3, 180.1, 170.4, 128.8, Distortion.EQUIDISTANT,
                        new double[]{-0.021, 0.012, -0.0052, 0.0011}, 346, 260, "test")),
                Arguments.of("strong fisheye", CameraCalibration.of(150, 150, 172.5, 129.5, Distortion.EQUIDISTANT,
                        new double[]{0.05, -0.01, 0.002, -0.0003}, 346, 260, "test")));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("models")
    void undistortEqualsOpenCvAtEveryPixel(String name, CameraCalibration c) {
        int w = c.width();
        int h = c.height();
        int n = w * h;
        double[] pts = new double[2 * n];
        for (int y = 0, i = 0; y < h; y++) for (int x = 0; x < w; x++, i++) { pts[2 * i] = x; pts[2 * i + 1] = y; }
        double[] cv = openCvUndistort(c, pts);
        double[] u = new double[2];
        double[] back = new double[2];
        double worst = 0;
        double worstTrip = 0;
        for (int i = 0; i < n; i++) {
            assertTrue(c.undistort(pts[2 * i], pts[2 * i + 1], u), name + ": no convergence at " + pts[2 * i] + "," + pts[2 * i + 1]);
            double e = Math.hypot(u[0] - cv[2 * i], u[1] - cv[2 * i + 1]);
            worst = Math.max(worst, e);
            assertTrue(e <= TOLERANCE_PX, String.format(Locale.ROOT, "%s: pixel (%.0f, %.0f): aerkit (%.5f, %.5f), OpenCV (%.5f, %.5f)",
                    name, pts[2 * i], pts[2 * i + 1], u[0], u[1], cv[2 * i], cv[2 * i + 1]));
            c.distort(u[0], u[1], back);
            double trip = Math.hypot(back[0] - pts[2 * i], back[1] - pts[2 * i + 1]);
            worstTrip = Math.max(worstTrip, trip);
            assertTrue(trip <= TOLERANCE_PX, name + ": distort(undistort(p)) is " + trip + " px from p at " + pts[2 * i] + "," + pts[2 * i + 1]);
        }
        System.out.printf(Locale.ROOT, "calibration vs OpenCV, %s: %d pixels, largest difference %.2e px, round trip %.2e px%n",
                name, n, worst, worstTrip);
    }

    /** The rectified points of a dense grid over and beyond the image distort back onto themselves (the other direction of the round trip). */
    @ParameterizedTest(name = "{0}")
    @MethodSource("models")
    void undistortInvertsDistort(String name, CameraCalibration c) {
        double[] d = new double[2];
        double[] u = new double[2];
        for (double y = 0; y < c.height(); y += 0.37) {
            for (double x = 0; x < c.width(); x += 0.41) {
                c.undistort(x, y, u);   // a rectified point whose distorted image is on the sensor
                c.distort(u[0], u[1], d);
                c.undistort(d[0], d[1], d);
                assertEquals(u[0], d[0], TOLERANCE_PX, name);
                assertEquals(u[1], d[1], TOLERANCE_PX, name);
            }
        }
    }

    /** project(unproject(p)) = p, and the ray is (x, y, 1). */
    @ParameterizedTest(name = "{0}")
    @MethodSource("models")
    void projectInvertsUnproject(String name, CameraCalibration c) {
        double[] ray = new double[3];
        double[] p = new double[2];
        for (int y = 0; y < c.height(); y += 7) {
            for (int x = 0; x < c.width(); x += 5) {
                assertTrue(c.unproject(x, y, ray));
                assertEquals(1.0, ray[2]);
                c.project(2.5 * ray[0], 2.5 * ray[1], 2.5, p);
                assertEquals(x, p[0], 1e-6, name);
                assertEquals(y, p[1], 1e-6, name);
            }
        }
    }

    /** OpenCV's undistorted pixels of {@code pts} (x0, y0, x1, y1, ...), with P = K. */
    static double[] openCvUndistort(CameraCalibration c, double[] pts) {
        int n = pts.length / 2;
        Mat src = new Mat(n, 1, CvType.CV_64FC2);
        src.put(0, 0, pts);
        Mat dst = new Mat();
        Mat k = new Mat(3, 3, CvType.CV_64F);
        k.put(0, 0, c.cameraMatrix());
        double[] coeffs = c.coefficients();
        Mat d = new Mat(1, coeffs.length, CvType.CV_64F);
        d.put(0, 0, coeffs);
        TermCriteria criteria = new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 200, 1e-14);
        if (c.distortion() == Distortion.EQUIDISTANT) {
            Calib3d.fisheye_undistortPoints(src, dst, k, d, new Mat(), k, criteria);
        } else {
            Calib3d.undistortPointsIter(src, dst, k, d, new Mat(), k, criteria);
        }
        double[] out = new double[2 * n];
        dst.get(0, 0, out);
        return out;
    }
}
