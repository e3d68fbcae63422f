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
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code aerkit bench read FILE}: decode throughput of a reader, whole file from open to end,
 * median of the measured runs after warm-up runs (the OS file cache is warm after the first).
 */
@Command(name = "read", mixinStandardHelpOptions = true, description = "Events per second of reading a recording (any format).")
final class ReadBench implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "Recording.")
    Path file;

    @Option(names = "--warmup", defaultValue = "3", description = "Warm-up runs (default: ${DEFAULT-VALUE}).")
    int warmup;

    @Option(names = "--runs", defaultValue = "5", description = "Measured runs (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--batch-events", defaultValue = "65536", description = "Events per batch (default: ${DEFAULT-VALUE}).")
    int batchEvents;

    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        if (runs < 1 || warmup < 0) throw new CommandLine.ParameterException(spec.commandLine(), "--runs must be >= 1 and --warmup >= 0");
        double[] secs = new double[runs];
        long events = 0;
        Batch b = new Batch();
        for (int rep = -warmup; rep < runs; rep++) {
            long n = 0;
            long t0 = System.nanoTime();
            try (RecordingReader r = Formats.open(file, formatOptions.apply(ReadOptions.byCount(batchEvents)))) {
                while (r.read(b)) n += b.events().size();
            }
            double s = (System.nanoTime() - t0) / 1e9;
            if (rep >= 0) secs[rep] = s;
            events = n;
        }
        double med = BenchCommand.median(secs);
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("file", file.toString());
        r.put("events", events);
        r.put("seconds", med);
        r.put("mev_per_s", events / med / 1e6);
        if (!json) r.put("runs", runs);
        BenchCommand.report(spec.commandLine().getOut(), json, r, "read " + file);
        return 0;
    }
}
