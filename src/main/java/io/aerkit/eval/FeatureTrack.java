package io.aerkit.eval;

import java.util.Arrays;

/**
 * One feature's track: times (µs, increasing), positions (px, pixel centres at integers) and, when
 * known, rotations (rad since the first sample; NaN when unknown). Estimates and references alike.
 */
public record FeatureTrack(int id, long[] tUs, double[] x, double[] y, double[] theta) {
    public int size() { return tUs.length; }
    public long firstUs() { return tUs[0]; }
    public long lastUs() { return tUs[tUs.length - 1]; }
    public boolean hasTheta() { return theta != null && theta.length > 0 && !Double.isNaN(theta[0]); }

    /**
     * Linear interpolation at {@code t} into {@code out} (x, y, θ); before the first sample the
     * first, after the last the last (a track that stopped updating stays where it was).
     */
    public void at(double t, double[] out) {
        int n = tUs.length;
        if (t <= tUs[0] || n == 1) { set(0, 0, 0, out); return; }
        if (t >= tUs[n - 1]) { set(n - 1, n - 1, 0, out); return; }
        int k = Arrays.binarySearch(tUs, (long) Math.floor(t));
        if (k < 0) k = -k - 2;
        if (k >= n - 1) k = n - 2;
        double w = (t - tUs[k]) / (double) (tUs[k + 1] - tUs[k]);
        set(k, k + 1, w, out);
    }

    private void set(int a, int b, double w, double[] out) {
        out[0] = x[a] + w * (x[b] - x[a]);
        out[1] = y[a] + w * (y[b] - y[a]);
        out[2] = theta == null ? Double.NaN : theta[a] + w * (theta[b] - theta[a]);
    }
}
