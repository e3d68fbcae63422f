package io.aerkit.segment;

import java.util.Arrays;
import java.util.List;

/**
 * Contrast maximisation of the image of warped events (IWE; Gallego et al. 2018) for one parametric
 * motion model. Events are warped to the window's middle time and splatted with a Gaussian of
 * standard deviation σ (the segmenter's 0.65 px; taps out to 2σ, tapered to 0 half a pixel beyond); the contrast is the sum of squares of that
 * image, and its gradient with respect to the model parameters is analytic: the derivative of each
 * event's Gaussian weights with respect to its warped position, against 2·IWE, times the warp's
 * derivative. Unlike a bilinear splat, the Gaussian splat makes the contrast smooth in the
 * parameters (no kinks where events cross pixel borders), so the gradient is exact everywhere.
 *
 * <p>The weights of an event are separable, g(X − x)·g(Y − y); each axis's 2R + 1 taps (R = ⌈2σ⌉) about the nearest pixel
 * and their derivatives come from tables precomputed for 256 sub-pixel offsets.
 *
 * <p>Model parameters ({@link #flow}): {@code vx, vy} (px/s) and, for the similarity model,
 * {@code w} (rotation, rad/s) and {@code s} (scale rate, 1/s) about the sensor's centre. Only the
 * region the warped events touch is summed and cleared. Not thread-safe (reused work arrays).
 */
final class ContrastMaximizer {
    private final int w;
    private final int h;
    private final double cx;
    private final double cy;
    /**
     * The IWE's margin beyond the sensor on each side (px): an object leaving or entering the
     * sensor has events whose warped positions lie just outside it, and without the margin they
     * would count for nothing under the object's own model (their values 0) while a wrong model
     * that keeps them inside would be preferred.
     */
    static final int PAD = 16;
    /** The IWE's width and height (the sensor's plus the margins). */
    private final int iw;
    private final int ih;
    private final float[] img;
    private float[] wx = new float[0];
    private float[] wy = new float[0];
    private int x0;
    private int x1;
    private int y0;
    private int y1;
    private double sigma;
    private int radius;
    private int taps;
    private double inv2s2;
    private double invS2;
    /** Sub-pixel offsets of the tables (1/256 px). */
    private static final int BINS = 256;
    /** Gaussian taps and their derivatives with respect to the position, a row of {@code taps} per sub-pixel offset. */
    private float[] table;
    private float[] dtable;
    private final float[] gx = new float[32];
    private final float[] gy = new float[32];
    private final float[] dgx = new float[32];
    private final float[] dgy = new float[32];

    ContrastMaximizer(int width, int height) {
        w = width;
        h = height;
        cx = (width - 1) / 2.0;
        cy = (height - 1) / 2.0;
        iw = width + 2 * PAD;
        ih = height + 2 * PAD;
        img = new float[iw * ih];
        setSigma(1.0);
    }

    /** Sets the splat's standard deviation (px; 0.3 to 4). */
    void setSigma(double s) {
        double v = Math.max(0.3, Math.min(4, s));
        if (v == sigma) return;
        sigma = v;
        // taps out to 2σ, the Gaussian tapered to 0 (with its slope) half a pixel beyond the last
        // tap, so the weights stay smooth as an event crosses a pixel border: 5 × 5 taps at σ 1
        // where a 3σ cut needed 7 × 7
        radius = (int) Math.ceil(2 * v);
        taps = 2 * radius + 1;
        double reach = radius + 0.5;
        double invR2 = 1 / (reach * reach);
        inv2s2 = 1 / (2 * v * v);
        invS2 = 1 / (v * v);
        // the taps of every sub-pixel offset (BINS of them, each at its bin's centre), computed
        // once: four exponentials per event would cost as much as the splat itself
        table = new float[BINS * taps];
        dtable = new float[BINS * taps];
        for (int b = 0; b < BINS; b++) {
            double f = (b + 0.5) / BINS - 0.5;   // p − its nearest pixel
            for (int t = 0; t < taps; t++) {
                double u = t - radius - f;   // tap position − p
                double q = Math.max(0, 1 - u * u * invR2);
                double g = Math.exp(-u * u * inv2s2);
                // weight g·q², and its derivative with respect to p (u = tap − p)
                table[b * taps + t] = (float) (g * q * q);
                dtable[b * taps + t] = (float) (g * u * (invS2 * q * q + 4 * invR2 * q));
            }
        }
    }

