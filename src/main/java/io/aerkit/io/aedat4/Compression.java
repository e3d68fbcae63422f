package io.aerkit.io.aedat4;

import java.util.Locale;

/**
 * AEDAT 4.0 packet compression, with the codes the IOHeader stores. Levels chosen for the writer:
 * LZ4 fast (lz4 default), LZ4_HIGH = LZ4 HC level 9, ZSTD level 3 (zstd default), ZSTD_HIGH level 19.
 */
public enum Compression {
    NONE(0), LZ4(1), LZ4_HIGH(2), ZSTD(3), ZSTD_HIGH(4);

    private final int code;

    Compression(int code) { this.code = code; }

    /** The value of the IOHeader's compression field. */
    public int code() { return code; }

    /** The compression with the IOHeader code {@code code}, or null when there is none. */
    public static Compression ofCode(int code) {
        for (Compression c : values()) if (c.code == code) return c;
        return null;
    }

    /** Parses NONE, LZ4, LZ4_HIGH, ZSTD, ZSTD_HIGH (case-insensitive; '-' accepted for '_'). */
    public static Compression parse(String name) {
        String n = name.trim().toUpperCase(Locale.ROOT).replace('-', '_');
        for (Compression c : values()) if (c.name().equals(n)) return c;
        throw new IllegalArgumentException("unknown compression '" + name + "' (use NONE, LZ4, LZ4_HIGH, ZSTD or ZSTD_HIGH)");
    }

    boolean isLz4() { return this == LZ4 || this == LZ4_HIGH; }

    boolean isZstd() { return this == ZSTD || this == ZSTD_HIGH; }
}
