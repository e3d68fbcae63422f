package io.aerkit.filters;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.CameraCalibration.Distortion;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.marker.OpenCvNative;
import org.junit.jupiter.api.Test;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.TermCriteria;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The undistort filter against OpenCV's undistorted pixels, event by event, and its errors. */
class UndistortFilterTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS346;
    private static final CameraCalibration DAVIS = CameraCalibration.of(320.5, 319.8, 171.2, 131.9, Distortion.RADTAN,
            new double[]{-0.362, 0.161, 2.1e-4, -3.4e-4, -0.031}, 346, 260, "test");

    /**
     * One event at every pixel: each passed event sits at OpenCV's undistorted pixel (undistortPointsIter,
     * P = K) rounded to the nearest, keeps its time and polarity, and exactly the pixels OpenCV puts
     * outside the sensor are dropped and counted as undistorted_outside.
     */
    @Test
    void movesEveryPixelWhereOpenCvPutsIt() {
        OpenCvNative.load();
        int n = G.pixels();
        EventPacket in = new EventPacket(n);
        double[] pts = new double[2 * n];
        for (int i = 0; i < n; i++) {
            int x = i % G.width();
            int y = i / G.width();
            in.add(1000L + i, x, y, (i & 1) == 0);
            pts[2 * i] = x;
            pts[2 * i + 1] = y;
        }
        double[] cv = openCv(DAVIS, pts);
        UndistortFilter f = new UndistortFilter();
        f.initialize(G, DAVIS);
        EventPacket out = f.filterPacket(in);
        int j = 0;
        int outside = 0;
        int ties = 0;
        for (int i = 0; i < n; i++) {
            long ux = Math.round(cv[2 * i]);
            long uy = Math.round(cv[2 * i + 1]);
            boolean tie = Math.abs(Math.abs(cv[2 * i] - Math.floor(cv[2 * i])) - 0.5) < 1e-7
                    || Math.abs(Math.abs(cv[2 * i + 1] - Math.floor(cv[2 * i + 1])) - 0.5) < 1e-7;
            if (tie) ties++;
            if (ux < 0 || uy < 0 || ux >= G.width() || uy >= G.height()) {
                outside++;
                continue;
            }
            assertTrue(j < out.size(), "fewer events passed than OpenCV keeps inside");
            assertEquals(1000L + i, out.t(j), "event " + i + " passed out of order or re-timed");
            assertEquals((i & 1) == 0, out.on(j));
            if (!tie) {
                assertEquals(ux, out.x(j), "x of raw pixel " + i % G.width() + "," + i / G.width());
                assertEquals(uy, out.y(j), "y of raw pixel " + i % G.width() + "," + i / G.width());
            }
            j++;
        }
        assertEquals(j, out.size());
        assertEquals(0, ties, "a rounding tie makes the comparison ambiguous: pick another lens");
        assertTrue(outside > 1000, "the barrel lens maps the corners outside: " + outside);
        assertEquals(outside, f.dropped().get("undistorted_outside"));
        assertEquals(outside, f.pixelsMappedOutside());
    }

    @Test
    void withoutCalibrationTheErrorNamesTheOptions() {
        UndistortFilter f = new UndistortFilter();
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> f.initialize(G));
        assertTrue(e.getMessage().startsWith("undistort needs a camera calibration"), e.getMessage());
        assertTrue(e.getMessage().contains("--calib"), e.getMessage());
        assertTrue(e.getMessage().contains("calib.txt"), e.getMessage());
        FilterChain chain = new FilterChain(List.of(new UndistortFilter()));
        assertThrows(IllegalStateException.class, () -> chain.initialize(G, null));
    }

    @Test
    void aCalibrationForAnotherImageSizeIsRefused() {
        CameraCalibration vga = CameraCalibration.of(500, 500, 319.5, 239.5, Distortion.NONE, null, 640, 480, "vga.yaml");
        FilterChain chain = new FilterChain(List.of(new RegionOfInterestFilter()));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> chain.initialize(G, vga));
        assertEquals("the calibration from vga.yaml is for a 640x480 image, the sensor is 346x260", e.getMessage());
    }

    /** A calibration without a size fits any sensor and takes its size. */
    @Test
    void aCalibrationWithoutSizeTakesTheSensors() {
        CameraCalibration c = CameraCalibration.of(300, 300, 172, 129, Distortion.RADTAN, new double[]{-0.2}, 0, 0, "--calib");
        UndistortFilter f = new UndistortFilter();
        f.initialize(G, c);
        assertEquals(346, f.calibration().orElseThrow().width());
        assertEquals(260, f.calibration().orElseThrow().height());
    }

    @Test
    void stateRestoredUnderAnotherCalibrationFails() {
        UndistortFilter a = new UndistortFilter();
        a.initialize(G, DAVIS);
        StateWriter w = new StateWriter();
        a.saveState(w);
        UndistortFilter same = new UndistortFilter();
        same.initialize(G, DAVIS);
        StateReader ok = new StateReader(w.toByteArray(), "undistort");
        same.restoreState(ok);
        ok.end();
        UndistortFilter other = new UndistortFilter();
        other.initialize(G, CameraCalibration.of(300, 300, 172, 129, Distortion.NONE, null, 346, 260, "x"));
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> other.restoreState(new StateReader(w.toByteArray(), "undistort")));
        assertTrue(e.getMessage().contains("another camera calibration"), e.getMessage());
    }

    /** Without distortion every pixel maps onto itself. */
    @Test
    void noDistortionIsTheIdentity() {
        UndistortFilter f = new UndistortFilter();
        f.initialize(G, CameraCalibration.of(300, 300, 172, 129, Distortion.NONE, null, 0, 0, "--calib"));
        for (int y = 0; y < G.height(); y++) for (int x = 0; x < G.width(); x++) assertEquals(y * G.width() + x, f.target(x, y));
    }

    private static double[] openCv(CameraCalibration c, double[] pts) {
        int n = pts.length / 2;
        Mat src = new Mat(n, 1, CvType.CV_64FC2);
        src.put(0, 0, pts);
        Mat dst = new Mat();
        Mat k = new Mat(3, 3, CvType.CV_64F);
        k.put(0, 0, c.cameraMatrix());
        Mat d = new Mat(1, 5, CvType.CV_64F);
        d.put(0, 0, c.coefficients());
        Calib3d.undistortPointsIter(src, dst, k, d, new Mat(), k, new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 200, 1e-14));
        double[] out = new double[2 * n];
        dst.get(0, 0, out);
        return out;
    }
}
