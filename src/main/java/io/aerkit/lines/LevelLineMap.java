package io.aerkit.lines;

import java.util.Arrays;

/**
 * The level-line pixel map: for every pixel with buffered events, the number of its events in the
 * buffer, the time of its latest event, its level-line orientation as a doubled-angle unit vector
 * (cos 2ω, sin 2ω) and the support region it belongs to. Members of one support are chained in a
 * doubly linked list through {@link #next}/{@link #prev}, so a support can visit its pixels
 * without a per-support collection.
 *
 * <p>Orientations are stored doubled because a line's orientation is defined modulo 180°: the
 * angle difference test |ω₁ − ω₂| ≤ ρ (mod 180°) becomes the dot product
 * cos 2ω₁·cos 2ω₂ + sin 2ω₁·sin 2ω₂ ≥ cos 2ρ, with no trigonometry per event.
 *
 * <p>Flat arrays indexed {@code y * width + x}. Not thread-safe.
 */
public final class LevelLineMap {
    /** Label of a pixel in no support. */
    public static final int NONE = -1;

    final int width;
    final int height;
    /**
     * Per pixel, packed so that one read answers the clustering test: bit 0 the polarity of the
     * latest event (1 ON), bit 1 "has an angle", bits 2.. the number of its events in the buffer.
     */
    final int[] state;
    /** Time of the pixel's latest event, µs. */
    final long[] timeUs;
    /**
     * Per pixel, 4 floats (one 16-byte group, so one cache line holds all of a pixel's):
     * cos 2ω, sin 2ω of the level line, the pixel's weight in its region's moments, unused.
     */
    final float[] orient;
    /** Support index (into the support pool) or {@link #NONE}. */
    final int[] label;
    final int[] next;
    final int[] prev;

    static final int POLARITY = 1;
    static final int HAS_ANGLE = 2;
    static final int COUNT_ONE = 4;

    public LevelLineMap(int width, int height) {
        this.width = width;
        this.height = height;
        int n = width * height;
        state = new int[n];
        timeUs = new long[n];
        orient = new float[4 * n];
        label = new int[n];
        next = new int[n];
        prev = new int[n];
        clear();
    }

    public void clear() {
        Arrays.fill(state, 0);
        Arrays.fill(label, NONE);
        Arrays.fill(next, NONE);
        Arrays.fill(prev, NONE);
    }

    public int width() { return width; }
    public int height() { return height; }
    public int count(int pixel) { return state[pixel] >>> 2; }
    public long timeUs(int pixel) { return timeUs[pixel]; }
    public int label(int pixel) { return label[pixel]; }
    public boolean hasAngle(int pixel) { return (state[pixel] & HAS_ANGLE) != 0; }

    /** Polarity of the pixel's latest event. */
    public boolean on(int pixel) { return (state[pixel] & POLARITY) != 0; }

    /** Level-line orientation of a pixel in degrees, in [0, 180), or NaN without one. */
    public double angleDeg(int pixel) {
        if (!hasAngle(pixel)) return Double.NaN;
        double a = Math.toDegrees(0.5 * Math.atan2(orient[4 * pixel + 1], orient[4 * pixel]));
        return a < 0 ? a + 180 : a;
    }

    /**
     * Sets a pixel's level-line orientation from the time gradient (gx, gy): the level line is
     * perpendicular to the gradient, so its doubled angle is the gradient's plus 180°.
     *
     * @return false (and the pixel without angle) when the gradient is zero
     */
    boolean setAngleFromGradient(int pixel, double gx, double gy) {
        double r2 = gx * gx + gy * gy;
        if (!(r2 > 0)) {
            state[pixel] &= ~HAS_ANGLE;
            return false;
        }
        double inv = 1 / r2;
        orient[4 * pixel] = (float) ((gy * gy - gx * gx) * inv);
        orient[4 * pixel + 1] = (float) (-2 * gx * gy * inv);
        state[pixel] |= HAS_ANGLE;
        return true;
    }
}
