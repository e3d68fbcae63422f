package io.aerkit.segment;

import java.util.Arrays;

/**
 * Contrast maximisation of the image of warped events (IWE; Gallego et al. 2018) for one parametric
 * motion model. Events are warped to the window's middle time, splatted bilinearly and blurred
 * with a 5-tap Gaussian (σ = 1 px, so the splat is close to a Gaussian of σ ≈ 1.1 px); the contrast
 * is the sum of squares of that image, and its gradient with respect to the model parameters is
 * analytic: the Gaussian is its own adjoint, so the gradient is the gradient of the bilinear
 * interpolation of {@code blur(IWE)} at each warped event times the warp's derivative.
 *
 * <p>Model parameters ({@link MotionModel}): {@code vx, vy} (px/s) and, for the similarity model,
 * {@code w} (rotation, rad/s) and {@code s} (scale rate, 1/s) about the sensor's centre. Only the
 * region the warped events touch is blurred and summed. Not thread-safe (reused work arrays).
 */
final class ContrastMaximizer {
    private double[] K = gaussian(1.0);

    /** The 5-tap Gaussian of standard deviation {@code sigma} px, normalised (σ 0: no blur). */
    static double[] gaussian(double sigma) {
        if (sigma <= 0) return new double[]{0, 0, 1, 0, 0};
        double[] k = new double[5];
        double s = 0;
        for (int i = 0; i < 5; i++) {
            k[i] = Math.exp(-0.5 * (i - 2) * (i - 2) / (sigma * sigma));
            s += k[i];
        }
        for (int i = 0; i < 5; i++) k[i] /= s;
        return k;
    }

    /** Sets the blur's standard deviation (px). */
    void setSigma(double sigma) { K = gaussian(sigma); }

    private final int w;
    private final int h;
    private final double cx;
    private final double cy;
    private final float[] img;
    private final float[] tmp;
    private final float[] blurred;
    private float[] wx = new float[0];
    private float[] wy = new float[0];
    private int x0;
    private int x1;
    private int y0;
    private int y1;

    ContrastMaximizer(int width, int height) {
        w = width;
        h = height;
        cx = (width - 1) / 2.0;
        cy = (height - 1) / 2.0;
        img = new float[width * height];
        tmp = new float[width * height];
        blurred = new float[width * height];
    }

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
     * Warps the events {@code idx[0..count)} with model {@code m} to the reference time and leaves
     * the blurred IWE in {@link #blurred} (over the bounding box {@link #x0}..), returning its sum
     * of squares. {@code dt} is each event's time from the reference, seconds.
     */
    double image(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count) {
        ensure(count);
        warp(m, ex, ey, dt, idx, count);
        splatAndBlur(count, null);
        return sumSquares();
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
            wx[k] = (float) (ex[e] - t * (vx - om * ry + sc * rx));
            wy[k] = (float) (ey[e] - t * (vy + om * rx + sc * ry));
        }
    }

    /** Splats the warped positions (weights {@code weight} or 1) and blurs; sets the bounding box. */
    private void splatAndBlur(int count, float[] weight) {
        int bx0 = w;
        int bx1 = -1;
        int by0 = h;
        int by1 = -1;
        for (int k = 0; k < count; k++) {
            float px = wx[k];
            float py = wy[k];
            if (!(px >= 0 && py >= 0 && px < w - 1 && py < h - 1)) continue;
            int ix = (int) px;
            int iy = (int) py;
            float fx = px - ix;
            float fy = py - iy;
            float a = weight == null ? 1f : weight[k];
            int i = iy * w + ix;
            img[i] += a * (1 - fx) * (1 - fy);
            img[i + 1] += a * fx * (1 - fy);
            img[i + w] += a * (1 - fx) * fy;
            img[i + w + 1] += a * fx * fy;
            if (ix < bx0) bx0 = ix;
            if (ix > bx1) bx1 = ix;
            if (iy < by0) by0 = iy;
            if (iy > by1) by1 = iy;
        }
        if (bx1 < 0) {
            x0 = 0; x1 = -1; y0 = 0; y1 = -1;
            return;
        }
        x0 = Math.max(0, bx0 - 2);
        x1 = Math.min(w - 1, bx1 + 3);
        y0 = Math.max(0, by0 - 2);
        y1 = Math.min(h - 1, by1 + 3);
        blur(img, blurred, true);
    }

