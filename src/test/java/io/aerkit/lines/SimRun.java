package io.aerkit.lines;

import io.aerkit.eval.LinesEvaluator;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/** Runs a generator scene through the elised filter in memory and scores the snapshots. */
public final class SimRun {
    final LinesEvaluator eval = new LinesEvaluator();
    final List<SegmentSnapshot> snapshots = new ArrayList<>();
    /** The support measure over the whole run (every snapshot, the first ones included). */
    io.aerkit.eval.SegmentSupport support;
    long events;
    /** The simulated sensor. */
    SensorGeometry geometry;
    /** The scene, set up by the run (its truth at any time). */
    Scene scene;

    /**
     * @param sceneParams scene parameter settings
     * @param filterParams elised parameter settings
     * @param skipUs      snapshots before this time are not scored (the buffer fills)
     */
    static SimRun run(String sceneName, Map<String, String> sceneParams, Map<String, String> filterParams,
                      long durationUs, long skipUs) {
        return run(sceneName, sceneParams, Map.of(), filterParams, durationUs, skipUs);
    }

    /** As {@link #run(String, Map, Map, long, long)}, with the simulator's parameters (e.g. noiseRateHz) too. */
    static SimRun run(String sceneName, Map<String, String> sceneParams, Map<String, String> simParams, Map<String, String> filterParams,
                      long durationUs, long skipUs) {
        Scene scene = Scenes.create(sceneName);
        sceneParams.forEach(scene.parameters()::set);
        Simulator sim = eventsOnly(scene);
        simParams.forEach(sim.parameters()::set);
        ElisedFilter f = new ElisedFilter();
        filterParams.forEach(f.parameters()::set);
        SimRun r = new SimRun();
        sim.start(null, durationUs);
        f.initialize(sim.geometry());
        r.geometry = sim.geometry();
        r.scene = scene;
        r.support = new io.aerkit.eval.SegmentSupport(sim.geometry().width(), sim.geometry().height());
        f.results().subscribe(SegmentSnapshot.KIND, r.support::addSnapshot);
        f.results().subscribe(SegmentSnapshot.KIND, s -> {
            if (s.timeUs() < skipUs) return;
            r.snapshots.add(s);
            r.eval.add(s, (EdgeTruth) scene, sim.geometry());
        });
        Batch b = new Batch();
        while (sim.next(b)) {
            r.events += b.events().size();
            f.filterPacket(b.events());
            r.support.addEvents(b.events());
        }
        r.support.finish();
        return r;
    }

    /** A generator scene simulated into one packet, events only. */
    record Simulated(EventPacket events, Scene scene, SensorGeometry geometry) {
        EdgeTruth truth() { return (EdgeTruth) scene; }
    }

    /**
     * Simulates a scene (its parameters, then the simulator's, e.g. noiseRateHz) for
     * {@code durationUs} into one packet.
     */
    static Simulated simulate(String sceneName, Map<String, String> sceneParams, Map<String, String> simParams,
                              long durationUs) {
        Scene scene = Scenes.create(sceneName);
        sceneParams.forEach(scene.parameters()::set);
        Simulator sim = eventsOnly(scene);
        simParams.forEach(sim.parameters()::set);
        sim.start(null, durationUs);
        EventPacket all = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        return new Simulated(all, scene, sim.geometry());
    }

    /** A simulator of the scene with no frames and no IMU. */
    static Simulator eventsOnly(Scene scene) {
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        return sim;
    }

    public static void main(String[] a) {
        String scene = a[0];
        Map<String, String> sp = parse(a[1]);
        Map<String, String> fp = parse(a.length > 2 ? a[2] : "");
        long dur = a.length > 3 ? Long.parseLong(a[3]) : 500_000;
        Map<String, String> simp = parse(a.length > 4 ? a[4] : "");
        long skip = a.length > 5 ? Long.parseLong(a[5]) : dur / 5;
        long t0 = System.nanoTime();
        SimRun r = run(scene, sp, simp, fp, dur, skip);
        System.out.println(scene + " " + sp + " " + fp + " " + simp + " events=" + r.events + " " + r.eval.report()
                + " " + r.support.report() + String.format(" %.1fs", (System.nanoTime() - t0) / 1e9));
    }

    /** "a=1,b=2" as a map, for the command-line harnesses. */
    public static Map<String, String> parse(String s) {
        Map<String, String> m = new java.util.LinkedHashMap<>();
        if (s.isBlank()) return m;
        for (String kv : s.split(",")) {
            String[] p = kv.split("=");
            m.put(p[0], p[1]);
        }
        return m;
    }
}
