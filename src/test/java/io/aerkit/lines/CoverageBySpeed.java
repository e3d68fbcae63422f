package io.aerkit.lines;

import io.aerkit.eval.LinesEvaluator;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The coverage of a generator scene, told apart by how fast each true edge moved across
 * itself over the last {@link #WINDOW_US} before the snapshot (its midpoint's speed along its
 * normal: a side sliding along itself has none). Each edge of each scored snapshot falls in one
 * class:
 * <ul>
 * <li><b>paused</b>: every edge of the scene slower than {@link #MOVING_PX_PER_S}, split into
 * the edges seen moving before (at that speed, at some time since the scene began; the detector
 * is to hold them) and those never seen moving;
 * <li><b>moving</b>: at {@link #MOVING_PX_PER_S} or more, in speed bins;
 * <li><b>creeping</b>: slower, while another edge moves (what an event camera sees least: a
 * pixel beside the edge fires once per 1/speed seconds, and the motion elsewhere runs the
 * detector's activity clock on).
 * </ul>
 * Each class is scored by its own {@link LinesEvaluator} on the snapshots' segments; only its
 * coverage is read (precision needs every true edge). The classes' counts add up to the issue's
 * coverage. Used by ElisedChallengeScenesTest, and as a harness (test scope, like {@link SimRun}):
 *
 * <pre>java -cp target/test-classes:target/classes:DEPS io.aerkit.lines.CoverageBySpeed SCENE SCENE_PARAMS ELISED_PARAMS DURATION_US SIM_PARAMS SKIP_US</pre>
 */
public final class CoverageBySpeed {
    private CoverageBySpeed() { }

    /** The time over which an edge's speed across itself is measured, µs. */
    static final long WINDOW_US = 100_000;
    /** From this speed across itself (px/s) an edge counts as moving. */
    static final double MOVING_PX_PER_S = 5;
    /** The speed bins' lower bounds, px/s: below MOVING_PX_PER_S creeping, from it moving. */
    static final double[] BINS = {0, 2, MOVING_PX_PER_S, 10, 20};

    /** The coverage of one run by class (see the class comment), each class's own evaluator. */
    static final class Classes {
        final LinesEvaluator paused = new LinesEvaluator(), unseen = new LinesEvaluator();
        final LinesEvaluator[] moving = new LinesEvaluator[BINS.length], creeping = new LinesEvaluator[BINS.length];
        Classes() {
            for (int k = 0; k < BINS.length; k++) {
                moving[k] = new LinesEvaluator();
                creeping[k] = new LinesEvaluator();
            }
        }

        /** Edge-snapshots of the edges moving, or paused after they were seen moving: those matched, and all. */
        long[] seen() {
            long n = paused.edges(), m = paused.matched();
            for (int k = 0; k < BINS.length; k++) {
                if (BINS[k] < MOVING_PX_PER_S) continue;
                n += moving[k].edges();
                m += moving[k].matched();
            }
            return new long[] {m, n};
        }

        /** The coverage of the edges moving, or paused after they were seen moving. */
        double seenCoverage() {
            long[] s = seen();
            return s[1] == 0 ? Double.NaN : (double) s[0] / s[1];
        }
    }

    /** Scores r's snapshots (SimRun keeps those after its skip) by class, against r's scene up to {@code durationUs}. */
    static Classes score(SimRun r, long durationUs) {
        EdgeTruth truth = (EdgeTruth) r.scene;
        // per edge, the first time it had moved across itself at MOVING_PX_PER_S or more (over a
        // window, in 10 ms steps from the scene's start): before that it was never seen moving
        Map<Integer, Long> firstMoved = new HashMap<>();
        for (long t = WINDOW_US; t <= durationUs; t += 10_000) {
            List<TrueSegment> now = truth.edgesAt(t);
            double[] v = speeds(now, truth.edgesAt(t - WINDOW_US));
            for (int i = 0; i < now.size(); i++) if (v[i] >= MOVING_PX_PER_S) firstMoved.putIfAbsent(now.get(i).id(), t);
        }
        Classes c = new Classes();
        for (SegmentSnapshot s : r.snapshots) {
            List<TrueSegment> now = truth.edgesAt(s.timeUs());
            double[] speed = speeds(now, truth.edgesAt(s.timeUs() - WINDOW_US));
            double fastest = 0;
            for (double v : speed) fastest = Math.max(fastest, v);
            List<TrueSegment> still = new ArrayList<>(), never = new ArrayList<>();
            List<List<TrueSegment>> mv = new ArrayList<>(), cr = new ArrayList<>();
            for (int k = 0; k < BINS.length; k++) { mv.add(new ArrayList<>()); cr.add(new ArrayList<>()); }
            for (int i = 0; i < now.size(); i++) {
                if (fastest < MOVING_PX_PER_S) {
                    Long moved = firstMoved.get(now.get(i).id());
                    (moved != null && moved <= s.timeUs() ? still : never).add(now.get(i));
                    continue;
                }
                int k = BINS.length - 1;
                while (speed[i] < BINS[k]) k--;
                (speed[i] >= MOVING_PX_PER_S ? mv : cr).get(k).add(now.get(i));
            }
            c.paused.add(s, still, r.geometry);
            c.unseen.add(s, never, r.geometry);
            for (int k = 0; k < BINS.length; k++) {
                c.moving[k].add(s, mv.get(k), r.geometry);
                c.creeping[k].add(s, cr.get(k), r.geometry);
            }
        }
        return c;
    }

    public static void main(String[] a) {
        String sceneName = a[0];
        Map<String, String> sp = SimRun.parse(a[1]);
        Map<String, String> fp = SimRun.parse(a.length > 2 ? a[2] : "");
        long dur = a.length > 3 ? Long.parseLong(a[3]) : 500_000;
        Map<String, String> simp = SimRun.parse(a.length > 4 ? a[4] : "");
        long skip = a.length > 5 ? Long.parseLong(a[5]) : dur / 5;
        SimRun r = SimRun.run(sceneName, sp, simp, fp, dur, skip);
        Classes c = score(r, dur);
        System.out.printf("%s %s %s %s: coverage %.3f (%d of %d edge-snapshots)%n", sceneName, sp, fp, simp,
                r.eval.coverage(), r.eval.matched(), r.eval.edges());
        line("paused, seen moving before", c.paused);
        line("paused, never seen moving", c.unseen);
        for (int k = 0; k < BINS.length; k++) {
            String range = BINS[k] + (k + 1 < BINS.length ? "-" + BINS[k + 1] : "+") + " px/s";
            if (BINS[k] < MOVING_PX_PER_S) line("creeping " + range + ", the scene moving", c.creeping[k]);
            else line("moving " + range, c.moving[k]);
        }
        long[] seen = c.seen();
        System.out.printf("  moving, or paused after it was seen moving: coverage %.3f (%d of %d)%n", c.seenCoverage(), seen[0], seen[1]);
    }

    /** Each edge's speed across itself (px/s) from its place in {@code before} (same id) over WINDOW_US; infinite when new. */
    static double[] speeds(List<TrueSegment> now, List<TrueSegment> before) {
        Map<Integer, TrueSegment> b = new HashMap<>();
        for (TrueSegment e : before) b.put(e.id(), e);
        double[] v = new double[now.size()];
        for (int i = 0; i < now.size(); i++) {
            TrueSegment e = now.get(i), p = b.get(e.id());
            double len = e.length();
            if (p == null || len == 0) { v[i] = Double.POSITIVE_INFINITY; continue; }
            double nx = -(e.y1() - e.y0()) / len, ny = (e.x1() - e.x0()) / len;
            v[i] = Math.abs((e.midX() - p.midX()) * nx + (e.midY() - p.midY()) * ny) / (WINDOW_US * 1e-6);
        }
        return v;
    }

    private static void line(String what, LinesEvaluator e) {
        if (e.edges() == 0) { System.out.printf("  %-44s none%n", what); return; }
        System.out.printf("  %-44s coverage %.3f (%d of %d)%n", what, e.coverage(), e.matched(), e.edges());
    }
}
