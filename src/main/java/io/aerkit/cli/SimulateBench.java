package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code aerkit bench simulate SCENE}: events generated per second by the simulator in memory
 * (rendering, event model, frames and IMU as configured; no file), median of runs after warm-up.
 */
@Command(name = "simulate", mixinStandardHelpOptions = true, description = "Events generated per second for one scene (in memory, no file).")
final class SimulateBench implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "SCENE", description = "Scene name, or 'all'.")
    String scene;

    @Option(names = "--duration", defaultValue = "1", description = "Simulated seconds per run (default: ${DEFAULT-VALUE}).")
    double durationS;

    @Option(names = "--set", paramLabel = "param=value", description = "Scene or simulator (sim.name) parameter; repeatable.")
    List<String> settings = new ArrayList<>();

    @Option(names = "--warmup", defaultValue = "2", description = "Warm-up runs (default: ${DEFAULT-VALUE}).")
    int warmup;

    @Option(names = "--runs", defaultValue = "5", description = "Measured runs (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--json", description = "Print one JSON object per scene.")
    boolean json;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        List<String> names = scene.equals("all") ? Scenes.names() : List.of(scene);
        for (String n : names) bench(n);
        return 0;
    }

    private void bench(String name) {
        Simulator sim = new Simulator(UsageException.check(() -> Scenes.create(name)));
        for (String s : settings) UsageException.check(() -> sim.set(s));
        long durationUs = Math.round(durationS * 1e6);
        double[] secs = new double[runs];
        long events = 0;
        long samples = 0;
        Batch b = new Batch();
        for (int rep = -warmup; rep < runs; rep++) {
            long t0 = System.nanoTime();
            sim.start(null, durationUs);
            long n = 0;
            while (sim.next(b)) n += b.events().size();
            double s = (System.nanoTime() - t0) / 1e9;
            if (rep >= 0) secs[rep] = s;
            events = n;
            samples = sim.samples();
        }
        double med = BenchCommand.median(secs);
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("scene", name);
        r.put("simulated_s", durationS);
        r.put("events", events);
        r.put("samples", samples);
        r.put("seconds", med);
        r.put("mev_per_s", events / med / 1e6);
        r.put("realtime_factor", durationS / med);
        r.put("runs", runs);
        BenchCommand.report(spec.commandLine().getOut(), json, r, "simulate " + name + String.format(java.util.Locale.ROOT,
                " (%.1f× real time, %d samples)", durationS / med, samples));
    }
}
