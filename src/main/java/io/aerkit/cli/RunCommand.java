package io.aerkit.cli;

import io.aerkit.io.ReadOptions;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import io.aerkit.pipeline.Parameter;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code aerkit run}: batch replay of a recording through a filter chain. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = {"Replay a recording through a filter chain and write each filter's results.",
                "With no arguments: the bundled default recording through the default chain, into out/."})
final class RunCommand implements Callable<Integer> {
    /** The chain used when none is given. */
    static final String DEFAULT_CHAIN = "elised";

    @Option(names = {"-i", "--input"}, description = {"Recording, directory (searched recursively) or glob; repeatable (default: the bundled test-data/default recording).",
            "Or a live DV network stream: tcp://HOST:PORT or unix:/path (several servers, merged in time order: tcp://h:7777,tcp://h:7778)."})
    List<String> inputOptions = new ArrayList<>();

    @CommandLine.Parameters(arity = "0..*", paramLabel = "INPUT", description = "More inputs, as --input.")
    List<String> inputArgs = new ArrayList<>();

    @Option(names = {"-c", "--chain"}, description = "Comma-separated filter names (default: ${DEFAULT-VALUE}).", defaultValue = DEFAULT_CHAIN)
    String chain;

    @Option(names = "--chain-file", description = "Chain file (filters in order, enabled flags, parameters; see docs/viewer.md); --set applies after it.")
    Path chainFile;

    @Option(names = {"-o", "--out"}, description = "Output folder (default: ${DEFAULT-VALUE}); one sub-folder per input when there are several.", defaultValue = "out")
    Path out;

    @Option(names = "--set", description = "Set a parameter: filter.param=value (repeatable).")
    List<String> settings = new ArrayList<>();

    @Option(names = "--packet-events", description = "Events per packet (default: ${DEFAULT-VALUE}).", defaultValue = "65536")
    int packetEvents;

    @Option(names = "--packet-us", description = "Cut packets by time instead, µs (0: by count only).", defaultValue = "0")
    long packetUs;

    @Option(names = {"-j", "--jobs"}, description = "Files processed in parallel (default: the number of cores).")
    Integer jobs;

    @Option(names = "--resume", description = "Skip inputs whose output folder already holds a summary for the same, unchanged input run with the same chain, parameters, read options and --calib (not the rendering options).")
    boolean resume;

    @Option(names = "--render-at", split = ",", paramLabel = "SECONDS", description = "Write PNG overlays of each filter's results at these times (seconds after the first event).")
    List<Double> renderAt = new ArrayList<>();

    @Option(names = "--render-window-us", defaultValue = "10000", description = "Events shown in a render: the last this many µs (default: ${DEFAULT-VALUE}).")
    long renderWindowUs;

    @Option(names = "--no-plots", negatable = false, description = "Do not write plots (segment-length histograms and the like) as PNG.")
    boolean noPlots;

    @Option(names = "--strict", description = "A recording cut short (status truncated) fails the run: exit code 1 (default: its complete part is a result, exit 0).")
    boolean strict;

    @Option(names = {"-q", "--quiet"}, description = "No progress output.")
    boolean quiet;

    @Option(names = "--list-filters", description = "List the filters found on the class path, with their parameters, and exit.")
    boolean listFilters;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @picocli.CommandLine.Mixin
    CalibrationOption calibOption = new CalibrationOption();

