package io.aerkit.io;

import io.aerkit.event.SensorGeometry;

import java.util.Map;

/**
 * What a writer needs: the sensor, for AEDAT 4.0 the compression (NONE, LZ4, LZ4_HIGH, ZSTD,
 * ZSTD_HIGH), and per-format choices keyed {@code format.name} as in {@link ReadOptions}
 * (for example {@code aedat2.chip=DAVIS346}).
 */
public record WriteOptions(SensorGeometry geometry, String compression, Map<String, String> formatOptions) {
    public WriteOptions {
        if (geometry == null) throw new IllegalArgumentException("a writer needs the sensor geometry");
        if (compression == null) compression = "LZ4";
        formatOptions = formatOptions == null ? Map.of() : Map.copyOf(formatOptions);
    }

    public WriteOptions(SensorGeometry geometry, String compression) { this(geometry, compression, Map.of()); }

    public static WriteOptions of(SensorGeometry g) { return new WriteOptions(g, "LZ4"); }

    public String formatOption(String key, String def) { return formatOptions.getOrDefault(key, def); }
}
