package io.aerkit.surface;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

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
    /** Time returned for cells that never fired (far in the past, no overflow in differences). */
    public static final long NEVER = Long.MIN_VALUE / 4;

    /**
     * Cells hold int µs relative to {@link #epochUs} (half the memory of longs, so a 3×3 window
     * touches fewer cache lines; exact, as a range of ±2³⁰ µs ≈ ±18 min around the epoch is
     * kept by moving the epoch when an event falls outside it). A cell that never fired, or
     * whose time fell out of the range on such a move (18 minutes older than the event, far
     * beyond any maxAgeUs), holds this.
     */
    public static final int NEVER_REL = Integer.MIN_VALUE;
    /** Cells hold times in (−RANGE, RANGE) around the epoch; an event outside moves it ({@link #update}). */
    public static final long RANGE = 1L << 30;

    /** Derivative taps for |dx| = 0, 1, 2 of the 5×5 Sobel kernel: [-1 -2 0 2 1]. */
    private static final int[] DERIV5 = {0, 2, 1};
    /** Smoothing taps for |dy| = 0, 1, 2 of the 5×5 Sobel kernel: [1 4 6 4 1]. */
    private static final int[] SMOOTH5 = {6, 4, 1};

    /** Border cells around the sensor (NEVER), so a 5×5 window needs no clipping. */
    public static final int PAD = 2;

    private final int width;
    private final int height;
    // read through cells(), stride() and epochUs() by per-event loops that stamp and take the 3×3
    // Sobel with these in locals (io.aerkit.lines.ElisedFusedLoop)
    /** Cells per row, the border included. */
    private final int stride;
    /**
     * Both surfaces in one array, interleaved: pixel (x, y)'s OFF time at 2·((y + PAD)·stride +
     * x + PAD), its ON time at the next int ({@link #index}). One array instead of two spares the
     * per-event loop a register and the choice between them.
     */
    private final int[] us;
    private long epochUs;
    /** The last gradient as Σ w·dt and Σ w·dx per axis (the divisions are left to who needs them). */
    private long sumX, normX, sumY, normY;

    public TimestampSurface(int width, int height) {
        this.width = width;
        this.height = height;
        stride = width + 2 * PAD;
        us = new int[2 * stride * (height + 2 * PAD)];
        clear();
    }

    public int width() { return width; }
    public int height() { return height; }

    public void clear() {
        Arrays.fill(us, NEVER_REL);
        epochUs = 0;
    }

    /**
     * Writes the stamps and the epoch (the last gradient's sums are not state: every reader of
     * them takes a gradient first).
     */
    public void saveState(StateWriter out) {
        out.i32(width).i32(height).i64(epochUs).ints(us);
    }

    /** Reads what {@link #saveState} wrote; an IllegalStateException when it was another sensor's. */
    public void restoreState(StateReader in) {
        int w = in.i32(), h = in.i32();
        if (w != width || h != height)
            throw new IllegalStateException("timestamp surface state of a " + w + "×" + h + " sensor, this one is " + width + "×" + height);
        epochUs = in.i64();
        in.ints(us);
    }

    /** Stamps an event's time into its polarity's surface. */
    public void update(int x, int y, boolean on, long tUs) {
        long rel = tUs - epochUs;
        if (rel >= RANGE || rel <= -RANGE) {
            rebase(tUs);
            rel = 0;
        }
        us[index(x, y, on)] = (int) rel;
    }

    /**
     * The cells, both polarities interleaved ({@link #index}), in µs relative to {@link #epochUs()}
     * ({@link #NEVER_REL}: never fired), for a per-event loop that stamps and reads them in locals.
     * Such a loop stamps a time t directly only while |t − epochUs()| is below {@link #RANGE}, and
     * otherwise through {@link #update} (which moves the epoch), reading {@link #epochUs()} again.
     */
    public int[] cells() { return us; }

    /** Cells per row of {@link #cells()}, the border included. */
    public int stride() { return stride; }

    /** The time the cells are relative to, µs. */
    public long epochUs() { return epochUs; }

    /** The index of pixel (x, y)'s cell of polarity {@code on} in {@link #cells()}. */
    public int index(int x, int y, boolean on) {
        return index(stride, x, y, on);
    }

    /** {@link #index} for a surface of {@code stride} cells per row (for loops that keep it in a local). */
    public static int index(int stride, int x, int y, boolean on) {
        return 2 * ((y + PAD) * stride + x + PAD) + (on ? 1 : 0);
    }

    /** Moves the epoch to {@code tUs}, re-expressing every cell (O(pixels), once per 18 min of event time at most). */
    private void rebase(long tUs) {
        long shift = tUs - epochUs;
        shift(us, shift);
        epochUs = tUs;
    }

    private static void shift(int[] s, long shift) {
        for (int i = 0; i < s.length; i++) {
            if (s[i] == NEVER_REL) continue;
            long v = s[i] - shift;
            s[i] = v <= -RANGE || v >= RANGE ? NEVER_REL : (int) v;
        }
    }

    /** Latest time at a pixel of one polarity ({@link #NEVER} when it never fired). */
    public long time(int x, int y, boolean on) {
        int v = us[index(x, y, on)];
        return v == NEVER_REL ? NEVER : epochUs + v;
    }

    /**
     * Computes the gradient of the {@code on} surface at (x, y), taking the centre as {@code tUs}
     * and ignoring neighbours older than {@code maxAgeUs} (or newer than {@code tUs}).
     *
     * @param kernel 3 or 5
     * @return the number of neighbour taps used (0: no gradient; {@link #gx()}, {@link #gy()} are 0)
     */
    public int gradient(int x, int y, boolean on, long tUs, long maxAgeUs, int kernel) {
        int[] s = us;
        int c = index(x, y, on);
        // in epoch-relative time, widened to long: no overflow whatever maxAgeUs
        tUs -= epochUs;
        if (kernel != 5) return gradient3(s, c, tUs, maxAgeUs);
        long sumX = 0, normX = 0, sumY = 0, normY = 0;
        int used = 0;
        for (int dy = -2; dy <= 2; dy++) {
            int ady = dy < 0 ? -dy : dy;
            int row = c + 2 * dy * stride;
            for (int dx = -2; dx <= 2; dx++) {
                if ((dx | dy) == 0) continue;
                long tn = s[row + 2 * dx];
                // by the tap's age tUs − tn (tn < tUs − maxAgeUs could overflow)
                if (tn > tUs || tUs - tn > maxAgeUs) continue;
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
     * -1 (all ones) when the tap's age tUs − t is in [0, maxAge], else 0, and d the masked time
     * difference; wx = dx·(2 − |dy|), wy = dy·(2 − |dx|), so the corners weigh 1 on both axes and
     * the sides 2 on one: the norms are the used corners plus twice the used sides of each axis.
     * io.aerkit.lines.ElisedFusedLoop repeats these sums in its own loop, in an equivalent form with fewer
     * live values (the tap's age masked, the two norms packed in one long; for speed;
     * ElisedPathsTest and ElisedEpochTest tie the two to the last bit): a change here belongs
     * there too.
     */
    private int gradient3(int[] s, int c, long tUs, long maxAge) {
        // in two halves, each small enough for the JIT to inline into the per-event path (one
        // method was too large, and the call spilled every live register of that path)
        corners3(s, c, tUs, maxAge);
        return sides3(s, c, tUs, maxAge);
    }

    /**
     * The corner taps of the 3×3 window (weight ±1 on both axes), summed into fields as they are
     * read, so few values are alive at once (the per-event path around it is short of registers).
     */
    private void corners3(int[] s, int c, long tUs, long maxAge) {
        int st = 2 * stride;
        long t, m, d, gx, gy, mc;
        t = s[c - st - 2]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); d = (t - tUs) & m; gx = -d; gy = -d; mc = m;
        t = s[c - st + 2]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); d = (t - tUs) & m; gx += d; gy -= d; mc += m;
        t = s[c + st - 2]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); d = (t - tUs) & m; gx -= d; gy += d; mc += m;
        t = s[c + st + 2]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); d = (t - tUs) & m; gx += d; gy += d; mc += m;
        cornerX = gx;
        cornerY = gy;
        cornerMask = mc;
    }

    /** The side taps (weight ±2 on one axis), added to the corners' sums ({@link #finish}). */
    private int sides3(int[] s, int c, long tUs, long maxAge) {
        int st = 2 * stride;
        long t, m, d, mx, my;
        long gx = cornerX, gy = cornerY;
        t = s[c - 2]; mx = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); gx -= 2 * ((t - tUs) & mx);
        t = s[c + 2]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); gx += 2 * ((t - tUs) & m); mx += m;
        t = s[c - st]; my = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); gy -= 2 * ((t - tUs) & my);
        t = s[c + st]; m = ~(((maxAge - (tUs - t)) | (tUs - t)) >> 63); gy += 2 * ((t - tUs) & m); my += m;
        // the masks are 0 or -1, so their sums are minus the counts of used taps
        long mc = cornerMask;
        return finish(gx, -mc - 2 * mx, gy, -mc - 2 * my, (int) -(mc + mx + my));
    }

    /** Partial results of {@link #corners3} for {@link #sides3}. */
    private long cornerX, cornerY, cornerMask;

    private int finish(long sumX, long normX, long sumY, long normY, int used) {
        this.sumX = sumX;
        this.normX = normX;
        this.sumY = sumY;
        this.normY = normY;
        return (sumX | sumY) == 0 ? 0 : used;
    }

    /** x component of the last gradient, µs/px. */
    public double gx() { return normX > 0 ? (double) sumX / normX : 0; }

    /** y component of the last gradient, µs/px. */
    public double gy() { return normY > 0 ? (double) sumY / normY : 0; }

    /**
     * The last gradient times {@link #gradientScale()}: the same direction without a division
     * (the per-event path needs the direction and the length, and divides once for both).
     */
    public long scaledGx() { return sumX * (normY > 0 ? normY : 1); }

    public long scaledGy() { return sumY * (normX > 0 ? normX : 1); }

    /** The last gradient's x norm (Σ w·dx over the taps used; 0: no tap along x was used). */
    public long gradientNormX() { return normX; }

    /** The last gradient's y norm (0: no tap along y was used). */
    public long gradientNormY() { return normY; }

    /** gx() = scaledGx() / gradientScale(), and likewise for y; at least 1. */
    public long gradientScale() { return (normX > 0 ? normX : 1) * (normY > 0 ? normY : 1); }
}
