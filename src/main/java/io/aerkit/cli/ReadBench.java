package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code aerkit bench read FILE}: decode throughput of a reader, whole file from open to end,
 * median (and best) of the measured runs after warm-up runs, at least {@code --warmup} of them and for at
 * least {@code --warmup-seconds} (the OS file cache is warm after the first).
 */
@Command(name = "read", mixinStandardHelpOptions = true, description = "Events per second of reading a recording (any format).")
final class ReadBench implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "Recording.")
    Path file;

    @Option(names = "--warmup", defaultValue = "3", description = "Warm-up runs, at least (default: ${DEFAULT-VALUE}).")
    int warmup;

    /**
     * Warm-up by time as well as by count: the JIT compiles a reader's paths over its first several
     * reads of a file, and a 10 M-event file, read in about 50 ms, was still at 130–220 M events/s
     * on its fourth and fifth reads and at 230–300 from about the eighth on (docs/performance-history.md, "Warm-up by time").
     */
    @Option(names = "--warmup-seconds", defaultValue = "2", description = "Warm up for at least this long too (default: ${DEFAULT-VALUE} s).")
    double warmupSeconds;

    @Option(names = "--runs", defaultValue = "5", description = "Measured runs (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--batch-events", defaultValue = "65536", description = "Events per batch (default: ${DEFAULT-VALUE}).")
    int batchEvents;

    @Option(names = "--json", description = "Print one JSON object: file, events, seconds, mev_per_s (the median run).")
    boolean json;

    @Option(names = "--best", description = "With --json, also best_mev_per_s, the fastest run (shared/docs/formats.md measured its reference readers as the best of 3).")
    boolean best;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        if (runs < 1 || warmup < 0 || !(warmupSeconds >= 0)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--runs must be >= 1, --warmup and --warmup-seconds >= 0");
        }
        double[] secs = new double[runs];
        long events = 0;
        Batch b = new Batch();
        int warmed = 0;
        long warmStart = System.nanoTime();
        while (warmed < warmup || (System.nanoTime() - warmStart) / 1e9 < warmupSeconds) {
            events = readAll(b);
            warmed++;
        }
        for (int rep = 0; rep < runs; rep++) {
            long t0 = System.nanoTime();
            events = readAll(b);
            secs[rep] = (System.nanoTime() - t0) / 1e9;
        }
        double med = BenchCommand.median(secs);
        double fastest = Arrays.stream(secs).min().getAsDouble();
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("file", file.toString());
        r.put("events", events);
        r.put("seconds", med);
        r.put("mev_per_s", events / med / 1e6);
        // the fastest run as well: shared/docs/formats.md measured its reference readers as the best of 3
        if (!json || best) r.put("best_mev_per_s", events / fastest / 1e6);
        if (!json) {
            r.put("runs", runs);
            r.put("warmup_runs", warmed);
        }
        BenchCommand.report(spec.commandLine().getOut(), json, r, "read " + file);
        return 0;
    }

    /** Reads the whole file once; returns the events read. */
    private long readAll(Batch b) throws Exception {
        long n = 0;
        try (RecordingReader r = Formats.open(file, formatOptions.apply(ReadOptions.byCount(batchEvents)))) {
            while (r.read(b)) n += b.events().size();
        }
        return n;
    }
}
