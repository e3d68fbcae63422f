package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import io.aerkit.pipeline.Parameter;
import io.aerkit.sim.GroundTruthWriter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code aerkit simulate SCENE --out FILE.aedat4 [--truth FILE.json] [--duration S] [--seed N]
 * [--set param=value]}: a synthetic AEDAT 4.0 recording (events, frames, IMU) and its ground truth.
 */
@Command(name = "simulate", mixinStandardHelpOptions = true,
        description = {"Generate a synthetic recording with exact ground truth (ESIM event model).",
                "Scenes: rotating-bar, translating-bars, rotating-star, marker, independent-object, scattered-blobs, camera-rotation,",
                "stop-and-go-square, flicker-bars.",
                "--list shows every scene and simulator parameter."})
final class SimulateCommand implements Callable<Integer> {
    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", description = "Scene name.")
    String sceneName;

    @Option(names = {"-o", "--out"}, paramLabel = "FILE", description = "Output recording (AEDAT 4.0).")
    Path out;

    @Option(names = "--truth", paramLabel = "FILE", description = "Write the ground truth as JSON (see docs/ground-truth.md).")
    Path truth;

    @Option(names = "--truth-interval-us", defaultValue = "1000", description = "Truth sampling interval, µs (default: ${DEFAULT-VALUE}).")
    long truthIntervalUs;

    @Option(names = "--duration", defaultValue = "2", description = "Duration in seconds (default: ${DEFAULT-VALUE}).")
    double durationS;

    @Option(names = "--seed", description = "Random seed (thresholds, noise, textures; default 1).")
    Long seed;

    @Option(names = "--size", paramLabel = "WxH", description = "Sensor size (default: the scene's, DAVIS240 240x180 or DVS128 for marker).")
    String size;

    @Option(names = "--set", paramLabel = "param=value", description = "Scene parameter (name or SCENE.name) or simulator parameter (sim.name); repeatable.")
    List<String> settings = new ArrayList<>();

    @Option(names = "--compression", defaultValue = "LZ4", description = "AEDAT 4.0 compression: NONE, LZ4, LZ4_HIGH, ZSTD, ZSTD_HIGH (default: ${DEFAULT-VALUE}).")
    String compression;

    @Option(names = "--list", description = "List the scenes and all parameters, and exit.")
    boolean list;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter o = spec.commandLine().getOut();
        if (list) {
            list(o);
            return 0;
        }
        if (sceneName == null) throw new CommandLine.ParameterException(spec.commandLine(), "missing SCENE (one of " + String.join(", ", Scenes.names()) + ")");
        if (out == null) throw new CommandLine.ParameterException(spec.commandLine(), "missing --out FILE.aedat4");
        if (!(durationS > 0) || durationS > 1e6) throw new CommandLine.ParameterException(spec.commandLine(), "--duration must be > 0 s, got " + durationS);
        String c = compression.toUpperCase(Locale.ROOT);
        if (!ConvertCommand.COMPRESSIONS.contains(c)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--compression must be one of " + String.join(", ", ConvertCommand.COMPRESSIONS) + ", got '" + compression + "'");
        }
        Simulator sim = new Simulator(UsageException.check(() -> Scenes.create(sceneName)));
        if (seed != null) sim.parameters().set("seed", Long.toString(seed));
        for (String s : settings) UsageException.check(() -> sim.set(s));
        SensorGeometry g = geometry(sim.scene());
        long durationUs = Math.round(durationS * 1e6);
        long events = 0;
        long frames = 0;
        long imu = 0;
        long t0 = System.nanoTime();
        sim.start(g, durationUs);
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(out, new WriteOptions(sim.geometry(), c))) {
            Batch b = new Batch();
            while (sim.next(b)) {
                events += b.events().size();
                frames += b.frames().size();
                imu += b.imu().size();
                w.write(b);
            }
        }
        double secs = (System.nanoTime() - t0) / 1e9;
        if (truth != null) {
            try (Writer tw = Files.newBufferedWriter(truth, StandardCharsets.UTF_8)) {
                GroundTruthWriter.write(tw, sim, truthIntervalUs);
            }
        }
        o.printf(Locale.ROOT, "%s: %s %dx%d, %.3f s: %,d events, %d frames, %d IMU samples (%,d refractory drops) in %.2f s = %.2f M events/s%n",
                out, sim.scene().name(), sim.geometry().width(), sim.geometry().height(), durationS, events, frames, imu,
                sim.dropped().get("refractory"), secs, events / secs / 1e6);
        if (truth != null) o.println(truth + ": ground truth every " + truthIntervalUs + " µs");
        return 0;
    }

    private SensorGeometry geometry(Scene scene) {
        if (size == null) return null;
        String[] p = size.toLowerCase(Locale.ROOT).split("x");
        try {
            if (p.length == 2) return new SensorGeometry(Integer.parseInt(p[0].trim()), Integer.parseInt(p[1].trim()), "");
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--size: " + e.getMessage());
        }
        throw new CommandLine.ParameterException(spec.commandLine(), "--size must be WIDTHxHEIGHT, got '" + size + "'");
    }

    private static void list(PrintWriter o) {
        for (String n : Scenes.names()) {
            Scene s = Scenes.create(n);
            o.printf(Locale.ROOT, "%-19s %s (default %dx%d)%n", n, s.description(), s.defaultGeometry().width(), s.defaultGeometry().height());
            for (Parameter p : s.parameters().list()) row(o, p);
        }
        o.println("simulator (sim.NAME):");
        for (Parameter p : new Simulator(Scenes.create("rotating-bar")).parameters().list()) row(o, p);
    }

    private static void row(PrintWriter o, Parameter p) {
        o.printf(Locale.ROOT, "    %-22s %-7s default %-22s range %-20s %-5s %s%n", p.name(), p.type().name().toLowerCase(Locale.ROOT),
                p.defaultAsString(), p.rangeAsString(), p.unit(), p.description());
    }
}
