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
import java.nio.file.NoSuchFileException;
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
    static final String DEFAULT_CHAIN = "ba,refractory";

    @Option(names = {"-i", "--input"}, description = "Recording to replay (default: the bundled test-data/default recording).")
    Path input;

    @Option(names = {"-c", "--chain"}, description = "Comma-separated filter names (default: ${DEFAULT-VALUE}).", defaultValue = DEFAULT_CHAIN)
    String chain;

    @Option(names = "--chain-file", description = "Chain file (filters, enabled flags, parameters; see docs/viewer.md); --set applies after it.")
    Path chainFile;

    @Option(names = {"-o", "--out"}, description = "Output folder (default: ${DEFAULT-VALUE}).", defaultValue = "out")
    Path out;

    @Option(names = "--set", description = "Set a parameter: filter.param=value (repeatable).")
    List<String> settings = new ArrayList<>();

    @Option(names = "--packet-events", description = "Events per packet (default: ${DEFAULT-VALUE}).", defaultValue = "65536")
    int packetEvents;

    @Option(names = "--packet-us", description = "Cut packets by time instead, µs (0: by count only).", defaultValue = "0")
    long packetUs;

    @Option(names = "--list-filters", description = "List the filters found on the class path, with their parameters, and exit.")
    boolean listFilters;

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
        Path in = input != null ? input : defaultRecording();
        if (!Files.exists(in)) throw new NoSuchFileException(in.toString());
        FilterChain fc;
        if (chainFile != null) {
            if (spec.commandLine().getParseResult().hasMatchedOption("--chain")) {
                throw new CommandLine.ParameterException(spec.commandLine(), "give --chain or --chain-file, not both");
            }
            fc = ChainFile.read(chainFile, registry);
            for (String s : settings) FilterRegistry.applySetting(fc, s);
        } else {
            fc = registry.chain(chain, settings);
        }
        ReadOptions ro = new ReadOptions(packetEvents, packetUs);
        Map<String, Object> s = Replay.run(in, fc, out, ro);
        printSummary(s, o);
        return 0;
    }

    static void listFilters(FilterRegistry registry, PrintWriter o) {
        for (FilterRegistry.Entry e : registry.entries()) {
            o.printf(Locale.ROOT, "%-14s %s%n", e.name(), e.description());
            for (Parameter p : e.create().parameters().list()) {
                o.printf(Locale.ROOT, "    %-18s %-8s default %-10s range %-16s %-4s %s%n", p.name(), p.type().name().toLowerCase(Locale.ROOT),
                        p.defaultAsString(), p.rangeAsString(), p.unit(), p.description());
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
