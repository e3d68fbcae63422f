package io.aerkit.eval;

import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;

import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Scores line-segment snapshots against exact true edges.
 *
 * <p>For every snapshot and every true edge whose part inside the sensor is at least
 * {@code minEdgePx} long, the best matching segment is the one with the longest overlap (its
 * projection onto the edge, clipped to the edge) among the segments whose orientation is within
 * {@code maxAngleDeg} of the edge's, whose centre projects onto the edge and lies within
 * {@code maxDistancePx} of its line. For a match: the perpendicular offset (mean distance of the
 * two endpoints from the true line, px) and the angle error (°). Coverage is matched edges over
 * all edges; an id change is a matched edge whose segment id differs from the id of its previous
 * match.
 *
 * <p>Precision: the fraction of segments at least {@value #PRECISION_MIN_LENGTH_PX} px long that
 * lie on some true edge inside the sensor (of any length): orientation within {@code maxAngleDeg},
 * centre projecting onto the edge, mean distance of the two endpoints from its line within
 * {@code maxDistancePx}. One gate, {@link #GATE_PX}, is the default of the library and of
 * {@code aerkit eval lines}.
 *
 * <p>Coordinates: segments use the overlay convention (pixel centre at +0.5); true edges use the
 * generator's (pixel centres at integers), so edges are shifted by +0.5 before comparison.
 */
public final class LinesEvaluator {
    private final double maxAngleDeg;
    private final double minEdgePx;
    private final double maxDistancePx;
    /** The distance gate, px: half the width of the generator's bars, so the other side of a bar never matches. */
    public static final double GATE_PX = 5;
    /** Segments shorter than this are left out of the precision, px. */
    public static final double PRECISION_MIN_LENGTH_PX = 5;
    private long scoredSegments;
    private long onEdge;

    private long edges;
    private long matched;
    private double offsetSum;
    private double angleSum;
    private double maxOffset;
    private long idChanges;
    private final Map<Integer, Long> lastId = new HashMap<>();
    private final Map<Integer, Long> changesPerEdge = new LinkedHashMap<>();
    private long firstUs = Long.MAX_VALUE;
    private long lastUs = Long.MIN_VALUE;
    private long snapshots;

    public LinesEvaluator(double maxAngleDeg, double minEdgePx, double maxDistancePx) {
        this.maxAngleDeg = maxAngleDeg;
        this.minEdgePx = minEdgePx;
        this.maxDistancePx = maxDistancePx;
    }

    /** The defaults: 10°, 20 px, {@link #GATE_PX}. */
    public LinesEvaluator() { this(10, 20, GATE_PX); }

    /** Scores one snapshot against the truth at its time. */
    public void add(SegmentSnapshot s, EdgeTruth truth, SensorGeometry g) {
        add(s, truth.edgesAt(s.timeUs()), g);
    }

    /** Scores one snapshot against the given true edges (generator coordinates). */
    public void add(SegmentSnapshot s, List<TrueSegment> truth, SensorGeometry g) {
        snapshots++;
        firstUs = Math.min(firstUs, s.timeUs());
        lastUs = Math.max(lastUs, s.timeUs());
        precision(s, truth, g);
        for (TrueSegment raw : truth) {
            TrueSegment e = raw.clippedTo(g);
            if (e == null || e.length() < minEdgePx) continue;
            edges++;
            changesPerEdge.putIfAbsent(e.id(), 0L);
            double ex0 = e.x0() + 0.5, ey0 = e.y0() + 0.5;
            double len = e.length();
            double ux = (e.x1() - e.x0()) / len, uy = (e.y1() - e.y0()) / len;
            int best = -1;
            double bestOverlap = -1, bestOffset = 0, bestAngle = 0;
            for (int i = 0; i < s.size(); i++) {
                double ang = angleDiffDeg(Math.atan2(s.y2(i) - s.y1(i), s.x2(i) - s.x1(i)), Math.atan2(uy, ux));
                if (ang > maxAngleDeg) continue;
                double cx = 0.5 * (s.x1(i) + s.x2(i)) - ex0, cy = 0.5 * (s.y1(i) + s.y2(i)) - ey0;
                double along = cx * ux + cy * uy;
                if (along < 0 || along > len || Math.abs(-cx * uy + cy * ux) > maxDistancePx) continue;
                double a1 = (s.x1(i) - ex0) * ux + (s.y1(i) - ey0) * uy;
                double a2 = (s.x2(i) - ex0) * ux + (s.y2(i) - ey0) * uy;
                double overlap = Math.min(len, Math.max(a1, a2)) - Math.max(0, Math.min(a1, a2));
                if (overlap <= bestOverlap) continue;
                double d1 = Math.abs(-(s.x1(i) - ex0) * uy + (s.y1(i) - ey0) * ux);
                double d2 = Math.abs(-(s.x2(i) - ex0) * uy + (s.y2(i) - ey0) * ux);
                best = i;
                bestOverlap = overlap;
                bestOffset = 0.5 * (d1 + d2);
                bestAngle = ang;
            }
            if (best < 0) continue;
            matched++;
            offsetSum += bestOffset;
            angleSum += bestAngle;
            maxOffset = Math.max(maxOffset, bestOffset);
            Long prev = lastId.put(e.id(), s.id(best));
            if (prev != null && prev != s.id(best)) {
                idChanges++;
                changesPerEdge.merge(e.id(), 1L, Long::sum);
            }
        }
    }

    /** Counts the snapshot's segments of at least PRECISION_MIN_LENGTH_PX, and those on a true edge. */
    private void precision(SegmentSnapshot s, List<TrueSegment> truth, SensorGeometry g) {
        List<TrueSegment> visible = new java.util.ArrayList<>(truth.size());
        for (TrueSegment raw : truth) {
            TrueSegment e = raw.clippedTo(g);
            if (e != null && e.length() > 0) visible.add(e);
        }
        for (int i = 0; i < s.size(); i++) {
            if (s.lengthPx(i) < PRECISION_MIN_LENGTH_PX) continue;
            scoredSegments++;
            for (TrueSegment e : visible) {
                if (onEdge(s, i, e)) {
                    onEdge++;
                    break;
                }
            }
        }
    }

    /** Segment i of s lies on edge e (generator coordinates): angle, centre's projection, mean endpoint distance. */
    private boolean onEdge(SegmentSnapshot s, int i, TrueSegment e) {
        double ex0 = e.x0() + 0.5, ey0 = e.y0() + 0.5;
        double len = e.length();
        double ux = (e.x1() - e.x0()) / len, uy = (e.y1() - e.y0()) / len;
        double ang = angleDiffDeg(Math.atan2(s.y2(i) - s.y1(i), s.x2(i) - s.x1(i)), Math.atan2(uy, ux));
        if (ang > maxAngleDeg) return false;
        double cx = 0.5 * (s.x1(i) + s.x2(i)) - ex0, cy = 0.5 * (s.y1(i) + s.y2(i)) - ey0;
        double along = cx * ux + cy * uy;
        if (along < 0 || along > len) return false;
        double d1 = Math.abs(-(s.x1(i) - ex0) * uy + (s.y1(i) - ey0) * ux);
        double d2 = Math.abs(-(s.x2(i) - ex0) * uy + (s.y2(i) - ey0) * ux);
        return 0.5 * (d1 + d2) <= maxDistancePx;
    }

    /** Difference of two undirected orientations (radians in), degrees in [0, 90]. */
    static double angleDiffDeg(double a, double b) {
        double d = Math.toDegrees(a - b) % 180;
        if (d < 0) d += 180;
        return Math.min(d, 180 - d);
    }

    public long edges() { return edges; }
    public long matched() { return matched; }
    public double coverage() { return edges == 0 ? 0 : (double) matched / edges; }
    public double meanOffsetPx() { return matched == 0 ? Double.NaN : offsetSum / matched; }
    public double meanAngleErrorDeg() { return matched == 0 ? Double.NaN : angleSum / matched; }
    public long idChanges() { return idChanges; }
    /** Segments of at least PRECISION_MIN_LENGTH_PX scored for precision. */
    public long precisionSegments() { return scoredSegments; }
    /** The fraction of those on a true edge (NaN with none). */
    public double precision() { return scoredSegments == 0 ? Double.NaN : (double) onEdge / scoredSegments; }
    /** Id changes of each true edge id. */
    public Map<Integer, Long> idChangesPerEdge() { return new LinkedHashMap<>(changesPerEdge); }

    /** The scores as an ordered map (for JSON and tables). */
    public Map<String, Object> report() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("snapshots", snapshots);
        m.put("edges", edges);
        m.put("matched", matched);
        m.put("coverage", coverage());
        m.put("mean_offset_px", meanOffsetPx());
        m.put("max_offset_px", maxOffset);
        m.put("mean_angle_error_deg", meanAngleErrorDeg());
        m.put("id_changes", idChanges);
        m.put("precision", scoredSegments == 0 ? null : precision());
        m.put("precision_segments", scoredSegments);
        m.put("gate_px", maxDistancePx);
        int distinct = changesPerEdge.size();
        m.put("id_changes_per_edge", distinct == 0 ? 0.0 : (double) idChanges / distinct);
        double spanS = lastUs > firstUs ? (lastUs - firstUs) / 1e6 : 0;
        m.put("id_changes_per_s", spanS > 0 ? idChanges / spanS : 0.0);
        Map<String, Object> per = new LinkedHashMap<>();
        for (Map.Entry<Integer, Long> e : changesPerEdge.entrySet()) per.put(Integer.toString(e.getKey()), e.getValue());
        m.put("id_changes_by_edge", per);
        return m;
    }
}
