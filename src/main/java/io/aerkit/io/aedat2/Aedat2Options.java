package io.aerkit.io.aedat2;

import java.util.Locale;
import java.util.Map;

/**
 * How AEDAT 1.0/2.0 addresses map to aerkit's pixel coordinates (top-left origin, x right, y down)
 * and polarity. Sources disagree (jAER, the iniVation AEDAT 1.0 page, AedatTools, tonic), so every
 * choice is a flag; {@link #DEFAULT} reproduces jAER's display turned to a top-left origin.
 *
 * @param chip       layout to decode with instead of the header's {@code # AEChip:} line
 *                   ({@code DVS128}, {@code DAVIS240}, {@code DAVIS346}), or null to follow the header
 * @param flipX      x = W−1−rawX (jAER: true for DVS128 and DAVIS)
 * @param flipY      y = H−1−rawY (jAER's origin is lower-left: true gives top-left)
 * @param swapXY     exchange x and y after flipping (tonic's {@code read_dvs_128} convention)
 * @param onBitValue the raw polarity bit value that means ON (DVS128 bit 0, DAVIS bit 11), or −1 for
 *                   jAER's choice per layout (DVS128: 0 is ON; DAVIS: 1 is ON)
 */
public record Aedat2Options(String chip, boolean flipX, boolean flipY, boolean swapXY, int onBitValue) {
    /** jAER's convention turned to top-left origin. */
    public static final Aedat2Options DEFAULT = new Aedat2Options(null, true, true, false, -1);
    /** Raw address fields, unflipped (x = rawX, y = rawY); polarity as jAER. For checking raw values. */
    public static final Aedat2Options RAW = new Aedat2Options(null, false, false, false, -1);

    public Aedat2Options {
        if (onBitValue < -1 || onBitValue > 1) throw new IllegalArgumentException("onBitValue must be -1, 0 or 1, got " + onBitValue);
        if (chip != null) {
            try {
                JaerChip.byName(chip);
            } catch (IllegalArgumentException e) {
                throw new io.aerkit.io.FormatOptionException("aedat2.chip: " + e.getMessage());
            }
        }
    }

    public Aedat2Options withChip(String c) { return new Aedat2Options(c, flipX, flipY, swapXY, onBitValue); }

    /** The raw bit value meaning ON for a layout. */
    int onValue(JaerChip c) {
        if (onBitValue >= 0) return onBitValue;
        return c == JaerChip.DVS128 ? 0 : 1;
    }

    /**
     * Options from format options {@code aedat2.chip}, {@code aedat2.flipX}, {@code aedat2.flipY},
     * {@code aedat2.swapXY}, {@code aedat2.onBit} (see {@link io.aerkit.io.ReadOptions}); absent
     * ones keep {@link #DEFAULT}'s value. Bad values are refused naming the key.
     */
    public static Aedat2Options from(Map<String, String> o) {
        String chip = o.get("aedat2.chip");
        boolean fx = bool(o, "aedat2.flipX", DEFAULT.flipX);
        boolean fy = bool(o, "aedat2.flipY", DEFAULT.flipY);
        boolean sw = bool(o, "aedat2.swapXY", DEFAULT.swapXY);
        String on = o.get("aedat2.onBit");
        int onv;
        try {
            onv = on == null ? -1 : Integer.parseInt(on.trim());
        } catch (NumberFormatException e) {
            throw new io.aerkit.io.FormatOptionException("aedat2.onBit must be 0 or 1, got '" + on + "'");
        }
        return new Aedat2Options(chip == null || chip.isBlank() ? null : chip, fx, fy, sw, onv);
    }

    private static boolean bool(Map<String, String> o, String key, boolean def) {
        String v = o.get(key);
        if (v == null) return def;
        return switch (v.trim().toLowerCase(Locale.ROOT)) {
            case "true", "1", "yes" -> true;
            case "false", "0", "no" -> false;
            default -> throw new io.aerkit.io.FormatOptionException(key + " must be true or false, got '" + v + "'");
        };
    }
}