    /** Separable 5-tap Gaussian of src (over the box) into dst; clears src's box when {@code clear}. */
    private void blur(float[] src, float[] dst, boolean clear) {
        float k0 = (float) K[0];
        float k1 = (float) K[1];
        float k2 = (float) K[2];
        for (int y = y0; y <= y1; y++) {
            int r = y * w;
            for (int x = x0; x <= x1; x++) {
                float s = k2 * src[r + x];
                if (x - 1 >= x0) s += k1 * src[r + x - 1];
                if (x + 1 <= x1) s += k1 * src[r + x + 1];
                if (x - 2 >= x0) s += k0 * src[r + x - 2];
                if (x + 2 <= x1) s += k0 * src[r + x + 2];
                tmp[r + x] = s;
            }
        }
        if (clear) for (int y = y0; y <= y1; y++) Arrays.fill(src, y * w + x0, y * w + x1 + 1, 0f);
        for (int y = y0; y <= y1; y++) {
            int r = y * w;
            for (int x = x0; x <= x1; x++) {
                float s = k2 * tmp[r + x];
                if (y - 1 >= y0) s += k1 * tmp[r - w + x];
                if (y + 1 <= y1) s += k1 * tmp[r + w + x];
                if (y - 2 >= y0) s += k0 * tmp[r - 2 * w + x];
                if (y + 2 <= y1) s += k0 * tmp[r + 2 * w + x];
                dst[r + x] = s;
            }
        }
    }

    private double sumSquares() {
        double s = 0;
        for (int y = y0; y <= y1; y++) {
            int r = y * w;
            for (int x = x0; x <= x1; x++) {
                double v = blurred[r + x];
                s += v * v;
            }
        }
        return s;
    }

    /** Bilinear value of the last blurred IWE at (x, y); 0 outside its box. */
    float sample(float x, float y) {
        if (!(x >= x0 && y >= y0 && x < x1 && y < y1)) return 0f;
        int ix = (int) x;
        int iy = (int) y;
        float fx = x - ix;
        float fy = y - iy;
        int i = iy * w + ix;
        return (1 - fx) * (1 - fy) * blurred[i] + fx * (1 - fy) * blurred[i + 1]
                + (1 - fx) * fy * blurred[i + w] + fx * fy * blurred[i + w + 1];
    }

    /** The largest value of the last blurred IWE. */
    float maxValue() {
        float m = 0;
        for (int y = y0; y <= y1; y++) {
            int r = y * w;
            for (int x = x0; x <= x1; x++) m = Math.max(m, blurred[r + x]);
        }
        return m;
    }

    /**
     * Data fidelity of every event {@code 0..n)} under model {@code m}, the IWE built from the events
     * {@code members[0..count)}: the IWE at each event's warped position divided by the IWE's
     * largest value, capped at 1, into {@code out} (0 for events warped off the sensor).
     */
    void normalisedValues(double[] m, float[] ex, float[] ey, float[] dt, int n, int[] members, int count, float[] out) {
        image(m, ex, ey, dt, members, count);
        float mx = maxValue();
        ensure(n);
        warp(m, ex, ey, dt, null, n);
        if (mx <= 0) {
            Arrays.fill(out, 0, n, 0f);
            return;
        }
        float inv = 1f / mx;
        for (int e = 0; e < n; e++) out[e] = Math.min(1f, sample(wx[e], wy[e]) * inv);
        if (members == null) return;
        // leave one out: a member's own splat is taken off its value, so that belonging to a
        // cluster is no advantage in itself (without this a cluster of zero motion explains
        // every pixel that fires repeatedly: its IWE is its members' own histogram)
        float k1 = (float) K[1];
        float k2 = (float) K[2];
        for (int j = 0; j < count; j++) {
            int e = members[j];
            float px = wx[e];
            float py = wy[e];
            if (!(px >= 0 && py >= 0 && px < w - 1 && py < h - 1)) continue;
            float fx = px - (int) px;
            float fy = py - (int) py;
            float sx = ((1 - fx) * (1 - fx) + fx * fx) * k2 + 2 * fx * (1 - fx) * k1;
            float sy = ((1 - fy) * (1 - fy) + fy * fy) * k2 + 2 * fy * (1 - fy) * k1;
            out[e] = Math.max(0f, Math.min(1f, (sample(px, py) - sx * sy) * inv));
        }
    }

