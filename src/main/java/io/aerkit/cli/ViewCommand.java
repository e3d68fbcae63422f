package io.aerkit.cli;

import io.aerkit.viewer.Viewer;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.awt.Dimension;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/** {@code aerkit view}: the desktop event viewer (see docs/viewer.md). */
@Command(name = "view", mixinStandardHelpOptions = true,
        description = {"Open the desktop event viewer.",
                "With --screenshot: play to --at as fast as possible, save the window as PNG and exit."})
final class ViewCommand implements Callable<Integer> {
    @Parameters(arity = "0..1", paramLabel = "FILE", description = {"Recording to open (any format aerkit reads), sim:SCENE for a generated stream, e.g. sim:rotating-bar,",
            "or a live DV network stream: tcp://HOST:PORT or unix:/path (servers merged: tcp://h:7777,tcp://h:7778)."})
    Path file;

    @Option(names = {"-c", "--chain"}, description = "Comma-separated filter names (default: the chain saved by the last session).")
    String chain;

    @Option(names = "--chain-file", description = "Chain file to load (as written by File > Export Chain).")
    Path chainFile;

    @Option(names = "--set", description = "Set a parameter: filter.param=value (repeatable; applied after the chain).")
    List<String> settings = new ArrayList<>();

    @Option(names = "--screenshot", paramLabel = "OUT.png", description = "Save a screenshot of the window at --at and exit.")
    Path screenshot;

    @Option(names = "--at", paramLabel = "SECONDS", defaultValue = "0", description = "Screenshot time after the first timestamp (default: ${DEFAULT-VALUE}).")
    double atSeconds;

    @Option(names = "--size", paramLabel = "WxH", description = "Window size in pixels, e.g. 1200x700.")
    String size;

    @Option(names = "--speed", defaultValue = "1", description = "Playback speed factor, or 'max' (default: ${DEFAULT-VALUE}).")
    String speed;

    @Option(names = "--window-ms", description = "Display window: time slice, or decay constant of the time surface, in ms.")
    Double windowMs;

    @Option(names = "--surface", negatable = true, description = "Show a decaying time surface instead of time slices (--no-surface: slices).")
    Boolean surface;

    @Option(names = "--frames", negatable = true, description = "Draw APS frames under the events (--no-frames: events only).")
    Boolean frames;

    @Option(names = "--play-to-end", description = "Play the whole recording at --speed, print whether playback kept up, and exit.")
    boolean playToEnd;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @picocli.CommandLine.Mixin
    CalibrationOption calibOption = new CalibrationOption();

    @picocli.CommandLine.Mixin
    LiveOption live = new LiveOption();

    @Override
    public Integer call() throws Exception {
        if (chain != null && chainFile != null) throw new CommandLine.ParameterException(spec.commandLine(), "give --chain or --chain-file, not both");
        boolean liveInput = file != null && (file.toString().startsWith("tcp:/") || file.toString().startsWith("unix:"));
        if (file != null && !liveInput && !file.toString().startsWith("sim:") && !Files.exists(file)) throw new NoSuchFileException(file.toString());
        live.check();
        if (live.waitClients > 0) throw new CommandLine.ParameterException(spec.commandLine(), "--stream-out-wait applies to run, not view");
        io.aerkit.io.dvnet.LiveOptions lo = live.options();
        if ((screenshot != null || playToEnd) && file == null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--screenshot and --play-to-end need a FILE");
        }
        if (windowMs != null && !(windowMs >= 0.1 && windowMs <= 10_000)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--window-ms must be in 0.1..10000");
        }
        if (atSeconds < 0) throw new CommandLine.ParameterException(spec.commandLine(), "--at must be >= 0");
        // an unknown filter or parameter is bad usage: found here, before a window opens
        if (chain != null) UsageException.check(() -> io.aerkit.pipeline.FilterRegistry.discover().chain(chain, settings));
        String chainText = chainFile != null ? Files.readString(chainFile) : null;
        Viewer.Options o = new Viewer.Options(file, chain, chainFile, settings, screenshot, atSeconds, parseSize(), parseSpeed(),
                playToEnd, null, new Viewer.Display(windowMs, surface, frames), calibOption.resolve(chainText, chainFile));
        return Viewer.run(o, spec.commandLine().getOut(), formatOptions.map(), lo, live.streamOut,
                io.aerkit.io.aedat4.Compression.parse(live.streamOutCompression));
    }

    private Dimension parseSize() {
        if (size == null) return null;
        String[] wh = size.toLowerCase(Locale.ROOT).split("x");
        try {
            if (wh.length == 2) {
                int w = Integer.parseInt(wh[0].trim());
                int h = Integer.parseInt(wh[1].trim());
                if (w >= 100 && h >= 100 && w <= 10_000 && h <= 10_000) return new Dimension(w, h);
            }
        } catch (NumberFormatException e) {
            // fall through to the usage error below
        }
        throw new CommandLine.ParameterException(spec.commandLine(), "--size: expected WxH between 100x100 and 10000x10000, got '" + size + "'");
    }

    private double parseSpeed() {
        if (speed.equalsIgnoreCase("max")) return Double.POSITIVE_INFINITY;
        try {
            double s = Double.parseDouble(speed);
            if (s > 0 && Double.isFinite(s)) return s;
        } catch (NumberFormatException e) {
            // fall through
        }
        throw new CommandLine.ParameterException(spec.commandLine(), "--speed: expected a positive number or 'max', got '" + speed + "'");
    }
}
