package io.aerkit.track;

import io.aerkit.pipeline.Parameter.BoolParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameters;

/** The frame-detection parameters of the frame-seeded trackers ({@link FeatureDetector}), declared on a filter's parameters. */
final class DetectionParameters {
    final IntParam maxFeatures;
    final BoolParam replace;
    final DoubleParam harrisQuality;
    final DoubleParam minDistance;
    final DoubleParam cannyLow;
    final DoubleParam cannyHigh;
    final IntParam minModelPoints;
    final BoolParam subPixel;

    DetectionParameters(Parameters params) {
        maxFeatures = params.intParam("maxFeatures", 20, 1, 1000, "", "Features tracked at most");
        replace = params.boolParam("replace", true, "Detect new features on later frames to replace lost ones");
        harrisQuality = params.doubleParam("harrisQuality", 0.01, 1e-4, 1, "",
                "Harris corners weaker than this fraction of the strongest are ignored");
        minDistance = params.doubleParam("minDistancePx", 10, 1, 1000, "px", "Least distance between two features");
        cannyLow = params.doubleParam("cannyLow", 50, 0, 1000, "", "Canny lower hysteresis threshold (8-bit frame)");
        cannyHigh = params.doubleParam("cannyHigh", 150, 0, 1000, "", "Canny upper hysteresis threshold (8-bit frame)");
        minModelPoints = params.intParam("minModelPoints", 8, 3, 10_000, "", "A corner whose patch has fewer edge pixels is not used");
        subPixel = params.boolParam("subPixelModel", true,
                "Move each model edge pixel to the centroid of the log-intensity gradient across its edge (false: Canny's pixel centres, as the paper)");
    }

    /**
     * The new features of a frame: up to {@code maxFeatures} less the live ones (none after the
     * first frame without {@code replace}), away from the live ones.
     */
    java.util.List<FeatureDetector.Candidate> detect(io.aerkit.event.Frame frame, int patchSize, java.util.List<? extends TrackedFeature> live,
                                                    long framesSeen) {
        int active = live.size();
        int max = maxFeatures.get();
        if (active >= max || (!replace.get() && framesSeen > 1)) return java.util.List.of();
        double[] ax = new double[active];
        double[] ay = new double[active];
        for (int k = 0; k < active; k++) {
            ax[k] = live.get(k).x();
            ay[k] = live.get(k).y();
        }
        return FeatureDetector.detect(frame, settings(patchSize), max - active, ax, ay, active);
    }

    FeatureDetector.Settings settings(int patchSize) {
        return new FeatureDetector.Settings(patchSize, harrisQuality.get(), minDistance.get(), cannyLow.get(), cannyHigh.get(),
                minModelPoints.get(), subPixel.get());
    }
}
