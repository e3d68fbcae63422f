package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import io.aerkit.sim.TrueSegment;

import java.util.List;

/**
 * A diagnostic harness (test scope, like {@link SimRun}): how many events each true edge of a
 * generator scene fires within 1.5 px of itself (away from its ends) in a time range, and what the
 * detector (defaults) makes of them: how many get a level-line angle, an angle within the
 * tolerance of the edge's, a region, a region of at least minSupport pixels. Tells an edge the
 * detector fails to report from one that fires (almost) no events.
 *
 * <pre>java -cp target/test-classes:target/classes:DEPS io.aerkit.lines.EdgeEvents SCENE SCENE_PARAMS SIM_PARAMS FROM_US TO_US</pre>
 */
public final class EdgeEvents {
    private EdgeEvents() { }

    public static void main(String[] a) {
        Scene scene = Scenes.create(a[0]);
        SimRun.parse(a[1]).forEach(scene.parameters()::set);
        Simulator sim = SimRun.eventsOnly(scene);
        SimRun.parse(a[2]).forEach(sim.parameters()::set);
        long from = Long.parseLong(a[3]), to = Long.parseLong(a[4]);
        ElisedConfig cfg = new ElisedConfig();
        sim.start(null, to);
        int w = sim.geometry().width();
        ElisedDetector d = new ElisedDetector(w, sim.geometry().height(), cfg);
        double tol = Math.toRadians(cfg.toleranceDeg);
        long[][] n = new long[0][];
        Batch b = new Batch();
        while (sim.next(b)) {
            EventPacket p = b.events();
            for (int i = 0; i < p.size(); i++) {
                long t = p.t(i);
                int x = p.x(i), y = p.y(i);
                d.addEvent(t, x, y, p.on(i));
                if (t < from) continue;
                List<TrueSegment> edges = ((EdgeTruth) scene).edgesAt(t);
                if (n.length < edges.size()) n = java.util.Arrays.copyOf(n, edges.size());
                for (int e = 0; e < edges.size(); e++) {
                    TrueSegment s = edges.get(e);
                    double dx = s.x1() - s.x0(), dy = s.y1() - s.y0(), len = s.length();
                    double px = x + 0.5 - s.x0(), py = y + 0.5 - s.y0();
                    double along = (px * dx + py * dy) / len;
                    if (along < 2 || along > len - 2 || s.distanceToLine(x + 0.5, y + 0.5) > 1.5) continue;
                    if (n[e] == null) n[e] = new long[5];
                    n[e][0]++;
                    LevelLineMap m = d.pixelMap();
                    int idx = y * w + x;
                    if ((m.state(idx) & LevelLineMap.HAS_ANGLE) != 0) {
                        n[e][1]++;
                        double ang = 0.5 * Math.atan2(m.s2(idx), m.c2(idx));
                        if (Math.abs(Math.IEEEremainder(ang - Math.atan2(dy, dx), Math.PI)) <= tol) n[e][2]++;
                    }
                    int lab = m.label(idx);
                    if (lab != LevelLineMap.NONE) {
                        n[e][3]++;
                        if (d.regions().get(lab).size() >= cfg.minSupport) n[e][4]++;
                    }
                }
            }
            if (p.size() > 0) d.snapshot(p.t(p.size() - 1), null);
        }
        for (int e = 0; e < n.length; e++) {
            long[] c = n[e] == null ? new long[5] : n[e];
            System.out.printf("edge %d: %d events within 1.5 px, %d with an angle, %d within the tolerance of the edge's, %d in a region, %d in a region of >= minSupport%n",
                    e, c[0], c[1], c[2], c[3], c[4]);
        }
    }
}
