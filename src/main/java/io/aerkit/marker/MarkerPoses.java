package io.aerkit.marker;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

import java.util.List;

/**
 * The poses of the markers decoded in one packet, with a camera calibration and the marker's side
 * ({@code markerLengthM}): rows of {@code markers_pose.csv}, {@code t_us,id,dictionary,rx,ry,rz,tx,ty,tz},
 * OpenCV's rvec (Rodrigues, rad) and tvec (m) of the marker in the camera frame, marker frame as
 * OpenCV's (origin at the centre, x to the right, y up, z out of the marker). A marker whose pose
 * OpenCV cannot solve has no row; the filter counts it ({@code pose_not_solved} in its drop counts).
 */
public record MarkerPoses(long timeUs, List<Pose> poses) implements Result {
    public static final ResultKind<MarkerPoses> KIND = new ResultKind<>("markers_pose", "markers_pose.csv",
            "t_us,id,dictionary,rx,ry,rz,tx,ty,tz", MarkerPoses.class, MarkerPoses::appendRows);

    /** One marker's pose: {@code rvec} and {@code tvec} as OpenCV's solvePnP gives them. */
    public record Pose(int id, String dictionary, double[] rvec, double[] tvec) { }

    public MarkerPoses {
        poses = List.copyOf(poses);
    }

    /** Drawn by {@link MarkerDetections}. */
    @Override public void draw(OverlayCanvas canvas) { }

    public static void appendRows(MarkerPoses p, StringBuilder out) {
        for (Pose q : p.poses) {
            out.append(p.timeUs).append(',').append(q.id()).append(',').append(q.dictionary());
            for (double v : q.rvec()) out.append(',').append(v);
            for (double v : q.tvec()) out.append(',').append(v);
            out.append('\n');
        }
    }
}
