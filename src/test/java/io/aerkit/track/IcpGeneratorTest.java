package io.aerkit.track;

import io.aerkit.eval.FeatureTrack;
import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The icp tracker on generator scenes, scored against the exact true path of each feature's
 * starting point (the scene's rigid motion): the accuracy targets, mean error ≤ 0.5 px,
 * every feature found on the first frame followed for ≥ 99 % of the time it stays in view,
 * orientation error ≤ 2°. The star accelerates at 4000 °/s² so that it passes 1600 °/s within the
 * 0.5 s simulated (docs/tracking.md has the default 1000 °/s² star over 1.7 s from the CLI).
 */
class IcpGeneratorTest {
    /** The noise of the issue: threshold spread σ 0.05, 2 Hz/pixel background noise, 500 µs refractory period. */
    static final Map<String, String> NOISY = Map.of("thresholdSigma", "0.05", "noiseRateHz", "2", "refractoryUs", "500");
    static final Map<String, String> FAST_STAR = Map.of("accelerationDegPerS2", "4000", "maxSpeedDegPerS", "1800");

    static void assertTargets(IcpRun r, int firstFrameFeatures, String what) {
        String rep = what + ": " + r.eval.report();
        assertEquals(firstFrameFeatures, r.firstFrameFeatures, rep);
        assertTrue(r.eval.meanErrorPx() <= 0.5, "mean error " + r.eval.meanErrorPx() + " px > 0.5; " + rep);
        assertTrue(r.eval.meanOrientationErrorDeg() <= 2, "orientation error " + r.eval.meanOrientationErrorDeg() + "° > 2; " + rep);
        long first = Long.MAX_VALUE;
        for (FeatureTrack t : r.tracks.values()) first = Math.min(first, t.firstUs());
        int checked = 0;
        for (Map<String, Object> t : r.eval.perTrack()) {
            if ((Long) t.get("t0_us") != first) continue;
            checked++;
            assertTrue((Double) t.get("relative_age") >= 0.99, "feature " + t.get("id") + " followed for " + t.get("relative_age")
                    + " of its time in view; " + rep);
        }
        assertEquals(firstFrameFeatures, checked, rep);
    }

    @Test
    void rotatingStarPast1600DegPerS() {
        IcpRun r = IcpRun.run("rotating-star", FAST_STAR, Map.of(), Map.of(), 500_000);
        assertTargets(r, 20, "rotating star to 1800 °/s");
    }

    @Test
    void noisyRotatingStar() {
        IcpRun r = IcpRun.run("rotating-star", FAST_STAR, NOISY, Map.of(), 500_000);
        assertTargets(r, 20, "noisy rotating star");
    }

    @Test
    void translatingBars() {
        IcpRun r = IcpRun.run("translating-bars", Map.of(), Map.of(), Map.of(), 700_000);
        assertTargets(r, 4, "translating bars, 200 px/s down");
    }

    @Test
    void noisyDiagonalTranslatingBars() {
        IcpRun r = IcpRun.run("translating-bars", Map.of("directionDeg", "30"), NOISY, Map.of(), 700_000);
        assertTargets(r, 4, "noisy translating bars, 200 px/s at 30°");
    }

    /** The paper's plain model (Canny pixel centres, point-to-point) is measurably worse on the same star: the sub-pixel model is what brings the error down. */
    @Test
    void plainModelIsWorse() {
        IcpRun plain = IcpRun.run("rotating-star", FAST_STAR, Map.of(), Map.of("subPixelModel", "false", "tangentialWeight", "1"), 300_000);
        IcpRun ours = IcpRun.run("rotating-star", FAST_STAR, Map.of(), Map.of(), 300_000);
        assertTrue(plain.eval.meanErrorPx() > ours.eval.meanErrorPx() + 0.2,
                "plain " + plain.eval.meanErrorPx() + " px vs aerkit " + ours.eval.meanErrorPx() + " px");
    }
}
