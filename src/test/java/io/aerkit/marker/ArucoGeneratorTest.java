package io.aerkit.marker;

import io.aerkit.eval.MarkersEvaluator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.HashMap;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The aruco filter on generator passes of a 64 px marker across a DVS128, scored against the
 * scene's exact truth (issue 21's targets): every pass detected, at least 97 % of the fully
 * visible packets, no false id, mean corner error at most 1 px; on diagonal motion at least half
 * of the fully visible packets. Clean and noisy (threshold spread σ 0.05, 2 Hz/pixel noise, 500 µs
 * refractory period).
 */
class ArucoGeneratorTest {
    /** Simulated time for {@code passes} full crossings at {@code speed} px/s (the first starts outside). */
    static long durationUs(double speed, int passes, String motion) {
        double travel = motion.equals("diagonal") ? 150 * Math.sqrt(2) + 20 : 150; // to the end of the first fully visible stretch
        double period = motion.equals("diagonal") ? 2 * (64 + 32 * Math.sqrt(2)) + 2 : 2 * (64 + 32 * Math.sqrt(2)) + 2;
        return (long) ((travel + (passes - 1) * period) / speed * 1e6);
    }

    private static MarkerRun pass(String dict, int id, String motion, double speed, boolean reverse, boolean noisy, int passes) {
        Map<String, String> scene = new HashMap<>(Map.of("dictionary", dict, "id", Integer.toString(id), "motion", motion,
                "speedPxPerS", Double.toString(speed), "reverse", Boolean.toString(reverse)));
        MarkerRun r = MarkerRun.run(scene, noisy ? MarkerRun.NOISY : Map.of(), MarkerRun.aruco(dict), durationUs(speed, passes, motion));
        System.out.printf("aruco %s id %d %s%s %.0f px/s%s: %s%n", dict, id, motion, reverse ? " reversed" : "", speed,
                noisy ? " noisy" : "", r.eval);
        return r;
    }

    private static void assertTargets(MarkersEvaluator e, double minPacketRate, String what) {
        assertTrue(e.passes() >= 1, what + ": no fully visible pass was simulated");
        assertEquals(e.passes(), e.passesDetected(), what + ": passes detected " + e);
        assertTrue(e.packetRate() >= minPacketRate, what + ": packet detection rate " + e);
        assertEquals(0, e.falseIds(), what + ": false ids " + e);
        assertTrue(e.meanCornerErrorPx() <= 1.0, what + ": mean corner error " + e);
    }

    @Test
    void decodesACleanHorizontalPassOfTheDefaultDictionary() {
        MarkerRun r = pass("DICT_ARUCO_MIP_36h12", 7, "horizontal", 300, false, false, 2);
        assertEquals(2, r.eval.passes());
        assertTargets(r.eval, 0.97, "MIP_36h12 horizontal 300 px/s");
        // every packet has its row, detections join to them
        assertTrue(r.packets.size() >= durationUs(300, 2, "horizontal") / 10_000);
        for (MarkerDetections d : r.detections) assertTrue(d.timeUs() % 10_000 == 0, "t_us is a packet end");
    }

    @ParameterizedTest(name = "{0} id {1} {2} {3} px/s reverse={4} noisy={5}")
    @CsvSource({
            "DICT_4X4_50, 7, horizontal, 1000, false, false",
            "DICT_4X4_1000, 999, vertical, 500, true, false",
            "DICT_5X5_100, 42, horizontal, 500, true, false",
            "DICT_6X6_250, 200, vertical, 800, false, false",
            "DICT_7X7_1000, 999, horizontal, 600, false, false",
            "DICT_ARUCO_ORIGINAL, 300, vertical, 200, false, false",
            "DICT_APRILTAG_16h5, 3, horizontal, 400, false, false",
            "DICT_APRILTAG_36h11, 42, vertical, 700, true, false",
            "DICT_ARUCO_MIP_36h12, 3, vertical, 300, false, true",
            "DICT_4X4_50, 7, horizontal, 1000, false, true",
            "DICT_7X7_1000, 999, horizontal, 600, true, true",
            "DICT_ARUCO_ORIGINAL, 300, horizontal, 500, false, true",
            "DICT_APRILTAG_36h11, 42, vertical, 1000, false, true",
    })
    void meetsTheTargetsOnHorizontalAndVerticalPasses(String dict, int id, String motion, double speed, boolean reverse, boolean noisy) {
        assertTargets(pass(dict, id, motion, speed, reverse, noisy, 1).eval, 0.97, dict + " " + motion + " " + speed);
    }

    /**
     * Slow and noisy: 2 px of motion per packet with a 500 µs refractory period. Standing still used to
     * out-score the true speed here (integer pixel positions pile into single bins at speed 0): 29 of 31
     * packets before the age correction spread each event over its pixel's footprint, 31 of 31 after.
     */
    @Test
    void slowNoisyVerticalPassMeetsTheTarget() {
        assertTargets(pass("DICT_5X5_100", 42, "vertical", 200, false, true, 1).eval, 0.97, "5X5_100 vertical 200 noisy");
    }

    @ParameterizedTest(name = "{0} id {1} diagonal {2} px/s noisy={3}")
    @CsvSource({
            "DICT_ARUCO_MIP_36h12, 3, 300, false",
            "DICT_4X4_50, 7, 600, false",
            "DICT_6X6_250, 200, 1000, true",
    })
    void decodesMostDiagonalPackets(String dict, int id, double speed, boolean noisy) {
        assertTargets(pass(dict, id, "diagonal", speed, false, noisy, 1).eval, 0.5, dict + " diagonal " + speed);
    }
}
