package io.aerkit.io.aedat2;

import java.util.Locale;

/**
 * The jAER address layouts aerkit decodes, chosen from the header's {@code # AEChip:} class name.
 * DVS128 (also Tmpdiff128): special bit 15, y bits 8–14, x bits 1–7, polarity bit 0. DAVIS: bit 31
 * APS/IMU, y bits 22–30, x bits 12–21, polarity bit 11, special bit 10.
 */
public enum JaerChip {
    DVS128(128, 128, "ch.unizh.ini.jaer.chip.retina.DVS128"),
    DAVIS240(240, 180, "eu.seebetter.ini.chips.davis.DAVIS240C"),
    DAVIS346(346, 260, "eu.seebetter.ini.chips.davis.Davis346B");

    public final int width;
    public final int height;
    /** The AEChip class the writer puts in the header. */
    public final String jaerClass;

    JaerChip(int w, int h, String cls) {
        width = w;
        height = h;
        jaerClass = cls;
    }

    /** True for the DAVIS 32-bit layout. */
    public boolean davis() { return this != DVS128; }

    /** The layout for an AEChip class name, or null when aerkit has no decoder for it. */
    public static JaerChip fromAeChip(String className) {
        String s = className.toUpperCase(Locale.ROOT);
        if (s.contains("DVS128") || s.contains("TMPDIFF128")) return DVS128;
        if (s.contains("DAVIS240")) return DAVIS240;
        if (s.contains("DAVIS346")) return DAVIS346;
        return null;
    }

    /** The layout called {@code name} (an enum name or an AEChip class); throws when unknown. */
    public static JaerChip byName(String name) {
        for (JaerChip c : values()) if (c.name().equalsIgnoreCase(name)) return c;
        JaerChip c = fromAeChip(name);
        if (c == null) throw new IllegalArgumentException("unknown jAER chip '" + name + "' (known: DVS128, DAVIS240, DAVIS346)");
        return c;
    }

    /** The layout a writer uses for a sensor size: DVS128 for 128×128, DAVIS otherwise. */
    public static JaerChip forSize(int w, int h) {
        if (w == 128 && h == 128) return DVS128;
        if (w == 240 && h == 180) return DAVIS240;
        return DAVIS346;
    }
}
