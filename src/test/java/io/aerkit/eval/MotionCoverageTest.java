package io.aerkit.eval;

import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;

class MotionCoverageTest {
    private static final SensorGeometry G = new SensorGeometry(128, 128, "test");

    /**
     * A 40 px square, still until 0.5 s, then moving +x at 30 px/s until 1.0 s, then still until
     * 1.5 s: its vertical sides (ids 1, 3) move across themselves, its horizontal ones (0, 2)
     * slide along themselves.
     */
    private static final EdgeTruth SQUARE = tUs -> {
        double t = Math.min(Math.max(tUs, 500_000), 1_000_000) - 500_000;
        double x = 30 + 30 * t * 1e-6, y = 40, s = 40;
        return List.of(new TrueSegment(0, x, y, x + s, y), new TrueSegment(1, x + s, y, x + s, y + s),
                new TrueSegment(2, x + s, y + s, x, y + s), new TrueSegment(3, x, y + s, x, y));
    };

    /**
     * A detector that sees only the vertical sides, and only once they count as moving: from 520
     * ms, when they have moved 0.6 px in the last 100 ms (6 px/s; 3 px/s at 510 ms).
     */
    private static SegmentSnapshot verticalSides(long tUs) {
        if (tUs < 520_000) return new SegmentSnapshot(tUs, 0, new long[0], new double[0], new int[0], new long[0]);
        List<TrueSegment> e = SQUARE.edgesAt(tUs);
        double[] c = new double[8];
        int k = 0;
        for (int id : new int[]{1, 3}) {
            TrueSegment s = e.get(id);
            // the evaluator's pixel centres: truth at integers, segments at +0.5
            c[k++] = s.x0() + 0.5; c[k++] = s.y0() + 0.5; c[k++] = s.x1() + 0.5; c[k++] = s.y1() + 0.5;
        }
        return new SegmentSnapshot(tUs, 2, new long[]{1, 3}, c, new int[]{40, 40}, new long[]{0, 0});
    }

    @Test
    void classesPartitionTheEdgesAndTellMovingFromSliding() {
        MotionCoverage mc = new MotionCoverage(SQUARE, 1_500_000);
        LinesEvaluator all = new LinesEvaluator();
        for (long t = 10_000; t < 1_500_000; t += 10_000) {
            SegmentSnapshot s = verticalSides(t);
            mc.add(s, G);
            all.add(s, SQUARE, G);
        }
        long edges = 0, matched = 0;
        for (LinesEvaluator v : mc.classes().values()) {
            edges += v.edges();
            matched += v.matched();
        }
        assertEquals(all.edges(), edges, "every edge of every snapshot in one class");
        assertEquals(all.matched(), matched);
        Map<String, LinesEvaluator> c = mc.classes();
        // snapshots every 10 ms from 10 to 1490 ms; the speed over the last 100 ms is 30 px/s
        // times the share of the window after 500 ms and before 1000 ms: 6 px/s at 520 ms and
        // 1080 ms, 3 px/s at 510 and 1090 ms. Moving (>= 5 px/s): 520-1080 ms, 57 snapshots;
        // paused: 10-510 ms (51) and 1090-1490 ms (41)
        // never seen moving: all four sides until 510 ms, the horizontal ones after the move
        assertEquals(4 * 51 + 2 * 41, c.get("paused_never_seen").edges());
        assertEquals(0, c.get("paused_never_seen").matched());
        // the vertical sides held after they moved: all covered
        assertEquals(2 * 41, c.get("paused_seen_before").edges());
        assertEquals(1.0, c.get("paused_seen_before").coverage());
        // while the square moves the horizontal sides slide along themselves (0 px/s): creeping
        assertEquals(2 * 57, c.get("creeping_0_2_px_per_s").edges());
        assertEquals(0, c.get("creeping_0_2_px_per_s").matched());
        assertEquals(0, c.get("creeping_2_5_px_per_s").edges());
        long moving = 0;
        for (Map.Entry<String, LinesEvaluator> e : c.entrySet()) {
            if (!e.getKey().startsWith("moving_")) continue;
            moving += e.getValue().edges();
            assertEquals(e.getValue().edges(), e.getValue().matched(), e.getKey());
        }
        assertEquals(2 * 57, moving);
        // 20 px/s or more from 570 ms (21 px/s) to 1030 ms (21 px/s): 47 snapshots
        assertEquals(2 * 47, c.get("moving_20_up_px_per_s").edges());
        assertEquals(1.0, mc.seenCoverage());
        // the plain coverage counts the sliding and never-seen sides: 2 x 98 of 4 x 149
        assertEquals(2.0 * 98 / (4 * 149), all.coverage(), 1e-12);
        Map<String, Object> r = mc.report();
        assertEquals(2L * 57 + 2 * 41, r.get("moving_or_seen_edges"));
        assertEquals(1.0, r.get("moving_or_seen_coverage"));
    }

    @Test
    void anEdgeTurningAboutItsMiddleMovesAcrossItself() {
        // 100 px turning about its middle at 1 rad/s: its ends cross the line at 50 px/s, its
        // middle not at all; the mean along it, 25 px/s, is what it fires by
        EdgeTruth bar = tUs -> {
            double a = 1.0 * tUs * 1e-6, c = Math.cos(a) * 50, s = Math.sin(a) * 50;
            return List.of(new TrueSegment(0, 64 - c, 64 - s, 64 + c, 64 + s));
        };
        MotionCoverage mc = new MotionCoverage(bar, 500_000);
        for (long t = 10_000; t < 500_000; t += 10_000) mc.add(new SegmentSnapshot(t, 0, new long[0], new double[0], new int[0], new long[0]), G);
        assertEquals(49, mc.classes().get("moving_20_up_px_per_s").edges());
        assertEquals(49, mc.seen()[1]);
    }

    @Test
    void theWindowStartsWithTheTruth() {
        // moving from time 0 at 30 px/s, the truth before it as at 0 (as GroundTruth's): at 10 ms
        // the speed is over those 10 ms, 30 px/s, not 3 px/s over a window reaching before 0
        EdgeTruth moving = tUs -> {
            double x = 30 + 30 * Math.max(0, tUs) * 1e-6, y = 40, s = 40;
            return List.of(new TrueSegment(0, x, y, x + s, y), new TrueSegment(1, x + s, y, x + s, y + s),
                    new TrueSegment(2, x + s, y + s, x, y + s), new TrueSegment(3, x, y + s, x, y));
        };
        MotionCoverage mc = new MotionCoverage(moving, 0, 20_000, 10, 20, LinesEvaluator.GATE_PX);
        mc.add(new SegmentSnapshot(10_000, 0, new long[0], new double[0], new int[0], new long[0]), G);
        assertEquals(2, mc.classes().get("moving_20_up_px_per_s").edges());
        assertEquals(2, mc.classes().get("creeping_0_2_px_per_s").edges());
    }
}
