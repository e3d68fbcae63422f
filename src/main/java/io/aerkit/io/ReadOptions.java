package io.aerkit.io;

import java.util.Map;
import java.util.TreeMap;

/**
 * How a reader cuts the stream into batches: at most {@code maxEvents} events per batch, and when
 * {@code sliceUs > 0} batches that cover at most that much time (cut at multiples of sliceUs from
 * the first timestamp). Readers may return smaller batches.
 *
 * <p>{@code formatOptions} carry per-format choices, keyed {@code format.name} (for example
 * {@code aedat2.flipX=false}, {@code aedat3.size=346x260}, {@code aedat4.lanes=2}); each format
 * documents its keys in docs/formats.md, and the CLI passes them with {@code --format-option}.
 */
public record ReadOptions(int maxEvents, long sliceUs, Map<String, String> formatOptions) {
    public static final ReadOptions DEFAULT = new ReadOptions(1 << 16, 0);

    public ReadOptions {
        if (maxEvents <= 0) throw new IllegalArgumentException("maxEvents must be > 0, got " + maxEvents);
        if (sliceUs < 0) throw new IllegalArgumentException("sliceUs must be >= 0, got " + sliceUs);
        formatOptions = formatOptions == null ? Map.of() : Map.copyOf(formatOptions);
    }

    public ReadOptions(int maxEvents, long sliceUs) { this(maxEvents, sliceUs, Map.of()); }

    public static ReadOptions byCount(int n) { return new ReadOptions(n, 0); }

    public static ReadOptions byTime(long us) { return new ReadOptions(1 << 20, us); }

    /** The same cutting with these format options added (later keys win). */
    public ReadOptions withFormatOptions(Map<String, String> more) {
        Map<String, String> m = new TreeMap<>(formatOptions);
        m.putAll(more);
        return new ReadOptions(maxEvents, sliceUs, m);
    }

    /** The value of a format option, or {@code def} when absent. */
    public String formatOption(String key, String def) { return formatOptions.getOrDefault(key, def); }
}
