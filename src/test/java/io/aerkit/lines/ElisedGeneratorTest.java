package io.aerkit.lines;

import io.aerkit.eval.SegmentLengthHistogram;
import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * ELiSeD on generator streams, scored against the exact true edges (short runs: the buffer
 * fills in the first few ms; snapshots before {@code SKIP_US} are not scored).
 */
class ElisedGeneratorTest {
    private static final long SKIP_US = 20_000;

    private static SimRun rotating(double degPerS, long durationUs, Map<String, String> filter) {
        return SimRun.run("rotating-bar", Map.of("speedDegPerS", Double.toString(degPerS)), filter, durationUs, SKIP_US);
    }

    private static void assertTargets(SimRun r, String what) {
        String m = what + ": " + r.eval.report();
        assertTrue(r.eval.edges() > 100, m);
        assertTrue(r.eval.meanOffsetPx() <= 1.0, m);
        assertTrue(r.eval.meanAngleErrorDeg() <= 1.5, m);
        assertTrue(r.eval.coverage() >= 0.95, m);
    }

    @Test
    void rotatingBarMeetsTargetsAt180And1440DegPerS() {
        assertTargets(rotating(180, 120_000, Map.of()), "180°/s");
        assertTargets(rotating(1440, 80_000, Map.of()), "1440°/s");
    }

    @Test
    void rotatingBarAt720KeepsOneIdPerLongEdgeThroughAFullRevolution() {
        // one revolution at 720°/s is 500 ms; scored from 20 ms on, so 520 ms covers a full turn
        SimRun r = rotating(720, 520_000, Map.of());
        assertTargets(r, "720°/s");
        assertEquals(0, r.eval.idChanges(), "id changes: " + r.eval.report());
        assertEquals(Map.of(0, 0L, 1, 0L), r.eval.idChangesPerEdge());
    }

    @Test
    void translatingBarsMeetTargetsAt400And1300PxPerS() {
        for (String v : new String[]{"400", "1300"}) {
            SimRun r = SimRun.run("translating-bars", Map.of("speedPxPerS", v), Map.of(), 120_000, SKIP_US);
            assertTargets(r, v + " px/s");
        }
    }

    @Test
    void plainPaperFitLagsTheEdgeAndCompensationRemovesIt() {
        Map<String, String> paper = Map.of("fit", "plain", "clustering", "paper", "widthToSplitPx", "15");
        SimRun plain = rotating(180, 120_000, paper);
        SimRun comp = rotating(180, 120_000, Map.of());
        // the plain fit describes the edge on average over the buffer's window: over a pixel behind
        assertTrue(plain.eval.meanOffsetPx() > 1.2, "plain: " + plain.eval.report());
        assertTrue(plain.eval.meanAngleErrorDeg() > 1.5, "plain: " + plain.eval.report());
        assertTrue(comp.eval.meanOffsetPx() < plain.eval.meanOffsetPx() / 2, "compensated: " + comp.eval.report());
    }

    @Test
    void segmentLengthHistogramsMatchAt2xAnd4xSpeed() {
        SegmentLengthHistogram[] h = new SegmentLengthHistogram[3];
        double[] speeds = {360, 720, 1440};
        for (int k = 0; k < 3; k++) {
            // the same stretch of the rotation (40° to 72°) at each speed
            double scale = 360 / speeds[k];
            Map<String, String> scene = Map.of("speedDegPerS", Double.toString(speeds[k]));
            SimRun r = SimRun.run("rotating-bar", scene, Map.of(), (long) (200_000 * scale), (long) (110_000 * scale));
            h[k] = new SegmentLengthHistogram(5, 200);
            for (SegmentSnapshot s : r.snapshots) h[k].add(s);
        }
        double d2 = h[0].distance(h[1]), d4 = h[0].distance(h[2]);
        String m = String.format("TV distance (5 px bins) 1x-2x %.3f, 1x-4x %.3f; lengths %.1f±%.1f, %.1f±%.1f, %.1f±%.1f px",
                d2, d4, h[0].meanPx(), h[0].sdPx(), h[1].meanPx(), h[1].sdPx(), h[2].meanPx(), h[2].sdPx());
        System.out.println(m);
        for (int k = 1; k < 3; k++) {
            assertTrue(Math.abs(h[k].meanPx() - h[0].meanPx()) < 2, m);
            assertTrue(Math.abs(h[k].sdPx() - h[0].sdPx()) < 2, m);
        }
        assertTrue(d2 < 0.3 && d4 < 0.3, m);
    }
}
