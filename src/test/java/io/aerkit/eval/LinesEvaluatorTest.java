package io.aerkit.eval;

import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.TrueSegment;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Scoring of hand-made segments against hand-made edges. */
class LinesEvaluatorTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;
    /** Horizontal true edge y = 50 from x = 20 to 120 (generator coordinates: overlay y = 50.5). */
    private static final List<TrueSegment> EDGE = List.of(new TrueSegment(0, 20, 50, 120, 50));

    private static SegmentSnapshot snap(long t, long id, double x1, double y1, double x2, double y2) {
        return new SegmentSnapshot(t, 1, new long[]{id}, new double[]{x1, y1, x2, y2}, new int[]{50}, new long[1]);
    }

    @Test
    void offsetAngleCoverageAndIdChanges() {
        LinesEvaluator ev = new LinesEvaluator();
        ev.add(snap(1000, 7, 30.5, 50.5, 110.5, 50.5), EDGE, G);   // exact
        ev.add(snap(2000, 7, 30.5, 51.5, 110.5, 51.5), EDGE, G);   // 1 px off
        ev.add(snap(3000, 9, 30.5, 50.5, 110.5, 50.5), EDGE, G);   // id change
        ev.add(snap(4000, 9, 30.5, 40.5, 110.5, 60.5), EDGE, G);   // 14° off: unmatched
        ev.add(snap(5000, 9, 200.5, 50.5, 230.5, 50.5), EDGE, G);  // centre beyond the edge: unmatched
        assertEquals(5, ev.edges());
        assertEquals(3, ev.matched());
        assertEquals(0.6, ev.coverage(), 1e-12);
        assertEquals(1.0 / 3, ev.meanOffsetPx(), 1e-9);
        assertEquals(0, ev.meanAngleErrorDeg(), 1e-9);
        assertEquals(1, ev.idChanges());
    }

    @Test
    void precisionCountsSegmentsOfAtLeast5PxOnSomeTrueEdge() {
        LinesEvaluator ev = new LinesEvaluator();
        double[] c = {
                30.5, 52.5, 110.5, 52.5,    // 2 px off: on the edge (mean endpoint distance 2 ≤ gate)
                30.5, 56.0, 110.5, 56.0,    // 5.5 px off: beyond the gate of 5 px
                60.5, 45.5, 80.5, 49.5,     // 11° off: not on it
                150.5, 50.5, 170.5, 50.5,   // on the edge's line, centre beyond its end
                20.5, 50.5, 23.5, 50.5,     // 3 px long: not scored
                40.5, 50.5, 60.5, 50.5};    // on it
        ev.add(new SegmentSnapshot(1000, 6, new long[]{1, 2, 3, 4, 5, 6}, c, new int[6], new long[6]), EDGE, G);
        assertEquals(5, ev.precisionSegments());
        assertEquals(2.0 / 5, ev.precision(), 1e-12);
        assertEquals(LinesEvaluator.GATE_PX, ev.report().get("gate_px"));
    }

    @Test
    void shortOrInvisibleEdgesAreNotScored() {
        LinesEvaluator ev = new LinesEvaluator();
        ev.add(snap(1000, 1, 0, 0, 1, 1), List.of(new TrueSegment(0, 10, 10, 25, 10), new TrueSegment(1, -200, 5, -100, 5)), G);
        assertEquals(0, ev.edges());
    }

    @Test
    void segmentsCsvRoundTripsAndNamesTheBadLine(@org.junit.jupiter.api.io.TempDir Path dir) throws IOException {
        StringBuilder sb = new StringBuilder(SegmentSnapshot.KIND.header()).append('\n');
        SegmentSnapshot.appendRows(new SegmentSnapshot(1000, 2, new long[]{3, 4}, new double[]{1.25, 2, 3, 4, -5.5, 6, 7, 8.0625},
                new int[]{10, 11}, new long[2]), sb);
        Path f = dir.resolve("segments.csv");
        Files.writeString(f, sb);
        List<SegmentSnapshot> back = SegmentsCsv.read(f);
        assertEquals(1, back.size());
        assertEquals(2, back.get(0).size());
        assertEquals(-5.5, back.get(0).x1(1), 1e-12);
        assertEquals(8.063, back.get(0).y2(1), 1e-12);
        Files.writeString(f, sb + "2000,5,1,2,x,4,5\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SegmentsCsv.read(f));
        assertTrue(e.getMessage().contains("line 4"), e.getMessage());
    }
}