    double sigma() { return sigma; }

    int width() { return w; }

    int height() { return h; }

    /** Flow of {@code m} at (x, y), px/s, into {@code out[0..1]}. */
    void flow(double[] m, double x, double y, double[] out) {
        double rx = x - cx;
        double ry = y - cy;
        out[0] = m[0] - m[2] * ry + m[3] * rx;
        out[1] = m[1] + m[2] * rx + m[3] * ry;
    }

    /**
     * Warps the events {@code idx[0..count)} (null: {@code 0..count)}) with model {@code m} to the
     * reference time and splats them into the IWE, returning its sum of squares; the IWE stays in
     * {@link #img} over the box {@link #x0}.. until {@link #clear}. {@code dt} is each event's time
     * from the reference, seconds.
     */
    private double image(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count) {
        ensure(count);
        warp(m, ex, ey, dt, idx, count);
        splat(count);
        return sumSquares();
    }

    /** The contrast of model m over the events idx[0..count) (null: the first count). */
    double contrast(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count) {
        double f = image(m, ex, ey, dt, idx, count);
        clear();
        return f;
    }

    private void ensure(int count) {
        if (wx.length < count) {
            wx = new float[Math.max(count, wx.length * 3 / 2)];
            wy = new float[wx.length];
        }
    }

    private void warp(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count) {
        double vx = m[0];
        double vy = m[1];
        double om = m[2];
        double sc = m[3];
        for (int k = 0; k < count; k++) {
            int e = idx == null ? k : idx[k];
            double rx = ex[e] - cx;
            double ry = ey[e] - cy;
            double t = dt[e];
            wx[k] = (float) (PAD + ex[e] - t * (vx - om * ry + sc * rx));
            wy[k] = (float) (PAD + ey[e] - t * (vy + om * rx + sc * ry));
        }
    }

    /** True when a warped position (image coordinates) is splatted: its centre on the sensor or its margins. */
    private boolean onSensor(float px, float py) {
        return px >= 0 && py >= 0 && px <= iw - 1 && py <= ih - 1;
    }

    /**
     * The 1-D Gaussian taps of position p (first tap at round(p) − R) into g and, when d is not null,
     * their derivatives with respect to p into d: rows of the tables for p's sub-pixel offset.
     */
    private void weights(double p, int base, float[] g, float[] d) {
        int bin = (int) ((p - base - radius + 0.5) * BINS);
        if (bin < 0) bin = 0;
        if (bin >= BINS) bin = BINS - 1;
        System.arraycopy(table, bin * taps, g, 0, taps);
        if (d != null) System.arraycopy(dtable, bin * taps, d, 0, taps);
    }

    /** The last {@link #place}: the first tap's pixel and the taps [ta, tb) × [sa, sb) inside the IWE. */
    private int bx, by, ta, tb, sa, sb;

    /**
     * Places the taps of the warped position (px, py): its weights into {@link #gx}, {@link #gy}
     * (and their derivatives into {@link #dgx}, {@link #dgy} when {@code derivatives}), the first
     * tap's pixel into {@link #bx}, {@link #by} and the range of taps inside the IWE.
     */
    private void place(float px, float py, boolean derivatives) {
        bx = (int) (px + 0.5f) - radius;
        by = (int) (py + 0.5f) - radius;
        weights(px, bx, gx, derivatives ? dgx : null);
        weights(py, by, gy, derivatives ? dgy : null);
        ta = Math.max(0, -bx);
        tb = Math.min(taps, iw - bx);
        sa = Math.max(0, -by);
        sb = Math.min(taps, ih - by);
    }

