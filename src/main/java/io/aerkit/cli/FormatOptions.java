package io.aerkit.cli;

import io.aerkit.io.ReadOptions;
import picocli.CommandLine.Option;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The {@code -O/--format-option key=value} option shared by the commands that open recordings:
 * per-format choices such as {@code aedat2.flipX=false} (docs/formats.md lists the keys).
 */
final class FormatOptions {
    @Option(names = {"-O", "--format-option"}, paramLabel = "KEY=VALUE",
            description = "A reader/writer option, e.g. aedat2.flipY=false, aedat3.size=346x260, aedat2.chip=DAVIS346 (repeatable; see docs/formats.md).")
    List<String> values = new ArrayList<>();

    Map<String, String> map() {
        Map<String, String> m = new TreeMap<>();
        for (String v : values) {
            int eq = v.indexOf('=');
            if (eq <= 0) throw new io.aerkit.io.FormatOptionException("--format-option '" + v + "' is not of the form key=value");
            String key = v.substring(0, eq).trim();
            java.util.Set<String> known = new java.util.TreeSet<>();
            for (io.aerkit.io.FormatProvider f : io.aerkit.io.Formats.providers()) known.addAll(f.optionKeys());
            if (!known.contains(key)) {
                throw new io.aerkit.io.FormatOptionException("--format-option: no format knows '" + key + "' (known: " + String.join(", ", known) + ")");
            }
            m.put(key, v.substring(eq + 1).trim());
        }
        return m;
    }

    ReadOptions apply(ReadOptions o) { return values.isEmpty() ? o : o.withFormatOptions(map()); }
}