    @picocli.CommandLine.Mixin
    LiveOption live = new LiveOption();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter o = spec.commandLine().getOut();
        FilterRegistry registry = FilterRegistry.discover();
        if (listFilters) {
            listFilters(registry, o);
            return 0;
        }
        if (chainFile != null && spec.commandLine().getParseResult().hasMatchedOption("--chain")) {
            throw new CommandLine.ParameterException(spec.commandLine(), "give --chain or --chain-file, not both");
        }
        String chainText = chainFile != null ? Files.readString(chainFile) : null;
        buildChain(registry, chainText); // validates names and settings once, before any work
        io.aerkit.camera.CameraCalibration calib = calibOption.resolve(chainText, chainFile);
        List<String> args = new ArrayList<>(inputOptions);
        args.addAll(inputArgs);
        live.check();
        if (args.stream().anyMatch(io.aerkit.io.dvnet.DvAddress::isLive)) {
            if (args.size() != 1) throw new CommandLine.ParameterException(spec.commandLine(), "a live stream (tcp://, unix:) is the only input of a run; merge servers with commas: tcp://h:7777,tcp://h:7778");
            return runLive(args.get(0), registry, chainText, calib, o);
        }
        if (live.streamOut.size() > 0 && args.size() != 1) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--stream-out serves one replay: give one input");
        }
        boolean bundled = args.isEmpty();
        if (bundled) args.add(defaultRecording().toString());
        InputExpander ex = new InputExpander();
        for (String a : args) ex.add(a);
        if (ex.inputs().isEmpty()) {
            throw new IllegalArgumentException("no recordings found in " + String.join(" ", args)
                    + (ex.skipped().isEmpty() ? "" : " (" + ex.skipped().size() + " files no reader recognises)"));
        }
        ReadOptions ro = formatOptions.apply(new ReadOptions(packetEvents, packetUs));
        Replay.Extras extras = new Replay.Extras(renderAt, renderWindowUs, 3, !noPlots);
        // one recording named directly writes straight into --out; directories, globs and lists get a folder per input
        boolean single = args.size() == 1 && ex.inputs().size() == 1 && ex.inputs().get(0).path().equals(Path.of(args.get(0)));
        if (!live.streamOut.isEmpty()) {
            // one file served as it is replayed (at the reader's speed)
            Path in = ex.inputs().get(0).path();
            Map<String, Object> s = Replay.run(in.toString(), in, o2 -> io.aerkit.io.Formats.open(in, o2), buildChain(registry, chainText), mkdirs(out), ro,
                    extras, BatchRunner.fingerprint(in), n2 -> { }, calib, live.hooks(spec.commandLine().getErr()));
            printSummary(s, o);
            return "truncated".equals(s.get("status")) && strict ? 1 : 0;
        }
        int n = jobs != null ? jobs : Runtime.getRuntime().availableProcessors();
        if (n < 1) throw new IllegalArgumentException("--jobs must be at least 1, got " + n);
        boolean terminal = System.console() != null;
        BatchRunner runner = new BatchRunner(() -> buildChain(registry, chainText), ro, n, resume, extras, calib);
        List<BatchRunner.Outcome> outcomes = runner.run(ex.inputs(), out, single,
                new BatchRunner.Progress(spec.commandLine().getErr(), terminal, quiet || single));
        if (single) {
            BatchRunner.Outcome oc = outcomes.get(0);
            if (oc.status().equals("failed")) throw new IOException(oc.error());
            if (oc.status().startsWith("skipped")) {
                o.println(oc.input().path() + ": skipped, output complete in " + oc.outDir()
                        + (oc.status().equals("skipped-truncated") ? " (the recording is truncated)" : ""));
                return oc.status().equals("skipped") || oc.status().equals("skipped-truncated") && !strict ? 0 : 1;
            }
            printSummary(oc.summary(), o);
            if (bundled) scoreBundled(o);
            if (oc.status().equals("truncated") && strict) {
                spec.commandLine().getErr().println("aerkit run: " + oc.input().path() + " is truncated (--strict)");
                return 1;
            }
            return 0;
        }
        return BatchReport.write(outcomes, ex.skipped(), out, o, n, strict);
    }

    private static Path mkdirs(Path p) throws IOException {
        Files.createDirectories(p);
        Files.deleteIfExists(p.resolve("summary.json"));
        return p;
    }

    /**
     * {@code run --input tcp://...}: one live stream (servers merged) through the chain until it
     * ends or Ctrl-C; then the result files and summary.json, as for a file. On Ctrl-C the stream
     * is stopped and everything received is still processed and written before the JVM exits.
     */
    private int runLive(String address, FilterRegistry registry, String chainText, io.aerkit.camera.CameraCalibration calib, PrintWriter o)
            throws Exception {
        io.aerkit.io.dvnet.LiveOptions lo = live.options();
        UsageException.check(() -> io.aerkit.io.dvnet.DvAddress.parseList(address));
        ReadOptions ro = formatOptions.apply(new ReadOptions(packetEvents, packetUs));
        if (packetUs > 0) throw new CommandLine.ParameterException(spec.commandLine(), "--packet-us does not apply to a live stream (it is read packet by packet)");
        Replay.Extras extras = new Replay.Extras(renderAt, renderWindowUs, 3, !noPlots);
        java.util.concurrent.atomic.AtomicReference<io.aerkit.io.dvnet.DvStreamReader> reader = new java.util.concurrent.atomic.AtomicReference<>();
        java.util.concurrent.CountDownLatch done = new java.util.concurrent.CountDownLatch(1);
        Thread hook = new Thread(() -> {
            io.aerkit.io.dvnet.DvStreamReader r = reader.get();
            if (r != null) r.stop();
            try {
                done.await(60, java.util.concurrent.TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "aerkit-live-stop");
        // the results are written while the JVM may be shutting down (Ctrl-C): ImageIO's file cache
        // registers a shutdown hook of its own per stream, which then fails, so plots use memory
        javax.imageio.ImageIO.setUseCache(false);
        Runtime.getRuntime().addShutdownHook(hook);
        Path dir = mkdirs(out);
        Map<String, Object> s;
        try {
            s = Replay.run(address, null, opts -> {
                io.aerkit.io.dvnet.DvStreamReader r = new io.aerkit.io.dvnet.DvStreamReader(address, opts, lo);
                reader.set(r);
                if (!quiet) {
                    spec.commandLine().getErr().println("aerkit run: reading " + address + " (" + r.geometry().width() + "x" + r.geometry().height()
                            + "); Ctrl-C ends the stream and writes the results");
                    spec.commandLine().getErr().flush();
                }
                return r;
            }, buildChain(registry, chainText), dir, ro, extras, Map.of(), n -> { }, calib, live.hooks(spec.commandLine().getErr()));
        } catch (Replay.Failure e) {
            Map<String, Object> f = new java.util.LinkedHashMap<>();
            f.put("input", address);
            f.put("status", "failed");
            f.put("error", e.getMessage());
            f.put("events_before_error", e.eventsBefore);
            Files.writeString(dir.resolve("summary.json"), io.aerkit.io.Json.write(f) + "\n");
            throw e;
        } finally {
            done.countDown();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // shutting down (Ctrl-C): the hook is running
            }
        }
        printSummary(s, o);
        if ("truncated".equals(s.get("status")) && strict) {
            spec.commandLine().getErr().println("aerkit run: " + address + " ended inside a packet (--strict)");
            return 1;
        }
        return 0;
    }

    /**
     * The chain from --chain-file (then --set) when given, else from --chain and --set. A bad
     * --chain or --set is bad usage (exit 2); a bad chain file is a bad file (exit 1).
     */
    private FilterChain buildChain(FilterRegistry registry, String chainText) {
        if (chainText == null) return UsageException.check(() -> registry.chain(chain, settings));
        FilterChain fc = ChainFile.parse(chainText, chainFile.toString(), registry);
        for (String s : settings) UsageException.check(() -> FilterRegistry.applySetting(fc, s));
        return fc;
    }

    static void listFilters(FilterRegistry registry, PrintWriter o) {
        for (FilterRegistry.Entry e : registry.entries()) {
            o.printf(Locale.ROOT, "%-14s %s%n", e.name(), e.description());
            for (Parameter p : e.create().parameters().list()) {
                o.printf(Locale.ROOT, "    %-18s %-8s default %-10s range %-16s %-4s %s%n", p.name(), p.type().name().toLowerCase(Locale.ROOT),
                        p.defaultAsString(), p.rangeAsString(), p.unit(),
                        p.description() + (p.structural() ? " (takes effect at reset)" : ""));
            }
        }
        for (String p : registry.problems()) o.println("problem: " + p);
    }

    @SuppressWarnings("unchecked")
    static void printSummary(Map<String, Object> s, PrintWriter o) {
        o.printf(Locale.ROOT, "%s (%s, %sx%s): %,d events in %.3f s (%.2f M events/s)%n", s.get("input"), s.get("format"),
                s.get("width"), s.get("height"), (Long) s.get("events"), (Double) s.get("wall_seconds"),
                (Double) s.get("events_per_second") / 1e6);
        for (Object f : (List<Object>) s.get("filters")) {
            Map<String, Object> m = (Map<String, Object>) f;
            o.printf(Locale.ROOT, "  %-14s in %,12d  out %,12d  %8.2f M events/s%n", m.get("label"), (Long) m.get("events_in"),
                    (Long) m.get("events_out"), (Double) m.get("events_per_second") / 1e6);
        }
        Map<String, Object> outs = (Map<String, Object>) s.get("outputs");
        o.println("  wrote summary.json" + (outs.isEmpty() ? "" : ", " + String.join(", ", outs.keySet())));
        if (s.get("truncation") instanceof Map<?, ?> t) {
            o.printf(Locale.ROOT, "  %s; the results cover the %,d events before it%n", Replay.truncationText(t), (Long) t.get("events_read"));
        }
        if (s.get("live") instanceof Map<?, ?> live) {
            if (live.get("latency_arrival_to_output") instanceof Map<?, ?> l && l.get("median_ms") != null) {
                o.printf(Locale.ROOT, "  live: %s batches, latency from arrival to the chain's output median %s ms, p99 %s ms%n",
                        l.get("batches"), l.get("median_ms"), l.get("p99_ms"));
            }
            if (live.get("stream_out") instanceof List<?> servers) {
                for (Object x : servers) {
                    Map<String, Object> m = (Map<String, Object>) x;
                    o.printf(Locale.ROOT, "  served %s on %s: %s packets, %d clients%n", m.get("stream"), m.get("address"), m.get("packets"),
                            ((List<?>) m.get("clients")).size());
                }
            }
        }
        if (s.get("note") != null) o.println("  note: " + s.get("note"));
    }

    /**
     * The bundled recording comes with its ground truth: when its replay wrote segments, score them
     * as {@code aerkit eval lines} would, so the first run shows what the library does.
     */
    private void scoreBundled(PrintWriter o) {
        Path truth = defaultRecording().resolveSibling("default.truth.json");
        Path segments = out.resolve("segments.csv");
        if (!Files.isRegularFile(truth) || !Files.isRegularFile(segments)) return;
        o.println("scored against the bundled ground truth (aerkit eval lines --truth " + truth + " --segments " + segments + " --from-us 20000):");
        CommandLine eval = new CommandLine(new EvalLinesCommand());
        eval.setOut(o);
        eval.setErr(spec.commandLine().getErr());
        eval.execute("--truth", truth.toString(), "--segments", segments.toString(), "--from-us", "20000");
    }

    /** test-data/default.aedat4 under the aerkit home (set by the launcher), else the working directory. */
    static Path defaultRecording() {
        String home = System.getProperty("aerkit.home");
        Path base = home != null ? Path.of(home) : Path.of(".");
        for (String n : new String[]{"default.aedat4", "default.csv"}) {
            Path p = base.resolve("test-data").resolve(n);
            if (Files.exists(p)) return p;
        }
        return base.resolve("test-data").resolve("default.aedat4");
    }
}