    /** Splats the warped positions; sets the bounding box. */
    private void splat(int count) {
        int bx0 = iw;
        int bx1 = -1;
        int by0 = ih;
        int by1 = -1;
        float[] ax = gx;
        float[] ay = gy;
        for (int k = 0; k < count; k++) {
            float px = wx[k];
            float py = wy[k];
            if (!onSensor(px, py)) continue;
            place(px, py, false);
            int bx = this.bx, by = this.by, ta = this.ta, tb = this.tb, sa = this.sa, sb = this.sb;
            for (int s = sa; s < sb; s++) {
                int r = (by + s) * iw + bx;
                float q = ay[s];
                for (int t = ta; t < tb; t++) img[r + t] += q * ax[t];
            }
            if (bx + ta < bx0) bx0 = bx + ta;
            if (bx + tb - 1 > bx1) bx1 = bx + tb - 1;
            if (by + sa < by0) by0 = by + sa;
            if (by + sb - 1 > by1) by1 = by + sb - 1;
        }
        if (bx1 < 0) {
            x0 = 0; x1 = -1; y0 = 0; y1 = -1;
            return;
        }
        x0 = bx0;
        x1 = bx1;
        y0 = by0;
        y1 = by1;
    }

    private void clear() {
        for (int y = y0; y <= y1; y++) Arrays.fill(img, y * iw + x0, y * iw + x1 + 1, 0f);
    }

    private double sumSquares() {
        double s = 0;
        for (int y = y0; y <= y1; y++) {
            int r = y * iw;
            for (int x = x0; x <= x1; x++) {
                double v = img[r + x];
                s += v * v;
            }
        }
        return s;
    }

    /**
     * Data fidelity of every event {@code 0..n)} under model {@code m}: the IWE of all n events
     * warped by m, read at each event's warped position through its own Gaussian weights, less the
     * event's own contribution (leave one out: an isolated event, such as noise, scores 0 under
     * every model), into {@code out} (0 for events warped beyond the margins). The same events make
     * every model's IWE, so the values of different models are in the same units (events per
     * pixel) and are compared as they are.
     */
    void values(double[] m, float[] ex, float[] ey, float[] dt, int n, float[] out) {
        values(m, ex, ey, dt, n, out, null, n);
    }

    /**
     * As {@link #values(double[], float[], float[], float[], int, float[])}, the IWE made of all n
     * events, but read only at the events {@code sel[0..count)} (null: all n); the others' entries
     * of {@code out} are left as they were.
     */
    void values(double[] m, float[] ex, float[] ey, float[] dt, int n, float[] out, int[] sel, int count) {
        ensure(n);
        warp(m, ex, ey, dt, null, n);
        splat(n);
        for (int j = 0; j < count; j++) {
            int e = sel == null ? j : sel[j];
            out[e] = valueAt(e);
        }
        clear();
    }

    /** The IWE in {@link #img} read at event e's warped position, less its own splat. */
    private float valueAt(int e) {
        float px = wx[e];
        float py = wy[e];
        if (!onSensor(px, py)) return 0;
        place(px, py, false);
        int bx = this.bx, by = this.by, ta = this.ta, tb = this.tb, sa = this.sa, sb = this.sb;
        double sum = 0;
        double selfX = 0;
        double selfY = 0;
        for (int t = ta; t < tb; t++) selfX += gx[t] * gx[t];
        for (int s = sa; s < sb; s++) {
            int r = (by + s) * iw + bx;
            double row = 0;
            for (int t = ta; t < tb; t++) row += img[r + t] * gx[t];
            sum += row * gy[s];
            selfY += gy[s] * gy[s];
        }
        return (float) Math.max(0, sum - selfX * selfY);
    }

