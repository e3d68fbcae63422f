package io.aerkit.marker;

import io.aerkit.eval.MarkersEvaluator;
import org.junit.jupiter.api.Test;

import java.util.HashMap;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The frame baseline on the generator's APS frames (5 ms exposure, so they carry the motion's blur):
 * it decodes a slow marker (0.25 px of blur) at the true corners, and on the passes the event
 * decoder decodes at least the share of its packets the baseline decodes of its frames, with smaller
 * corner errors (the generator's 5 ms exposure blurs less than the paper's camera did: OpenCV still
 * reads most frames, see docs/markers.md).
 */
class ArucoFramesTest {
    private static MarkerRun frames(String dict, int id, String motion, double speed, double frameRateHz, long durationUs) {
        Map<String, String> scene = new HashMap<>(Map.of("dictionary", dict, "id", Integer.toString(id), "motion", motion,
                "speedPxPerS", Double.toString(speed)));
        ArucoFramesFilter f = new ArucoFramesFilter();
        f.parameters().set("dictionary", dict);
        MarkerRun r = MarkerRun.run(scene, Map.of("frameRateHz", Double.toString(frameRateHz)), f, durationUs);
        System.out.printf("aruco-frames %s id %d %s %.0f px/s, %.0f Hz: %s%n", dict, id, motion, speed, frameRateHz, r.eval);
        return r;
    }

    @Test
    void decodesSlowFramesAtTheTrueCorners() {
        MarkerRun r = frames("DICT_ARUCO_MIP_36h12", 7, "horizontal", 50, 100, 2_000_000);
        MarkersEvaluator e = r.eval;
        assertTrue(e.visiblePackets() >= 20, e.toString());
        assertTrue(e.packetRate() >= 0.9, e.toString());
        assertEquals(0, e.falseIds(), e.toString());
        assertTrue(e.meanCornerErrorPx() <= 1.0, e.toString());
        for (MarkerPackets p : r.packets) assertEquals(5000, p.endUs() - p.startUs(), "one packet per frame, its exposure");
    }

    @Test
    void eventsBeatBlurredFramesOnTheSamePasses() {
        String[][] cases = {{"DICT_ARUCO_MIP_36h12", "7", "horizontal", "300"}, {"DICT_4X4_50", "7", "vertical", "1000"},
                {"DICT_ARUCO_ORIGINAL", "300", "diagonal", "600"}};
        for (String[] c : cases) {
            double speed = Double.parseDouble(c[3]);
            long dur = ArucoGeneratorTest.durationUs(speed, 1, c[2]);
            MarkersEvaluator fr = frames(c[0], Integer.parseInt(c[1]), c[2], speed, 100, dur).eval;
            MarkerRun ev = MarkerRun.run(Map.of("dictionary", c[0], "id", c[1], "motion", c[2], "speedPxPerS", c[3]), Map.of(),
                    MarkerRun.aruco(c[0]), dur);
            System.out.printf("aruco (events) same pass: %s%n", ev.eval);
            assertEquals(0, fr.falseIds(), "frames: " + fr);
            assertTrue(ev.eval.packetRate() >= fr.packetRate(), "events " + ev.eval + " vs frames " + fr);
            assertTrue(ev.eval.meanCornerErrorPx() < fr.meanCornerErrorPx(), "events " + ev.eval + " vs frames " + fr);
        }
    }
}
