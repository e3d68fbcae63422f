package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.io.FormatProvider;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code aerkit convert IN OUT [--format F] [--compression C]}: any readable recording to any
 * writable format, streamed batch by batch (constant memory).
 */
@Command(name = "convert", mixinStandardHelpOptions = true, description = "Convert a recording to another format.")
final class ConvertCommand implements Callable<Integer> {
    static final List<String> COMPRESSIONS = List.of("NONE", "LZ4", "LZ4_HIGH", "ZSTD", "ZSTD_HIGH");

    @Parameters(index = "0", paramLabel = "IN", description = "Input recording (format detected from its content).")
    Path in;

    @Parameters(index = "1", paramLabel = "OUT", description = "Output file.")
    Path out;

    @Option(names = "--format", paramLabel = "F", description = "Output format (AEDAT4.0, AEDAT2.0, ECD, ...; default: from OUT's extension).")
    String format;

    @Option(names = "--compression", paramLabel = "C", description = "AEDAT 4.0 compression: NONE, LZ4, LZ4_HIGH, ZSTD, ZSTD_HIGH (default: LZ4).")
    String compression;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        String c = compression == null ? "LZ4" : compression.toUpperCase(Locale.ROOT);
        if (!COMPRESSIONS.contains(c)) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--compression must be one of " + String.join(", ", COMPRESSIONS) + ", got '" + compression + "'");
        }
        FormatProvider target;
        try {
            target = format != null ? Formats.byName(format) : Formats.forOutput(out);
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(spec.commandLine(), e.getMessage());
        }
        if (!target.canWrite()) {
            java.util.List<String> writable = new java.util.ArrayList<>();
            for (FormatProvider f : Formats.providers()) if (f.canWrite()) writable.add(f.name());
            throw new CommandLine.ParameterException(spec.commandLine(), "aerkit cannot write " + target.name() + " (it writes " + String.join(", ", writable) + ")");
        }
        if (compression != null && !target.name().equals("AEDAT4.0")) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--compression applies to AEDAT4.0 output only, not " + target.name());
        }
        if (Files.exists(out) && Files.exists(in) && Files.isSameFile(in, out)) {
            throw new IllegalArgumentException(out + ": the output would overwrite the input");
        }
        long events = 0;
        long frames = 0;
        long imu = 0;
        long triggers = 0;
        String source;
        String dropped;
        RecordingWriter writer;
        try (RecordingReader r = Formats.open(in, formatOptions.apply(ReadOptions.byCount(1 << 16)));
             RecordingWriter w = target.openWriter(out, new WriteOptions(r.geometry(), c, formatOptions.map()))) {
            source = r.format();
            writer = w;
            Batch b = new Batch();
            while (r.read(b)) {
                w.write(b);
                events += b.events().size();
                frames += b.frames().size();
                imu += b.imu().size();
                triggers += b.triggers().size();
            }
            dropped = (r.dropped().asMap().isEmpty() ? "" : "; the reader dropped " + r.dropped())
                    + (r.adjusted().asMap().isEmpty() ? "" : "; the reader adjusted " + r.adjusted());
        }
        // what the output format cannot hold (e.g. triggers in an ECD folder) is reported, not lost quietly
        String skipped = (writer.skipped().asMap().isEmpty() ? "" : "; " + target.name() + " cannot hold " + writer.skipped())
                + (writer.adjusted().asMap().isEmpty() ? "" : "; " + target.name() + " changed to fit " + writer.adjusted());
        PrintWriter o = spec.commandLine().getOut();
        o.printf(Locale.ROOT, "%s (%s) -> %s (%s%s): %,d events, %,d frames, %,d IMU samples, %,d triggers%s%s%n",
                in, source, out, target.name(), target.name().equals("AEDAT4.0") ? ", " + c : "",
                events, frames, imu, triggers, dropped, skipped);
        return 0;
    }
}
