package io.aerkit.cli;

import io.aerkit.io.Json;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code aerkit bench}: throughput of filters and readers (median of repetitions after warm-up). */
@Command(name = "bench", mixinStandardHelpOptions = true, description = "Measure throughput of a filter or a reader.",
        subcommands = {BenchCommand.FilterBench.class, ReadBench.class, SimulateBench.class, LiveBench.class})
final class BenchCommand implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Median of an array of seconds. */
    static double median(double[] v) {
        double[] c = v.clone();
        Arrays.sort(c);
        int n = c.length;
        return n % 2 == 1 ? c[n / 2] : (c[n / 2 - 1] + c[n / 2]) / 2;
    }

    /** Prints a bench result as one JSON line or a readable line. */
    static void report(PrintWriter o, boolean json, Map<String, Object> r, String what) {
        if (json) {
            o.println(Json.writeLine(r));
        } else {
            String warm = r.containsKey("warmup_runs") ? " after " + r.get("warmup_runs") + " warm-up runs" : "";
            String best = r.containsKey("best_mev_per_s") ? String.format(Locale.ROOT, " (best run %.2f)", (Double) r.get("best_mev_per_s")) : "";
            String cpu = r.containsKey("mev_per_cpu_s") ? String.format(Locale.ROOT, "; %.2f M events per CPU second of the thread",
                    (Double) r.get("mev_per_cpu_s")) : "";
            o.printf(Locale.ROOT, "%s: %,d events in %.4f s (median of %s runs%s) = %.2f M events/s%s%s%n", what,
                    (Long) r.get("events"), (Double) r.get("seconds"), r.get("runs"), warm, (Double) r.get("mev_per_s"), best, cpu);
            for (Map.Entry<String, Object> e : r.entrySet()) {
                if (!e.getKey().startsWith("ms_per_")) continue;
                String kind = e.getKey().substring(7);
                o.printf(Locale.ROOT, "  %.3f ms per %s result, %.3f ms of the thread's CPU time (%s per run)%n", (Double) e.getValue(), kind,
                        (Double) r.get("cpu_ms_per_" + kind), r.get(kind + "_per_run"));
            }
        }
    }

    @Command(name = "filter", mixinStandardHelpOptions = true, description = "Events per second of one filter over a recording held in memory.")
    static final class FilterBench implements Callable<Integer> {
        @Parameters(index = "0", description = "Filter name.")
        String name;

        @Option(names = {"-i", "--input"}, description = "Recording (default: the bundled default recording).")
        Path input;

        @Option(names = "--set", description = "Set a parameter: filter.param=value (repeatable).")
        List<String> settings = new ArrayList<>();

        @Option(names = "--packet-events", defaultValue = "65536", description = "Events per packet (default: ${DEFAULT-VALUE}).")
        int packetEvents;

        @Option(names = "--warmup", defaultValue = "5", description = "Warm-up runs (default: ${DEFAULT-VALUE}).")
        int warmup;

        @Option(names = "--runs", defaultValue = "7", description = "Measured runs (default: ${DEFAULT-VALUE}).")
        int runs;

        @Option(names = "--min-events", defaultValue = "20000000", description = "Repeat the recording until a run covers at least this many events (default: ${DEFAULT-VALUE}).")
        long minEvents;

        @Option(names = "--json", description = "Print one JSON object.")
        boolean json;

        @CommandLine.Mixin
        FormatOptions formatOptions = new FormatOptions();

        @CommandLine.Mixin
        CalibrationOption calibOption = new CalibrationOption();

        @CommandLine.Spec
        CommandLine.Model.CommandSpec spec;

        @Override
        public Integer call() throws Exception {
            io.aerkit.camera.CameraCalibration calib = calibOption.resolve(null, null);
            FilterRegistry registry = FilterRegistry.discover();
            EventFilter filter = UsageException.check(() -> registry.create(name));
            FilterChain chain = new FilterChain(List.of(filter));
            for (String s : settings) UsageException.check(() -> FilterRegistry.applySetting(chain, s));
            boolean frames = filter.wantsFrames();
            boolean imuWanted = filter.wantsImu();
            // a filter that needs frames and names a scene is benchmarked on that scene when no input is given
            boolean simulate = input == null && filter.needsFrames() && !filter.exampleScene().isEmpty();
            Path in = input != null ? input : simulate ? Path.of("sim:" + filter.exampleScene()) : RunCommand.defaultRecording();
            EventPacket all = new EventPacket(1 << 16);
            List<io.aerkit.event.Frame> frameList = new ArrayList<>();
            io.aerkit.event.ImuPacket imu = new io.aerkit.event.ImuPacket();
            SensorGeometry g;
            try (RecordingReader r = simulate ? simulated(filter.exampleScene())
                    : Formats.open(in, formatOptions.apply(ReadOptions.byCount(1 << 16)))) {
                g = r.geometry();
                if (calib == null) calib = r.calibration().orElse(null);
                Batch b = new Batch();
                while (r.read(b)) {
                    all.addAll(b.events());
                    if (frames) frameList.addAll(b.frames());
                    if (imuWanted) imu.addAll(b.imu());
                }
            }
            if (all.isEmpty()) throw new IllegalArgumentException(in + ": no events to benchmark on");
            Replay.requireFrames(in.toString(), chain, frameList.size());
            List<EventPacket> packets = new ArrayList<>();
            for (int i = 0; i < all.size(); i += packetEvents) packets.add(all.slice(i, Math.min(all.size(), i + packetEvents)));
            List<Batch> batches = frames || imuWanted ? batches(packets, frameList, imu) : null;
            int loops = (int) Math.max(1, (minEvents + all.size() - 1) / all.size());
            chain.initialize(g, calib);
            long[] sink = {0};
            // results per run by kind, so a filter that cuts the stream into packets (aruco) reports time per packet
            Map<String, long[]> resultCounts = new LinkedHashMap<>();
            for (io.aerkit.pipeline.ResultKind<?> k : filter.results().kinds()) {
                long[] c = new long[1];
                resultCounts.put(k.name(), c);
                filter.results().subscribe(k, res -> c[0]++);
            }
            double[] secs = new double[runs];
            double[] cpu = new double[runs];
            java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
            for (int rep = -warmup; rep < runs; rep++) {
                filter.reset();
                for (long[] c : resultCounts.values()) c[0] = 0;
                long c0 = mx.getCurrentThreadCpuTime();
                long t0 = System.nanoTime();
                for (int l = 0; l < loops; l++) {
                    if (batches != null) {
                        for (Batch b : batches) chain.process(b, p -> sink[0] += p.size());
                    } else {
                        for (EventPacket p : packets) sink[0] += filter.filterPacket(p).size();
                    }
                    // successive loops restart time: reset so that time never runs backwards
                    if (l + 1 < loops) filter.reset();
                }
                double s = (System.nanoTime() - t0) / 1e9;
                if (rep >= 0) {
                    secs[rep] = s;
                    cpu[rep] = (mx.getCurrentThreadCpuTime() - c0) / 1e9;
                }
            }
            double med = median(secs);
            double medCpu = median(cpu);
            long events = (long) all.size() * loops;
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("filter", name);
            r.put("input", in.toString());
            r.put("events", events);
            r.put("seconds", med);
            r.put("mev_per_s", events / med / 1e6);
            // on a shared host the thread's CPU time says what the filter costs, whatever else runs
            r.put("cpu_seconds", medCpu);
            r.put("mev_per_cpu_s", events / medCpu / 1e6);
            r.put("runs", runs);
            r.put("passed_fraction", (double) sink[0] / ((double) events * (runs + warmup)));
            if (frames) r.put("frames", (long) frameList.size() * loops);
            if (imuWanted) r.put("imu_samples", (long) imu.size() * loops);
            for (Map.Entry<String, long[]> e : resultCounts.entrySet()) {
                if (e.getValue()[0] == 0) continue;
                r.put(e.getKey() + "_per_run", e.getValue()[0]);
                r.put("ms_per_" + e.getKey(), med * 1000 / e.getValue()[0]);
                r.put("cpu_ms_per_" + e.getKey(), medCpu * 1000 / e.getValue()[0]);
            }
            report(spec.commandLine().getOut(), json, r, "filter " + name);
            return 0;
        }
    

        /** One second of a generator scene with the simulator's defaults (frames at 20 Hz), as a recording. */
        private static RecordingReader simulated(String scene) {
            io.aerkit.sim.Simulator sim = new io.aerkit.sim.Simulator(io.aerkit.sim.Scenes.create(scene));
            return new io.aerkit.sim.SimulatedRecording(sim, null, 1_000_000);
        }

        /** The packets as batches, each with the frames and IMU samples after the previous packet's last event up to its own last. */
        private static List<Batch> batches(List<EventPacket> packets, List<io.aerkit.event.Frame> frames, io.aerkit.event.ImuPacket imu) {
            List<Batch> out = new ArrayList<>();
            int fi = 0;
            int ii = 0;
            for (int k = 0; k < packets.size(); k++) {
                EventPacket p = packets.get(k);
                Batch b = new Batch(p);
                boolean last = k == packets.size() - 1;
                while (fi < frames.size() && (last || frames.get(fi).timestampUs() <= p.lastTimestamp())) b.frames().add(frames.get(fi++));
                while (ii < imu.size() && (last || imu.t(ii) <= p.lastTimestamp())) b.imu().addFrom(imu, ii++);
                out.add(b);
            }
            return out;
        }
    }
}