    /**
     * Fits {@code m} in place by gradient ascent of the contrast over the events {@code idx}; the
     * parameters with {@code free[k]} false stay fixed. The steps are in displacement units (px
     * over the window's half length {@code halfS}): Barzilai–Borwein steps from the last two
     * gradients, a trial that does not raise the contrast is halved (at most six times), and the
     * fit ends when a step moves the events by less than 0.02 px. Returns the contrast reached.
     */
    double fit(double[] m, boolean[] free, float[] ex, float[] ey, float[] dt, int[] idx, int count, double halfS,
               int maxIter) {
        double[] sens = sensitivities(halfS);
        double[] g = new double[4];
        double[] gPrev = new double[4];
        double[] u = new double[4];       // parameters in displacement units
        double[] uPrev = new double[4];
        double[] trial = new double[4];
        double f = gradient(m, ex, ey, dt, idx, count, g);
        if (f <= 0) return f;
        // first step: 0.5 px along the gradient
        double alpha = -1;
        for (int it = 0; it < maxIter; it++) {
            // gradient in displacement units: dF/du = dF/dm / sens
            double norm = 0;
            for (int k = 0; k < 4; k++) {
                u[k] = m[k] * sens[k];
                if (free[k]) norm += (g[k] / sens[k]) * (g[k] / sens[k]);
            }
            norm = Math.sqrt(norm);
            if (norm == 0) break;
            double a = alpha > 0 ? alpha : 0.5 / norm;
            // never more than 2 px in one step
            a = Math.min(a, 2 / norm);
            boolean accepted = false;
            for (int tries = 0; tries < 7; tries++) {
                for (int k = 0; k < 4; k++) trial[k] = free[k] ? (u[k] + a * g[k] / sens[k]) / sens[k] : m[k];
                double ft = contrast(trial, ex, ey, dt, idx, count);
                if (ft > f) { accepted = true; break; }
                a *= 0.5;
            }
            if (!accepted) break;
            System.arraycopy(g, 0, gPrev, 0, 4);
            System.arraycopy(u, 0, uPrev, 0, 4);
            System.arraycopy(trial, 0, m, 0, 4);
            f = gradient(m, ex, ey, dt, idx, count, g);
            // Barzilai–Borwein (ascent): a = sᵀs / −sᵀy, s = Δu, y = Δ(dF/du)
            double ss = 0;
            double sy = 0;
            for (int k = 0; k < 4; k++) {
                if (!free[k]) continue;
                double s = m[k] * sens[k] - uPrev[k];
                double y = g[k] / sens[k] - gPrev[k] / sens[k];
                ss += s * s;
                sy += s * y;
            }
            if (Math.sqrt(ss) < 0.02) break;
            alpha = sy < 0 ? ss / -sy : -1;
        }
        return f;
    }

    /**
     * A coarse search for a starting model of the events {@code idx[0..count)}: each of
     * {@code candidates}, and translations from rest on a grid (steps of 2 px out to
     * ±{@code reachPx} over the half window {@code halfS}, then the 1 px steps around the best),
     * scored by the contrast of a histogram of 2 × 2-pixel bins (one add per event: cheap enough
     * for a hundred trials, where the Gaussian splat is not). Returns a copy of the best.
     */
    double[] coarseSearch(List<double[]> candidates, float[] ex, float[] ey, float[] dt, int[] idx, int count,
                          double halfS, double reachPx, double gainMargin) {
        int bw = (iw + 1) / 2;
        int bh = (ih + 1) / 2;
        if (bins.length < bw * bh) bins = new int[bw * bh];
        if (touched.length < count) touched = new int[count];
        double[] best = null;
        long bestF = -1;
        for (double[] c : candidates) {
            long f = binnedContrast(c, ex, ey, dt, idx, count, bw);
            if (f > bestF) { bestF = f; best = c; }
        }
        double[] zero = new double[4];
        ensure(count);
        warp(zero, ex, ey, dt, idx, count);
        int reach = (int) Math.round(reachPx / 2);
        int bx = 0;
        int by = 0;
        long gridF = -1;
        for (int iy = -reach; iy <= reach; iy++) {
            for (int ix = -reach; ix <= reach; ix++) {
                long f = shiftedContrast(2 * ix / halfS, 2 * iy / halfS, dt, idx, count, bw);
                if (f > gridF) { gridF = f; bx = 2 * ix; by = 2 * iy; }
            }
        }
        int cx0 = bx;
        int cy0 = by;
        for (int iy = -1; iy <= 1; iy++) {
            for (int ix = -1; ix <= 1; ix++) {
                if (ix == 0 && iy == 0) continue;
                long f = shiftedContrast((cx0 + ix) / halfS, (cy0 + iy) / halfS, dt, idx, count, bw);
                if (f > gridF) { gridF = f; bx = cx0 + ix; by = cy0 + iy; }
            }
        }
        // a pool model is kept unless the grid sharpens the histogram by more than gainMargin: a
        // new model must earn its fit (on unstructured events, noise, no displacement does)
        if (best != null && gridF <= bestF * (1 + gainMargin)) return best.clone();
        return new double[]{bx / halfS, by / halfS, 0, 0};
    }