    /**
     * Fits {@code m} in place by gradient ascent of the contrast over the events {@code idx}; the
     * parameters with {@code free[k]} false stay fixed. Steps are taken in displacement units (px
     * over the window's half length {@code halfS}) along the preconditioned gradient, grown on
     * success and halved on failure, until they are below 0.02 px. Returns the contrast reached.
     */
    double fit(double[] m, boolean[] free, float[] ex, float[] ey, float[] dt, int[] idx, int count, double halfS,
               int maxIter) {
        double[] sens = sensitivities(halfS);
        double[] g = new double[4];
        double[] trial = new double[4];
        double f = gradient(m, ex, ey, dt, idx, count, g);
        double step = 0.5;
        for (int it = 0; it < maxIter && step > 0.02; it++) {
            double norm = 0;
            for (int k = 0; k < 4; k++) if (free[k]) norm += (g[k] / sens[k]) * (g[k] / sens[k]);
            norm = Math.sqrt(norm);
            if (norm == 0) break;
            for (int k = 0; k < 4; k++) trial[k] = m[k] + (free[k] ? step * (g[k] / sens[k]) / norm / sens[k] : 0);
            double ft = image(trial, ex, ey, dt, idx, count);
            if (ft > f) {
                System.arraycopy(trial, 0, m, 0, 4);
                f = gradient(m, ex, ey, dt, idx, count, g);
                step *= 1.5;
            } else {
                step *= 0.5;
            }
            if (step <= 0.02 && it + 1 < maxIter) {
                // the contrast of a bilinear splat has kinks where events cross pixel borders, and
                // there the gradient can point the wrong way: probe each free axis by ±0.25 px
                // before giving up
                boolean moved = false;
                for (int k = 0; k < 4 && !moved; k++) {
                    if (!free[k]) continue;
                    for (int sgn = -1; sgn <= 1 && !moved; sgn += 2) {
                        System.arraycopy(m, 0, trial, 0, 4);
                        trial[k] += sgn * 0.25 / sens[k];
                        double fp = image(trial, ex, ey, dt, idx, count);
                        if (fp > f) {
                            System.arraycopy(trial, 0, m, 0, 4);
                            f = gradient(m, ex, ey, dt, idx, count, g);
                            moved = true;
                        }
                    }
                }
                if (moved) step = 0.25;
            }
        }
        return f;
    }

    /** Displacement (px) over {@code halfS} seconds per unit of each parameter (at a typical radius for w and s). */
    double[] sensitivities(double halfS) {
        double r = 0.5 * Math.hypot(cx, cy);
        double t = Math.max(halfS, 1e-6);
        return new double[]{t, t, t * r, t * r};
    }

    /** Contrast and its analytic gradient (into g) at m. */
    double gradient(double[] m, float[] ex, float[] ey, float[] dt, int[] idx, int count, double[] g) {
        double f = image(m, ex, ey, dt, idx, count);
        // J = blur(blurred): the adjoint of the blur applied to dF/dI = 2 I
        blur(blurred, img, false);
        Arrays.fill(g, 0);
        for (int k = 0; k < count; k++) {
            float px = wx[k];
            float py = wy[k];
            if (!(px >= x0 && py >= y0 && px < x1 && py < y1)) continue;
            int ix = (int) px;
            int iy = (int) py;
            float fx = px - ix;
            float fy = py - iy;
            int i = iy * w + ix;
            float a = img[i];
            float b = img[i + 1];
            float c = img[i + w];
            float d = img[i + w + 1];
            double gx = (1 - fy) * (b - a) + fy * (d - c);
            double gy = (1 - fx) * (c - a) + fx * (d - b);
            int e = idx == null ? k : idx[k];
            double t = dt[e];
            double rx = ex[e] - cx;
            double ry = ey[e] - cy;
            // x' = x - t (vx - w ry + s rx), y' = y - t (vy + w rx + s ry)
            g[0] += -t * gx;
            g[1] += -t * gy;
            g[2] += -t * (-ry * gx + rx * gy);
            g[3] += -t * (rx * gx + ry * gy);
        }
        for (int k = 0; k < 4; k++) g[k] *= 2;
        // img held J over the box; clear it for the next splat
        for (int y = y0; y <= y1; y++) Arrays.fill(img, y * w + x0, y * w + x1 + 1, 0f);
        return f;
    }
}
