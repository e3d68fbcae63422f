package io.aerkit.track;

import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The emicp tracker on generator scenes with the simulator's IMU (1 kHz, exact rates), scored
 * against the exact true path of each feature's starting point: the targets (mean error ≤
 * 0.5 px, every feature found on the first frame followed for ≥ 99 % of its time in view,
 * orientation ≤ 2°) on the rotating star read as a camera rolling in front of a still star (the
 * gyro of that roll; 4000 °/s² to 1800 °/s), on the camera-rotation scene and on translating bars,
 * clean and noisy; and that the IMU is what keeps the features on the fast roll.
 */
class EmIcpGeneratorTest {
    static final Map<String, String> ROLLING_STAR = Map.of("accelerationDegPerS2", "4000", "maxSpeedDegPerS", "1800", "cameraRoll", "true");
    private static final long STAR_US = 450_000;
    private static IcpRun star;

    private static synchronized IcpRun star() {
        if (star == null) star = IcpRun.run(new EmIcpFilter(), "rotating-star", ROLLING_STAR, Map.of(), Map.of(), STAR_US);
        return star;
    }

    @Test
    void rollingStarPast1600DegPerS() {
        IcpGeneratorTest.assertTargets(star(), 20, "emicp, star rolling to 1700 °/s");
    }

    @Test
    void noisyRollingStar() {
        IcpRun r = IcpRun.run(new EmIcpFilter(), "rotating-star", ROLLING_STAR, IcpGeneratorTest.NOISY, Map.of(), STAR_US);
        IcpGeneratorTest.assertTargets(r, 20, "emicp, noisy rolling star");
    }

    @Test
    void cameraRotation() {
        IcpRun r = IcpRun.run(new EmIcpFilter(), "camera-rotation", Map.of("speedDegPerS", "400"), Map.of(), Map.of(), 300_000);
        IcpGeneratorTest.assertTargets(r, 20, "emicp, camera rolling at 400 °/s");
    }

    @Test
    void noisyCameraRotation() {
        IcpRun r = IcpRun.run(new EmIcpFilter(), "camera-rotation", Map.of(), IcpGeneratorTest.NOISY, Map.of(), 400_000);
        IcpGeneratorTest.assertTargets(r, 20, "emicp, noisy camera rolling at 90 °/s");
    }

    @Test
    void translatingBars() {
        IcpRun r = IcpRun.run(new EmIcpFilter(), "translating-bars", Map.of(), Map.of(), Map.of(), 700_000);
        IcpGeneratorTest.assertTargets(r, 4, "emicp, translating bars, 200 px/s down");
    }

    @Test
    void noisyDiagonalTranslatingBars() {
        IcpRun r = IcpRun.run(new EmIcpFilter(), "translating-bars", Map.of("directionDeg", "30"), IcpGeneratorTest.NOISY, Map.of(), 700_000);
        IcpGeneratorTest.assertTargets(r, 4, "emicp, noisy translating bars, 200 px/s at 30°");
    }

    /** Without the gyro the template keeps its orientation while the star turns: larger errors, features lost early. */
    @Test
    void imuIsBetterOnTheFastRoll() {
        IcpRun with = star();
        IcpRun without = IcpRun.run(new EmIcpFilter(), "rotating-star", ROLLING_STAR, Map.of(), Map.of("useImu", "false"), STAR_US);
        String rep = "with IMU " + with.eval.report().get("mean_error_px") + " px, age " + with.eval.meanRelativeAge() + "; without "
                + without.eval.meanErrorPx() + " px, age " + without.eval.meanRelativeAge();
        assertTrue(without.eval.meanErrorPx() > with.eval.meanErrorPx() + 1, rep);
        assertTrue(without.eval.meanRelativeAge() < with.eval.meanRelativeAge() - 0.2, rep);
        assertTrue(((EmIcpFilter) with.filter).imuSamples() >= STAR_US / 1000, "IMU samples " + ((EmIcpFilter) with.filter).imuSamples());
    }
}
