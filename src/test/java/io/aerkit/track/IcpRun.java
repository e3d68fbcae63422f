package io.aerkit.track;

import io.aerkit.eval.FeatureTrack;
import io.aerkit.eval.TracksEvaluator;
import io.aerkit.eval.TracksFiles;
import io.aerkit.event.Batch;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.sim.MotionTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/** Runs a generator scene (events, frames, IMU) through a tracker (icp, emicp) in memory and scores the tracks against the scene's motion. */
final class IcpRun {
    final TracksEvaluator eval = new TracksEvaluator();
    final Map<Integer, FeatureTrack> tracks = new TreeMap<>();
    final List<FeatureTrack> truths = new ArrayList<>();
    long events;
    int firstFrameFeatures;
    EventFilter filter;

    /** The icp filter, without IMU samples. */
    static IcpRun run(String sceneName, Map<String, String> sceneParams, Map<String, String> simParams,
                      Map<String, String> filterParams, long durationUs) {
        Map<String, String> sp = new java.util.HashMap<>(simParams);
        sp.putIfAbsent("imuRateHz", "0");
        return run(new IcpFilter(), sceneName, sceneParams, sp, filterParams, durationUs);
    }

    /** The filter f (the simulator's IMU at its default rate unless simParams say otherwise). */
    static IcpRun run(EventFilter f, String sceneName, Map<String, String> sceneParams, Map<String, String> simParams,
                      Map<String, String> filterParams, long durationUs) {
        Scene scene = Scenes.create(sceneName);
        sceneParams.forEach(scene.parameters()::set);
        Simulator sim = new Simulator(scene);
        simParams.forEach(sim.parameters()::set);
        filterParams.forEach(f.parameters()::set);
        IcpRun r = new IcpRun();
        r.filter = f;
        sim.start(null, durationUs);
        FilterChain chain = new FilterChain(List.of(f));
        chain.initialize(sim.geometry());
        TrackCollector collector = new TrackCollector();
        f.results().subscribe(TrackUpdates.KIND, collector);
        Batch b = new Batch();
        long firstFrame = Long.MIN_VALUE;
        while (sim.next(b)) {
            if (firstFrame == Long.MIN_VALUE && !b.frames().isEmpty()) firstFrame = b.frames().get(0).timestampUs();
            r.events += b.events().size();
            chain.process(b, p -> { });
        }
        chain.finish();
        for (Map.Entry<Integer, List<double[]>> e : collector.rows().entrySet()) {
            FeatureTrack est = TracksFiles.track(e.getKey(), e.getValue(), true);
            r.tracks.put(e.getKey(), est);
            if (est.firstUs() == firstFrame) r.firstFrameFeatures++;
            FeatureTrack truth = TracksEvaluator.trueTrack(e.getKey(), est.firstUs(), est.x()[0], est.y()[0], (MotionTruth) scene,
                    sim.geometry(), durationUs, 1000);
            r.truths.add(truth);
            r.eval.add(est, truth);
        }
        return r;
    }

    public static void main(String[] a) {
        long t0 = System.nanoTime();
        String name = System.getProperty("tracker", "icp");
        Map<String, String> simP = parse(a.length > 2 ? a[2] : "");
        if (name.equals("icp")) simP.putIfAbsent("imuRateHz", "0");
        IcpRun r = run(name.equals("emicp") ? new EmIcpFilter() : new IcpFilter(), a[0], parse(a.length > 1 ? a[1] : ""), simP,
                parse(a.length > 3 ? a[3] : ""), a.length > 4 ? Long.parseLong(a[4]) : 1_000_000);
        Map<String, Object> rep = r.eval.report();
        Object per = rep.remove("per_track");
        System.out.println(a[0] + " events=" + r.events + " firstFrameFeatures=" + r.firstFrameFeatures + " " + rep
                + " lost=" + lostCounts(r.filter) + (r.filter instanceof EmIcpFilter e ? " windows=" + e.tracker().windows() + " iterations="
                + e.tracker().iterations() : "") + String.format(" %.1fs", (System.nanoTime() - t0) / 1e9));
        if (a.length > 5 && a[5].equals("x")) System.out.println(per);
        if (a.length > 5 && !a[5].equals("x")) {
            int id = Integer.parseInt(a[5]);
            FeatureTrack est = r.tracks.get(id);
            FeatureTrack tr = r.truths.stream().filter(t -> t.id() == id).findFirst().orElseThrow();
            double[] p = new double[3];
            for (int k = 0; k < tr.size(); k += Integer.getInteger("step", 25)) {
                est.at(tr.tUs()[k], p);
                System.out.printf("t=%d dx=%.3f dy=%.3f dth=%.3f deg%n", tr.tUs()[k], p[0] - tr.x()[k], p[1] - tr.y()[k],
                        Math.toDegrees(p[2] - tr.theta()[k]));
            }
        }
    }

    static io.aerkit.event.DropCounts lostCounts(EventFilter f) {
        return f instanceof EmIcpFilter e ? e.lostCounts() : ((IcpFilter) f).lostCounts();
    }

    private static Map<String, String> parse(String s) { return io.aerkit.lines.SimRun.parse(s); }
}
