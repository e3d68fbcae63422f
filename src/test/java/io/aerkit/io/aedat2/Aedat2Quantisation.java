package io.aerkit.io.aedat2;

import io.aerkit.event.ImuPacket;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * What AEDAT 2.0 keeps of an IMU sample (docs/formats.md, "AEDAT 1.0 and 2.0", the writer): each
 * channel is one int16 at jAER's scale, so a value comes back rounded to the channel's step and
 * clamped to its range:
 * <pre>
 *   channel        step              range
 *   ax             1/8192 g          [-32767/8192, 32768/8192] g  (negated: -3.99988 .. 4 g)
 *   ay, az         1/8192 g          [-32768/8192, 32767/8192] g  (-4 .. 3.99988 g)
 *   gx, gz         1/65.5 °/s        [-32767/65.5, 32768/65.5] °/s (negated: -500.25 .. 500.27)
 *   gy             1/65.5 °/s        [-32768/65.5, 32767/65.5] °/s (-500.27 .. 500.25)
 *   temperature    1/340 °C          35 + [-32768/340, 32767/340] °C (-61.38 .. 131.37)
 * </pre>
 * {@link #assertKept} asserts exactly that bound: |read − clamp(written)| ≤ step/2 (plus the float
 * rounding of the reader's division, a few ulps).
 */
public final class Aedat2Quantisation {
    private Aedat2Quantisation() { }

    /** Step per LSB of ax, ay, az, gx, gy, gz, temperature. */
    static final double[] LSB = {8192, 8192, 8192, 65.5, 65.5, 65.5, 340};
    /** True where jAER negates the channel. */
    static final boolean[] NEGATED = {true, false, false, true, false, true, false};
    static final String[] NAMES = {"ax", "ay", "az", "gx", "gy", "gz", "temperature"};

    /** Lowest value channel {@code c} can hold. */
    public static double low(int c) {
        double off = c == 6 ? ImuAssembler.TEMP_OFFSET_C : 0;
        return (NEGATED[c] ? -Short.MAX_VALUE : Short.MIN_VALUE) / LSB[c] + off;
    }

    /** Highest value channel {@code c} can hold. */
    public static double high(int c) {
        double off = c == 6 ? ImuAssembler.TEMP_OFFSET_C : 0;
        return (NEGATED[c] ? -Short.MIN_VALUE : Short.MAX_VALUE) / LSB[c] + off;
    }

    private static float value(ImuPacket p, int c, int i) {
        switch (c) {
            case 0: return p.ax(i);
            case 1: return p.ay(i);
            case 2: return p.az(i);
            case 3: return p.gx(i);
            case 4: return p.gy(i);
            case 5: return p.gz(i);
            default: return p.temperature(i);
        }
    }

    /** Same samples at the same times, each channel within half a step of its clamped value. */
    public static void assertKept(ImuPacket written, ImuPacket read) {
        assertEquals(written.size(), read.size(), "IMU samples");
        for (int i = 0; i < written.size(); i++) {
            assertEquals(written.t(i), read.t(i), "time of IMU sample " + i);
            for (int c = 0; c < 7; c++) {
                double w = value(written, c, i);
                double clamped = Math.max(low(c), Math.min(high(c), w));
                double r = value(read, c, i);
                double bound = 0.5 / LSB[c] + 4 * Math.ulp((float) Math.abs(clamped));
                assertTrue(Math.abs(r - clamped) <= bound, "IMU sample " + i + " at " + written.t(i) + " µs, " + NAMES[c]
                        + ": wrote " + w + ", read " + r + ", more than half a step (" + 0.5 / LSB[c] + ") from " + clamped);
            }
        }
    }
}
