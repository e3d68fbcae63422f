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
 * (3×3 or 5×5 around the pixel; the surfaces carry a border of never-fired cells, so sensor
 * borders need no special case). Units: µs per pixel; the gradient points the way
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

    /** Border cells around the sensor (NEVER), so a 5×5 window needs no clipping. */
    private static final int PAD = 2;

    private final int width;
    private final int height;
    private final int stride;
    private final long[] onUs;
    private final long[] offUs;
    private double gx;
    private double gy;

    public TimestampSurface(int width, int height) {
        this.width = width;
        this.height = height;
        stride = width + 2 * PAD;
        onUs = new long[stride * (height + 2 * PAD)];
        offUs = new long[stride * (height + 2 * PAD)];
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
        (on ? onUs : offUs)[(y + PAD) * stride + x + PAD] = tUs;
    }

    /** Latest time at a pixel of one polarity ({@link #NEVER} when it never fired). */
    public long time(int x, int y, boolean on) {
        return (on ? onUs : offUs)[(y + PAD) * stride + x + PAD];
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
        int c = (y + PAD) * stride + x + PAD;
        long oldest = tUs - maxAgeUs;
        if (kernel != 5) return gradient3(s, c, tUs, oldest);
        long sumX = 0, normX = 0, sumY = 0, normY = 0;
        int used = 0;
        for (int dy = -2; dy <= 2; dy++) {
            int ady = dy < 0 ? -dy : dy;
            int row = c + dy * stride;
            for (int dx = -2; dx <= 2; dx++) {
                if ((dx | dy) == 0) continue;
                long tn = s[row + dx];
                if (tn < oldest || tn > tUs) continue;
                long dt = tn - tUs;
                int adx = dx < 0 ? -dx : dx;
                // 5×5 Sobel: derivative tap with the sign of dx times the smoothing tap; w·dx = 2·smoothing
                int wx = Integer.signum(dx) * DERIV5[adx] * SMOOTH5[ady];
                int wy = Integer.signum(dy) * DERIV5[ady] * SMOOTH5[adx];
                normX += (long) wx * dx;
                normY += (long) wy * dy;
                sumX += wx * dt;
                sumY += wy * dt;
                used++;
            }
        }
        return finish(sumX, normX, sumY, normY, used);
    }

    /**
     * The 3×3 Sobel, unrolled and branch-free (whether a neighbour is recent enough is data, not
     * control flow: mispredicted branches cost more than the arithmetic here). For each tap, m is
     * all ones when oldest ≤ t ≤ tUs, else 0; wx = dx·(2 − |dy|), wy = dy·(2 − |dx|).
     */
    private int gradient3(long[] s, int c, long tUs, long oldest) {
        int st = stride;
        long t, d, m;
        long sumX = 0, normX = 0, sumY = 0, normY = 0, used = 0;
        t = s[c - st - 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX -= d; sumY -= d; normX += m & 1; normY += m & 1; used += m & 1;
        t = s[c - st]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumY -= 2 * d; normY += m & 2; used += m & 1;
        t = s[c - st + 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX += d; sumY -= d; normX += m & 1; normY += m & 1; used += m & 1;
        t = s[c - 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX -= 2 * d; normX += m & 2; used += m & 1;
        t = s[c + 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX += 2 * d; normX += m & 2; used += m & 1;
        t = s[c + st - 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX -= d; sumY += d; normX += m & 1; normY += m & 1; used += m & 1;
        t = s[c + st]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumY += 2 * d; normY += m & 2; used += m & 1;
        t = s[c + st + 1]; m = ~(((t - oldest) | (tUs - t)) >> 63); d = (t - tUs) & m;
        sumX += d; sumY += d; normX += m & 1; normY += m & 1; used += m & 1;
        return finish(sumX, normX, sumY, normY, (int) used);
    }

    private int finish(long sumX, long normX, long sumY, long normY, int used) {
        gx = normX > 0 ? (double) sumX / normX : 0;
        gy = normY > 0 ? (double) sumY / normY : 0;
        return gx == 0 && gy == 0 ? 0 : used;
    }

    /** x component of the last gradient, µs/px. */
    public double gx() { return gx; }

    /** y component of the last gradient, µs/px. */
    public double gy() { return gy; }
}
