package io.aerkit.marker;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.OverlayCanvas;
import org.junit.jupiter.api.Test;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The pose of markers_pose.csv: corners projected from a known pose (through the calibration's own
 * model, with and without lens distortion) give that pose back; the rows and the drawing of the
 * marker results.
 */
class MarkerPoseTest {
    private static double[] project(CameraCalibration c, double[] rvec, double[] tvec, double len) {
        OpenCvNative.load();
        Mat rv = new Mat(3, 1, CvType.CV_64F);
        rv.put(0, 0, rvec);
        Mat r = new Mat();
        Calib3d.Rodrigues(rv, r);
        double[] m = new double[9];
        r.get(0, 0, m);
        double h = len / 2;
        double[][] obj = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
        double[] out = new double[8];
        double[] px = new double[2];
        for (int i = 0; i < 4; i++) {
            double x = m[0] * obj[i][0] + m[1] * obj[i][1] + tvec[0];
            double y = m[3] * obj[i][0] + m[4] * obj[i][1] + tvec[1];
            double z = m[6] * obj[i][0] + m[7] * obj[i][1] + tvec[2];
            c.project(x, y, z, px);
            out[2 * i] = px[0];
            out[2 * i + 1] = px[1];
        }
        return out;
    }

    @Test
    void givesBackTheProjectedPose() {
        double[] rvec = {3.0, 0.15, -0.2};
        double[] tvec = {0.02, -0.01, 0.4};
        for (CameraCalibration c : List.of(
                CameraCalibration.of(120, 121, 63.5, 64.2, CameraCalibration.Distortion.NONE, new double[0], 128, 128, "test"),
                CameraCalibration.of(120, 121, 63.5, 64.2, CameraCalibration.Distortion.RADTAN, new double[]{-0.3, 0.1, 0.001, -0.002, 0}, 128, 128, "test"))) {
            double[] corners = project(c, rvec, tvec, 0.1);
            List<MarkerPoses.Pose> p = new MarkerPose(c).estimate(List.of(new MarkerDetections.Marker("DICT_4X4_50", 3, corners)), 0.1);
            assertEquals(1, p.size());
            assertEquals(3, p.get(0).id());
            for (int k = 0; k < 3; k++) {
                assertEquals(rvec[k], p.get(0).rvec()[k], 1e-4, c.distortion() + " rvec " + k);
                assertEquals(tvec[k], p.get(0).tvec()[k], 1e-5, c.distortion() + " tvec " + k);
            }
        }
    }

    /**
     * A fronto-parallel 64 px marker seen with fx = fy = 120 px and a 0.1 m side lies at
     * z = 120 · 0.1 / 64 = 0.1875 m, facing the camera (rvec about π around x); its centre's x, y
     * follow from the truth corners.
     */
    @Test
    void filterPublishesAPoseForEveryDetection() {
        ArucoFilter f = MarkerRun.aruco("DICT_4X4_50");
        f.parameters().set("markerLengthM", "0.1");
        CameraCalibration c = CameraCalibration.of(120, 120, 63.5, 63.5, CameraCalibration.Distortion.NONE, new double[0], 128, 128, "test");
        MarkerRun r = MarkerRun.run(java.util.Map.of("dictionary", "DICT_4X4_50", "id", "7", "speedPxPerS", "1000"), java.util.Map.of(), f,
                ArucoGeneratorTest.durationUs(1000, 1, "horizontal"), c);
        assertTrue(r.eval.detectedPackets() >= 5, r.eval.toString());
        assertEquals(r.detections.size(), r.poses.size());
        for (int i = 0; i < r.poses.size(); i++) {
            MarkerDetections.Marker m = r.detections.get(i).markers().get(0);
            MarkerPoses.Pose p = r.poses.get(i).poses().get(0);
            assertEquals(r.detections.get(i).timeUs(), r.poses.get(i).timeUs());
            assertEquals(7, p.id());
            assertEquals(0.1875, p.tvec()[2], 0.01, "z");
            assertEquals((m.centreX() - 63.5) / 120 * p.tvec()[2], p.tvec()[0], 1e-3, "x");
            assertEquals((m.centreY() - 63.5) / 120 * p.tvec()[2], p.tvec()[1], 1e-3, "y");
            double angle = Math.sqrt(p.rvec()[0] * p.rvec()[0] + p.rvec()[1] * p.rvec()[1] + p.rvec()[2] * p.rvec()[2]);
            assertEquals(Math.PI, angle, 0.1, "facing the camera");
        }
    }

