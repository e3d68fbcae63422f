package io.aerkit.segment;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

class SegmentDevTest {
    @Test
    void dev() {
        String scene = System.getProperty("scene", "independent-object");
        Simulator sim = new Simulator(Scenes.create(scene));
        sim.parameters().set("seed", "5");
        for (String s : System.getProperty("sets", "").split(";")) if (!s.isBlank()) sim.set(s);
        sim.start(null, Long.getLong("dur", 300_000));
        EventPacket ev = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) ev.addAll(b.events());
        int N = 15000;
        MotionSegmenter seg = new MotionSegmenter(sim.geometry().width(), sim.geometry().height());
        MotionSegmenter.Config c = new MotionSegmenter.Config();
        List<double[]> warm = new ArrayList<>();
        double sumIou = 0; int win = 0; int det = 0; long ns = 0;
        for (int s = 0; s + N <= ev.size(); s += N) {
            short[] xs = java.util.Arrays.copyOfRange(ev.xs(), s, s + N);
            short[] ys = java.util.Arrays.copyOfRange(ev.ys(), s, s + N);
            long[] ts = java.util.Arrays.copyOfRange(ev.timestamps(), s, s + N);
            long t0 = System.nanoTime();
            MotionSegmenter.Output o = seg.segment(xs, ys, ts, N, warm, c);
            ns += System.nanoTime() - t0;
            warm = o.models;
            int maxLabel = 0;
            for (int e = 0; e < N; e++) maxLabel = Math.max(maxLabel, sim.labels().get(s + e));
            StringBuilder sb = new StringBuilder();
            for (int obj = 1; obj <= maxLabel; obj++) {
                double best = 0;
                for (int l = -1; l < o.models.size(); l++) {
                    int inter = 0, uni = 0;
                    for (int e = 0; e < N; e++) {
                        boolean t = sim.labels().get(s + e) == obj;
                        boolean p = o.labels[e] == l;
                        if (t && p) inter++;
                        if (t || p) uni++;
                    }
                    if (uni > 0) best = Math.max(best, inter / (double) uni);
                }
                sumIou += best; win++; if (best >= 0.5) det++;
                sb.append(String.format(" obj%d %.3f", obj, best));
            }
            StringBuilder ms = new StringBuilder();
            for (double[] m : o.models) ms.append(String.format(" (%.0f,%.0f)", m[0], m[1]));
            int noise = 0; for (int e = 0; e < N; e++) if (o.labels[e] < 0) noise++;
            System.out.println("window " + s / N + " dt " + (ts[N-1]-ts[0]) + "us" + sb + " models" + ms + " noise " + noise);
        }
        System.out.println(java.util.Arrays.toString(java.util.Arrays.stream(MotionSegmenter.PROF).map(v->v/1000000).toArray()));System.out.printf("mean IoU %.3f detection %.3f, %.1f ms/window%n", sumIou / win, det / (double) win, ns / 1e6 / Math.max(1, win));
    }
}
