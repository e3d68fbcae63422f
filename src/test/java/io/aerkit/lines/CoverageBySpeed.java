package io.aerkit.lines;

import io.aerkit.eval.LinesEvaluator;
import io.aerkit.eval.MotionCoverage;
import io.aerkit.sim.EdgeTruth;

import java.util.Map;

/**
 * A diagnostic harness (test scope, like {@link SimRun}): a generator scene through the elised
 * filter in memory, its coverage told apart by how fast each true edge moves across itself
 * ({@link MotionCoverage}: paused and seen moving before, paused and never seen, creeping,
 * moving), one line a class.
 *
 * <pre>java -cp target/test-classes:target/classes:DEPS io.aerkit.lines.CoverageBySpeed SCENE SCENE_PARAMS ELISED_PARAMS DURATION_US SIM_PARAMS SKIP_US</pre>
 */
public final class CoverageBySpeed {
    private CoverageBySpeed() { }

    /** Scores r's snapshots (SimRun keeps those after its skip) by class, against r's scene up to {@code durationUs}. */
    static MotionCoverage score(SimRun r, long durationUs) {
        MotionCoverage c = new MotionCoverage((EdgeTruth) r.scene, durationUs);
        for (SegmentSnapshot s : r.snapshots) c.add(s, r.geometry);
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
        MotionCoverage c = score(r, dur);
        System.out.printf("%s %s %s %s: coverage %.3f (%d of %d edge-snapshots)%n", sceneName, sp, fp, simp,
                r.eval.coverage(), r.eval.matched(), r.eval.edges());
        for (Map.Entry<String, LinesEvaluator> e : c.classes().entrySet()) {
            LinesEvaluator v = e.getValue();
            if (v.edges() == 0) System.out.printf("  %-34s none%n", e.getKey());
            else System.out.printf("  %-34s coverage %.3f (%d of %d)%n", e.getKey(), v.coverage(), v.matched(), v.edges());
        }
        long[] seen = c.seen();
        System.out.printf("  %-34s coverage %.3f (%d of %d)%n", "moving_or_seen", c.seenCoverage(), seen[0], seen[1]);
    }
}
