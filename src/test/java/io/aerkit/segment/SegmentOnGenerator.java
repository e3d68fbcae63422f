package io.aerkit.segment;

import io.aerkit.eval.SegmentsEvaluator;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.sim.EventLabels;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** Runs the segment filter over a generator scene and scores its labels against the scene's per-event labels. */
final class SegmentOnGenerator {
    final SegmentsEvaluator score;
    final List<SegmentLabels> labels = new ArrayList<>();
    final List<SegmentModels> models = new ArrayList<>();
    final int events;

    /** {@code sets}: simulator/scene settings "name=value"; {@code params}: filter parameters "name=value". */
    SegmentOnGenerator(String scene, long durationUs, long seed, List<String> sets, List<String> params) {
        Simulator sim = new Simulator(Scenes.create(scene));
        sim.parameters().set("seed", Long.toString(seed));
        for (String s : sets) sim.set(s);
        sim.start(null, durationUs);
        EventPacket all = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        events = all.size();
        SegmentFilter f = new SegmentFilter();
        for (String p : params) {
            String[] kv = p.split("=", 2);
            f.parameters().set(kv[0], kv[1]);
        }
        f.initialize(sim.geometry());
        f.results().subscribe(SegmentLabels.KIND, labels::add);
        f.results().subscribe(SegmentModels.KIND, models::add);
        for (int s = 0; s < all.size(); s += 4096) f.filterPacket(all.slice(s, Math.min(all.size(), s + 4096)));
        f.finish();
        int n = 0;
        for (SegmentLabels l : labels) n += l.size();
        int[] window = new int[n];
        int[] label = new int[n];
        int i = 0;
        for (SegmentLabels l : labels) {
            for (int e = 0; e < l.size(); e++, i++) {
                window[i] = (int) l.window();
                label[i] = l.label(e);
            }
        }
        EventLabels truth = sim.labels();
        score = SegmentsEvaluator.score(new SegmentsEvaluator.Labels(Path.of(scene + " (in memory)"), window, label, n),
                e -> truth.get((int) e), truth.size());
    }
}
