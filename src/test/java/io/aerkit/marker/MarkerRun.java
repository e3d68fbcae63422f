package io.aerkit.marker;

import io.aerkit.eval.MarkersEvaluator;
import io.aerkit.event.Batch;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.sim.MarkerTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/** Runs the generator's marker scene through a marker filter in memory and scores it against the scene's truth. */
final class MarkerRun {
    final List<MarkerPackets> packets = new ArrayList<>();
    final List<MarkerDetections> detections = new ArrayList<>();
    MarkersEvaluator eval;
    long events;

    /** The simulator's noisy setting of issue 21: threshold spread σ 0.05, 2 Hz/pixel noise, 500 µs refractory period. */
    static final Map<String, String> NOISY = Map.of("thresholdSigma", "0.05", "noiseRateHz", "2", "refractoryUs", "500");

    final List<MarkerPoses> poses = new ArrayList<>();

    static MarkerRun run(Map<String, String> sceneParams, Map<String, String> simParams, EventFilter f, long durationUs) {
        return run(sceneParams, simParams, f, durationUs, null);
    }

    /** With a camera calibration ({@code null}: none) given to the filter. */
    static MarkerRun run(Map<String, String> sceneParams, Map<String, String> simParams, EventFilter f, long durationUs,
                         io.aerkit.camera.CameraCalibration calibration) {
        Scene scene = Scenes.create("marker");
        sceneParams.forEach(scene.parameters()::set);
        Simulator sim = new Simulator(scene);
        if (!f.wantsFrames()) sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        simParams.forEach(sim.parameters()::set);
        sim.start(null, durationUs);
        f.initialize(sim.geometry(), calibration);
        MarkerRun r = new MarkerRun();
        f.results().subscribe(MarkerPoses.KIND, r.poses::add);
        f.results().subscribe(MarkerPackets.KIND, r.packets::add);
        f.results().subscribe(MarkerDetections.KIND, r.detections::add);
        Batch b = new Batch();
        while (sim.next(b)) {
            r.events += b.events().size();
            if (f.wantsFrames()) for (io.aerkit.event.Frame fr : b.frames()) f.acceptFrame(fr);
            f.filterPacket(b.events());
        }
        f.finish();
        r.eval = MarkersEvaluator.score(r.packets, r.detections, (MarkerTruth) scene);
        return r;
    }

    static ArucoFilter aruco(String dictionary) {
        ArucoFilter f = new ArucoFilter();
        f.parameters().set("dictionary", dictionary);
        return f;
    }

    /** Prints the scores of a few settings: MarkerRun [dict id motion speed noisy]. */
    public static void main(String[] a) {
        String dict = a.length > 0 ? a[0] : "DICT_ARUCO_MIP_36h12";
        String id = a.length > 1 ? a[1] : "7";
        String motion = a.length > 2 ? a[2] : "horizontal";
        String speed = a.length > 3 ? a[3] : "300";
        boolean noisy = a.length > 4 && a[4].equals("noisy");
        long dur = (long) (2.2 * 250e6 / Double.parseDouble(speed)) + 50_000;
        Map<String, String> scene = Map.of("dictionary", dict, "id", id, "motion", motion, "speedPxPerS", speed);
        long t0 = System.nanoTime();
        MarkerRun r = run(scene, noisy ? NOISY : Map.of(), aruco(dict), dur);
        System.out.printf("%s id %s %s %s px/s%s: %s  (%d events, %.1f s)%n", dict, id, motion, speed, noisy ? " noisy" : "",
                r.eval, r.events, (System.nanoTime() - t0) / 1e9);
    }
}
