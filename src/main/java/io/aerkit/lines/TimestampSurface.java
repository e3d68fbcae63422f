package io.aerkit.lines;

import java.util.Arrays;

/**
 * Per-polarity surfaces of the latest event time at each pixel, and the Sobel gradient of a
 * surface at a pixel, from which the level-line angle follows.
 *
 * <p>The gradient is a weighted sum of time differences to the centre pixel, taken only over the
 * neighbours that fired within {@code maxAgeUs}; each axis is normalised by the taps actually used
 * ({@code Σ w·dx} over the used taps), so a linear time ramp gives its exact slope in µs/px even
 * when only the half of the window behind a moving edge has fired. The window is symmetric
 * (3×3 or 5×5 around the pixel, borders clipped). Units: µs per pixel; the gradient points the way
 * the edge moves, its inverse length is the edge's normal speed.
 *
 * <p>Not thread-safe. No allocation after construction.
 */
public final class TimestampSurface {
    /** Time stored in cells that never fired (far in the past, no overflow in differences). */
    public static final long NEVER = Long.MIN_VALUE / 4;

    /** Derivative taps for |dx| = 0, 1, 2 of the 5×5 Sobel kernel: [-1 -2 0 2 1]. */
    private static final int[] DERIV5 = {0, 2, 1};
    /** Smoothing taps for |dy| = 0, 1, 2 of the 5×5 Sobel kernel: [1 4 6 4 1]. */
    private static final int[] SMOOTH5 = {6, 4, 1};

    private final int width;
    private final int height;
    private final long[] onUs;
    private final long[] offUs;
    private double gx;
    private double gy;

    public TimestampSurface(int width, int height) {
        this.width = width;
        this.height = height;
        onUs = new long[width * height];
        offUs = new long[width * height];
        clear();
    }

    public int width() { return width; }
    public int height() { return height; }

    public void clear() {
        Arrays.fill(onUs, NEVER);
        Arrays.fill(offUs, NEVER);
    }

    /** Stamps an event's time into its polarity's surface. */
    public void update(int x, int y, boolean on, long tUs) {
        (on ? onUs : offUs)[y * width + x] = tUs;
    }

    /** Latest time at a pixel of one polarity ({@link #NEVER} when it never fired). */
    public long time(int x, int y, boolean on) {
        return (on ? onUs : offUs)[y * width + x];
    }

    /**
     * Computes the gradient of the {@code on} surface at (x, y), taking the centre as {@code tUs}
     * and ignoring neighbours older than {@code maxAgeUs} (or newer than {@code tUs}).
     *
     * @param kernel 3 or 5
     * @return the number of neighbour taps used (0: no gradient; {@link #gx()}, {@link #gy()} are 0)
     */
    public int gradient(int x, int y, boolean on, long tUs, long maxAgeUs, int kernel) {
        long[] s = on ? onUs : offUs;
        int r = kernel == 5 ? 2 : 1;
        int x0 = Math.max(0, x - r);
        int x1 = Math.min(width - 1, x + r);
        int y0 = Math.max(0, y - r);
        int y1 = Math.min(height - 1, y + r);
        long oldest = tUs - maxAgeUs;
        long sumX = 0, normX = 0, sumY = 0, normY = 0;
        int used = 0;
        for (int yy = y0; yy <= y1; yy++) {
            int dy = yy - y;
            int ady = dy < 0 ? -dy : dy;
            int row = yy * width;
            for (int xx = x0; xx <= x1; xx++) {
                int dx = xx - x;
                if ((dx | dy) == 0) continue;
                long tn = s[row + xx];
                if (tn < oldest || tn > tUs) continue;
                long dt = tn - tUs;
                int adx = dx < 0 ? -dx : dx;
                int wx, wy;
                if (r == 1) {
                    wx = dx * (2 - ady);
                    wy = dy * (2 - adx);
                    // normalisers: Σ wx·dx and Σ wy·dy over the used taps
                    normX += (long) wx * dx;
                    normY += (long) wy * dy;
                } else {
                    // 5×5: derivative tap d(|dx|) with sign of dx (d·dx is 2 for every non-zero dx)
                    wx = Integer.signum(dx) * DERIV5[adx] * SMOOTH5[ady];
                    wy = Integer.signum(dy) * DERIV5[ady] * SMOOTH5[adx];
                    normX += (long) wx * dx;
                    normY += (long) wy * dy;
                }
                sumX += wx * dt;
                sumY += wy * dt;
                used++;
            }
        }
        gx = normX > 0 ? (double) sumX / normX : 0;
        gy = normY > 0 ? (double) sumY / normY : 0;
        if (gx == 0 && gy == 0) used = 0;
        return used;
    }

    /** x component of the last gradient, µs/px. */
    public double gx() { return gx; }

    /** y component of the last gradient, µs/px. */
    public double gy() { return gy; }
}