    private long binnedContrast(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count, int bw) {
        ensure(count);
        warp(m, ex, ey, dt, idx, count);
        return shiftedContrast(0, 0, dt, idx, count, bw);
    }

    /** Binned contrast of the warped positions moved on by (−t·ddx, −t·ddy). */
    private long shiftedContrast(double ddx, double ddy, float[] dt, int[] idx, int count, int bw) {
        long f = 0;
        int nt = 0;
        for (int k = 0; k < count; k++) {
            double t = dt[idx == null ? k : idx[k]];
            double px = wx[k] - t * ddx;
            double py = wy[k] - t * ddy;
            if (!(px >= 0 && py >= 0 && px < iw && py < ih)) continue;
            int b = ((int) py >> 1) * bw + ((int) px >> 1);
            int v = bins[b]++;
            f += 2L * v + 1;
            touched[nt++] = b;
        }
        for (int q = 0; q < nt; q++) bins[touched[q]] = 0;
        return f;
    }

    private int[] touched = new int[0];
    private int[] bins = new int[0];

    /** Displacement (px) over {@code halfS} seconds per unit of each parameter (at a typical radius for w and s). */
    double[] sensitivities(double halfS) {
        double r = 0.5 * Math.hypot(cx, cy);
        double t = Math.max(halfS, 1e-6);
        return new double[]{t, t, t * r, t * r};
    }

    /** Contrast and its analytic gradient (into g) at m. */
    double gradient(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count, double[] g) {
        double f = image(m, ex, ey, dt, idx, count);
        Arrays.fill(g, 0);
        for (int k = 0; k < count; k++) {
            float px = wx[k];
            float py = wy[k];
            if (!onSensor(px, py)) continue;
            place(px, py, true);
            int bx = this.bx, by = this.by, ta = this.ta, tb = this.tb, sa = this.sa, sb = this.sb;
            // dF/dpx = Σ 2 I(X, Y) g'(X − px) g(Y − py), and likewise for py
            double sx = 0;
            double sy = 0;
            for (int s = sa; s < sb; s++) {
                int r = (by + s) * iw + bx;
                double rowG = 0;
                double rowD = 0;
                for (int t = ta; t < tb; t++) {
                    double v = img[r + t];
                    rowG += v * gx[t];
                    rowD += v * dgx[t];
                }
                sx += rowD * gy[s];
                sy += rowG * dgy[s];
            }
            int e = idx == null ? k : idx[k];
            double t = dt[e];
            double rx = ex[e] - cx;
            double ry = ey[e] - cy;
            // x' = x - t (vx - w ry + s rx), y' = y - t (vy + w rx + s ry)
            g[0] += -t * sx;
            g[1] += -t * sy;
            g[2] += -t * (-ry * sx + rx * sy);
            g[3] += -t * (rx * sx + ry * sy);
        }
        for (int k = 0; k < 4; k++) g[k] *= 2;
        clear();
        return f;
    }
}
