package io.aerkit.io;

import io.aerkit.event.SensorGeometry;

/**
 * What a writer needs: the sensor and, for AEDAT 4.0, the compression (NONE, LZ4, LZ4_HIGH, ZSTD,
 * ZSTD_HIGH).
 */
public record WriteOptions(SensorGeometry geometry, String compression) {
    public WriteOptions {
        if (geometry == null) throw new IllegalArgumentException("a writer needs the sensor geometry");
        if (compression == null) compression = "LZ4";
    }

    public static WriteOptions of(SensorGeometry g) { return new WriteOptions(g, "LZ4"); }
}
