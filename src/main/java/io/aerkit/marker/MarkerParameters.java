package io.aerkit.marker;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.DropCounts;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.StringParam;
import io.aerkit.pipeline.Parameters;
import io.aerkit.pipeline.Results;

import java.util.List;
import java.util.Optional;

/**
 * The parameters and the output both marker filters share ({@code aruco} on events,
 * {@code aruco-frames} on APS frames), so that the comparison is one command with the same settings:
 * the dictionaries, the bit errors tolerated, OpenCV's border rate and the marker's side for the
 * pose; and the publishing of packets.csv, markers.csv and markers_pose.csv.
 */
final class MarkerParameters {
    final StringParam dictionary;
    final IntParam maxBitErrors;
    final DoubleParam borderRate;
    final DoubleParam markerLength;
    private String parsedFrom;
    private List<MarkerDictionary> parsed;
    private MarkerPose pose;
    private CameraCalibration poseFor;

    MarkerParameters(Parameters params) {
        dictionary = params.stringParam("dictionary", "DICT_ARUCO_MIP_36h12",
                "OpenCV dictionary name, or a comma-separated list (DICT_4X4_50, DICT_ARUCO_ORIGINAL, DICT_APRILTAG_36h11 …)")
                .withExamples("DICT_4X4_50", "DICT_4X4_50,DICT_ARUCO_MIP_36h12");
        maxBitErrors = params.intParam("maxBitErrors", 0, 0, 32, "bits", "bit errors tolerated by the dictionary look-up (0: exact match)");
        borderRate = params.doubleParam("maxErroneousBorderRate", MarkerBorder.DEFAULT_MAX_ERRONEOUS_RATE, 0, 1, "",
                "white border cells tolerated, as a fraction of the data cells (OpenCV's maxErroneousBitsInBorderRate)");
        markerLength = params.doubleParam("markerLengthM", 0, 0, 1000, "m",
                "side of the marker (black border included) for the pose; 0: no pose (needs a camera calibration too)");
    }

    /** The dictionaries named, parsed once per value. */
    List<MarkerDictionary> dictionaries() {
        String v = dictionary.get();
        if (!v.equals(parsedFrom)) {
            parsed = MarkerDictionary.parseList(v);
            parsedFrom = v;
        }
        return parsed;
    }

    /** The drop-count reason of a detection whose pose OpenCV could not solve (so it has no markers_pose.csv row). */
    static final String POSE_NOT_SOLVED = "pose_not_solved";

    /**
     * Publishes one packet's row, its detections (if any) and, with a calibration and a marker length,
     * their poses; a pose not solved is counted in {@code drops}.
     */
    void publish(Results results, Optional<CameraCalibration> calibration, long t0, long t1, int events, int candidates,
                 List<MarkerDetections.Marker> found, DropCounts drops) {
        results.publish(MarkerPackets.KIND, new MarkerPackets(t0, t1, events, candidates, found.size()));
        if (found.isEmpty()) return;
        results.publish(MarkerDetections.KIND, new MarkerDetections(t1, found));
        double len = markerLength.get();
        if (len > 0 && calibration.isPresent() && results.hasListeners(MarkerPoses.KIND)) {
            if (pose == null || poseFor != calibration.get()) {
                pose = new MarkerPose(calibration.get());
                poseFor = calibration.get();
            }
            List<MarkerPoses.Pose> poses = pose.estimate(found, len);
            // a detection without a pose row is counted, not lost silently
            if (poses.size() < found.size()) drops.add(POSE_NOT_SOLVED, found.size() - poses.size());
            results.publish(MarkerPoses.KIND, new MarkerPoses(t1, poses));
        }
    }

    /** Declares the three result kinds. */
    static void declare(Results results) {
        results.declare(MarkerDetections.KIND);
        results.declare(MarkerPackets.KIND);
        results.declare(MarkerPoses.KIND);
    }
}
