package io.aerkit.eval;

import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The lines' coverage told apart by how fast each true edge moved across itself: an event camera
 * sees an edge by the pixels it crosses, so an edge sliding along itself fires (almost) nothing,
 * and a detector of events cannot be asked to find it unless it saw the edge move before. An
 * edge's speed is the mean, along its length, of its speed along its normal over the last
 * {@link #WINDOW_US} (less at the start of the truth), from its endpoints' displacements: the
 * speed of a translating edge, a quarter of ω·length for an edge turning about its middle (what
 * it fires is the integral of that speed along it). Each true edge of each scored snapshot falls
 * in one class:
 * <ul>
 * <li><b>paused</b>: every edge of the scene slower than {@link #MOVING_PX_PER_S}; split into the
 * edges seen moving at that speed before (at some time since the truth began, checked every
 * {@link #SCAN_STEP_US}; a detector is to hold them) and those never seen moving;
 * <li><b>creeping</b>: slower than {@link #MOVING_PX_PER_S} while another edge moves, in speed bins;
 * <li><b>moving</b>: at {@link #MOVING_PX_PER_S} or more, in speed bins.
 * </ul>
 * Each class is scored by its own {@link LinesEvaluator} (the same gate and angle), of which only
 * the coverage is read; the classes' edge counts add up to the plain evaluator's.
 */
public final class MotionCoverage {
    /** The time over which an edge's speed across itself is measured, µs. */
    public static final long WINDOW_US = 100_000;
    /** From this speed across itself (px/s) an edge counts as moving. */
    public static final double MOVING_PX_PER_S = 5;
    /** The speed bins' lower bounds, px/s: below MOVING_PX_PER_S creeping, from it moving. */
    static final double[] BINS = {0, 2, MOVING_PX_PER_S, 10, 20};
    /** The step of the scan for each edge's first move, µs. */
    static final long SCAN_STEP_US = 10_000;

    private final EdgeTruth truth;
    private final double startUs;
    /** Per edge id, the first scan time at which it had moved at MOVING_PX_PER_S or more. */
    private final Map<Integer, Long> firstMoved = new HashMap<>();
    private final LinesEvaluator paused, unseen;
    /** Per speed bin, while some edge moves: creeping below MOVING_PX_PER_S, moving from it. */
    private final LinesEvaluator[] bins = new LinesEvaluator[BINS.length];

    /**
     * For snapshots against {@code truth} from {@code startUs} (its first time) up to
     * {@code durationUs}, each class scored as {@code new LinesEvaluator(maxAngleDeg, minEdgePx, maxDistancePx)}.
     */
    public MotionCoverage(EdgeTruth truth, long startUs, long durationUs, double maxAngleDeg, double minEdgePx, double maxDistancePx) {
        this.truth = truth;
        this.startUs = startUs;
        paused = new LinesEvaluator(maxAngleDeg, minEdgePx, maxDistancePx);
        unseen = new LinesEvaluator(maxAngleDeg, minEdgePx, maxDistancePx);
        for (int k = 0; k < BINS.length; k++) bins[k] = new LinesEvaluator(maxAngleDeg, minEdgePx, maxDistancePx);
        for (long t = startUs + SCAN_STEP_US; t <= durationUs; t += SCAN_STEP_US) {
            List<TrueSegment> now = truth.edgesAt(t);
            double[] v = speeds(now, t);
            for (int i = 0; i < now.size(); i++) if (v[i] >= MOVING_PX_PER_S) firstMoved.putIfAbsent(now.get(i).id(), t);
        }
    }

    /** With {@link LinesEvaluator}'s defaults, from time 0. */
    public MotionCoverage(EdgeTruth truth, long durationUs) {
        this(truth, 0, durationUs, 10, 20, LinesEvaluator.GATE_PX);
    }

    /** Scores one snapshot. */
    public void add(SegmentSnapshot s, SensorGeometry g) {
        List<TrueSegment> now = truth.edgesAt(s.timeUs());
        double[] speed = speeds(now, s.timeUs());
        double fastest = 0;
        for (double v : speed) fastest = Math.max(fastest, v);
        List<TrueSegment> still = new ArrayList<>(), never = new ArrayList<>();
        List<List<TrueSegment>> byBin = new ArrayList<>();
        for (int k = 0; k < BINS.length; k++) byBin.add(new ArrayList<>());
        for (int i = 0; i < now.size(); i++) {
            TrueSegment e = now.get(i);
            if (fastest < MOVING_PX_PER_S) {
                Long moved = firstMoved.get(e.id());
                (moved != null && moved <= s.timeUs() ? still : never).add(e);
                continue;
            }
            // speeds are never NaN or negative (speeds()), so some bin holds every edge
            int k = BINS.length - 1;
            while (speed[i] < BINS[k]) k--;
            byBin.get(k).add(e);
        }
        paused.add(s, still, g);
        unseen.add(s, never, g);
        for (int k = 0; k < BINS.length; k++) bins[k].add(s, byBin.get(k), g);
    }

    /**
     * Each edge's speed across itself at tUs (px/s): the mean along it of its endpoints'
     * displacements along its normal (interpolated linearly between them) since WINDOW_US earlier
     * (same id), or since the truth's start when that is sooner; infinite for an edge new in that
     * time, one without length, or at the start.
     */
    private double[] speeds(List<TrueSegment> now, double tUs) {
        double t0 = Math.max(startUs, tUs - WINDOW_US);
        double[] v = new double[now.size()];
        if (!(tUs > t0)) {
            Arrays.fill(v, Double.POSITIVE_INFINITY);
            return v;
        }
        Map<Integer, TrueSegment> before = new HashMap<>();
        for (TrueSegment e : truth.edgesAt(t0)) before.put(e.id(), e);
        double dt = (tUs - t0) * 1e-6;
        for (int i = 0; i < now.size(); i++) {
            TrueSegment e = now.get(i), p = before.get(e.id());
            double len = e.length();
            if (p == null || !(len > 0)) {
                v[i] = Double.POSITIVE_INFINITY;
                continue;
            }
            double nx = -(e.y1() - e.y0()) / len, ny = (e.x1() - e.x0()) / len;
            // each end's displacement along the normal
            double a0 = (e.x0() - p.x0()) * nx + (e.y0() - p.y0()) * ny, a1 = (e.x1() - p.x1()) * nx + (e.y1() - p.y1()) * ny;
            double d0 = Math.abs(a0), d1 = Math.abs(a1);
            // the mean of |d(s)| for d linear from one end to the other: where the ends moved
            // opposite ways, the line turned about a point between them
            double mean = a0 * a1 >= 0 ? 0.5 * (d0 + d1) : 0.5 * (d0 * d0 + d1 * d1) / (d0 + d1);
            v[i] = Double.isNaN(mean) ? Double.POSITIVE_INFINITY : mean / dt;
        }
        return v;
    }

    /** Edge-snapshots of the edges moving, or paused after they were seen moving: {matched, all}. */
    public long[] seen() {
        long n = paused.edges(), m = paused.matched();
        for (int k = 0; k < BINS.length; k++) {
            if (BINS[k] < MOVING_PX_PER_S) continue;
            n += bins[k].edges();
            m += bins[k].matched();
        }
        return new long[] {m, n};
    }

    /** The coverage of the edges moving, or paused after they were seen moving (NaN with none). */
    public double seenCoverage() {
        long[] s = seen();
        return s[1] == 0 ? Double.NaN : (double) s[0] / s[1];
    }

    /** The classes' labels and evaluators, in order: paused seen, paused never seen, creeping bins, moving bins. */
    public Map<String, LinesEvaluator> classes() {
        Map<String, LinesEvaluator> m = new LinkedHashMap<>();
        m.put("paused_seen_before", paused);
        m.put("paused_never_seen", unseen);
        for (int k = 0; k < BINS.length; k++) {
            String range = bound(BINS[k]) + (k + 1 < BINS.length ? "_" + bound(BINS[k + 1]) : "_up") + "_px_per_s";
            m.put((BINS[k] < MOVING_PX_PER_S ? "creeping_" : "moving_") + range, bins[k]);
        }
        return m;
    }

    private static String bound(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    /** For JSON: each class's edge-snapshots, matched and coverage (null with none), and the seen coverage. */
    public Map<String, Object> report() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("window_ms", WINDOW_US / 1000);
        m.put("moving_px_per_s", MOVING_PX_PER_S);
        for (Map.Entry<String, LinesEvaluator> e : classes().entrySet()) {
            LinesEvaluator v = e.getValue();
            Map<String, Object> c = new LinkedHashMap<>();
            c.put("edges", v.edges());
            c.put("matched", v.matched());
            c.put("coverage", v.edges() == 0 ? null : v.coverage());
            m.put(e.getKey(), c);
        }
        long[] s = seen();
        m.put("moving_or_seen_edges", s[1]);
        m.put("moving_or_seen_coverage", s[1] == 0 ? null : seenCoverage());
        return m;
    }
}
