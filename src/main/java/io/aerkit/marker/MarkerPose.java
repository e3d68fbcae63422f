package io.aerkit.marker;

import io.aerkit.camera.CameraCalibration;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfDouble;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.MatOfPoint3f;
import org.opencv.core.Point;
import org.opencv.core.Point3;

import java.util.ArrayList;
import java.util.List;

/**
 * A marker's pose from its four corners, as OpenCV's ArUco examples compute it: the corners are
 * undistorted with the camera's model ({@link CameraCalibration#undistort}, so every distortion
 * model aerkit reads works), then {@code solvePnP} with {@code SOLVEPNP_IPPE_SQUARE} on the
 * marker's object points (−L/2, L/2, 0), (L/2, L/2, 0), (L/2, −L/2, 0), (−L/2, −L/2, 0).
 */
public final class MarkerPose {
    private final CameraCalibration calibration;
    private final Mat k;
    private final MatOfDouble noDistortion = new MatOfDouble(0, 0, 0, 0);

    public MarkerPose(CameraCalibration calibration) {
        OpenCvNative.load();
        this.calibration = calibration;
        k = new Mat(3, 3, CvType.CV_64F);
        k.put(0, 0, calibration.cameraMatrix());
    }

    /**
     * The poses of the markers whose side, black border included, is {@code lengthM}, in their order;
     * a marker whose pose solvePnP cannot solve is left out (the caller counts the difference).
     */
    public List<MarkerPoses.Pose> estimate(List<MarkerDetections.Marker> markers, double lengthM) {
        double hl = 0.5 * lengthM;
        MatOfPoint3f object = new MatOfPoint3f(new Point3(-hl, hl, 0), new Point3(hl, hl, 0), new Point3(hl, -hl, 0), new Point3(-hl, -hl, 0));
        List<MarkerPoses.Pose> out = new ArrayList<>(markers.size());
        double[] u = new double[2];
        for (MarkerDetections.Marker m : markers) {
            Point[] pts = new Point[4];
            double[] c = m.corners();
            for (int i = 0; i < 4; i++) {
                calibration.undistort(c[2 * i], c[2 * i + 1], u);
                pts[i] = new Point(u[0], u[1]);
            }
            Mat rvec = new Mat();
            Mat tvec = new Mat();
            MatOfPoint2f image = new MatOfPoint2f(pts);
            try {
                if (!Calib3d.solvePnP(object, image, k, noDistortion, rvec, tvec, false, Calib3d.SOLVEPNP_IPPE_SQUARE)) continue;
                double[] r = new double[3];
                double[] t = new double[3];
                rvec.get(0, 0, r);
                tvec.get(0, 0, t);
                out.add(new MarkerPoses.Pose(m.id(), m.dictionary(), r, t));
            } finally {
                // native memory: released on every path, a failed solve included
                rvec.release();
                tvec.release();
                image.release();
            }
        }
        object.release();
        return out;
    }
}