    /**
     * A detection whose pose OpenCV cannot solve (its four corners on one point) has no pose row and
     * is counted as {@code pose_not_solved}; the good one next to it keeps its row, with its dictionary.
     */
    @Test
    void aPoseNotSolvedIsCountedAndTheRowsNameTheDictionary() {
        CameraCalibration c = CameraCalibration.of(120, 120, 63.5, 63.5, CameraCalibration.Distortion.NONE, new double[0], 128, 128, "test");
        ArucoFilter f = MarkerRun.aruco("DICT_4X4_50");
        f.parameters().set("markerLengthM", "0.1");
        f.initialize(SensorGeometry.DVS128, c);
        List<MarkerPoses> poses = new ArrayList<>();
        f.results().subscribe(MarkerPoses.KIND, poses::add);
        double[] good = project(c, new double[]{3.0, 0.15, -0.2}, new double[]{0.02, -0.01, 0.4}, 0.1);
        double[] point = {50, 50, 50, 50, 50, 50, 50, 50};
        MarkerParameters common = new MarkerParameters(new io.aerkit.pipeline.Parameters("aruco"));
        common.markerLength.set(0.1);
        common.publish(f.results(), java.util.Optional.of(c), 0, 10_000, 100, 2,
                List.of(new MarkerDetections.Marker("DICT_4X4_50", 3, point), new MarkerDetections.Marker("DICT_5X5_50", 4, good)),
                f.dropped());
        assertEquals(1, poses.size());
        assertEquals(1, poses.get(0).poses().size());
        assertEquals(1, f.dropped().get(MarkerParameters.POSE_NOT_SOLVED), f.dropped().toString());
        StringBuilder b = new StringBuilder();
        MarkerPoses.KIND.appendRows(poses.get(0), b);
        assertTrue(b.toString().startsWith("10000,4,DICT_5X5_50,"), b.toString());
        assertEquals("t_us,id,dictionary,rx,ry,rz,tx,ty,tz", MarkerPoses.KIND.header());
    }

    @Test
    void rowsAndDrawing() {
        MarkerDetections d = new MarkerDetections(20_000, List.of(new MarkerDetections.Marker("DICT_4X4_50", 7,
                new double[]{10, 10, 40, 10.25, 40, 40, 10.5, 40})));
        StringBuilder b = new StringBuilder();
        MarkerDetections.KIND.appendRows(d, b);
        assertEquals("20000,7,DICT_4X4_50,10.000,10.000,40.000,10.250,40.000,40.000,10.500,40.000\n", b.toString());
        List<String> calls = new ArrayList<>();
        d.draw(new OverlayCanvas() {
            @Override public void line(double x1, double y1, double x2, double y2, int rgb) { calls.add("line " + x1 + "," + y1); }
            @Override public void circle(double cx, double cy, double radius, int rgb) { calls.add("circle " + cx + "," + cy); }
            @Override public void text(double x, double y, String text, int rgb) { calls.add("text " + text); }
            @Override public void pixel(int x, int y, int rgb) { }
        });
        assertEquals(List.of("line 10.5,10.5", "line 40.5,10.75", "line 40.5,40.5", "line 11.0,40.5", "circle 10.5,10.5", "text 7"), calls);
        StringBuilder p = new StringBuilder();
        MarkerPackets.KIND.appendRows(new MarkerPackets(10_000, 20_000, 345, 2, 1), p);
        assertEquals("10000,20000,345,2,1\n", p.toString());
    }
}
