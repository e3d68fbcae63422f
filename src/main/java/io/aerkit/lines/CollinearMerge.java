package io.aerkit.lines;

/**
 * The collinear merge (aerkit's addition to ELiSeD), run at snapshot times: pairs of regions of at
 * least {@code minSupport} pixels whose segments lie on one line (angle within ρ, both endpoints
 * of each within {@code mergeDistancePx} of the other's line, a gap along the line of at most
 * {@code mergeGapPx}) merge; the older id survives. This joins what one edge splits into where it
 * hardly moves (the middle of a bar rotating about its centre fires no events, and its two halves
 * have opposite polarities), so an edge keeps one segment and one id. No allocation in steady state.
 */
final class CollinearMerge {
    /** Fits a region for a time into {@link #fitter()}; false when it cannot be fitted. */
    interface Fit {
        boolean fit(SupportRegion r, long tUs);

        SegmentFitter fitter();
    }

    private final Fit fit;
    double cos2Tolerance;
    double mergeDistancePx;
    double mergeGapPx;
    int minSupport;
    /** Per region slot: the last fit's endpoints. */
    private double[] fits = new double[4 * 64];

    CollinearMerge(Fit fit) {
        this.fit = fit;
    }

    /** Merges collinear regions of {@code pool} until none are left. */
    void apply(SupportPool pool, long tUs) {
        boolean merged = true;
        while (merged) {
            merged = false;
            int n = pool.activeCount();
            for (int i = 0; i < n; i++) {
                SupportRegion r = pool.active(i);
                int k = 4 * r.index;
                if (k + 4 > fits.length) fits = java.util.Arrays.copyOf(fits, Math.max(2 * fits.length, k + 4));
                if (r.size() < minSupport || !fit.fit(r, tUs)) { fits[k] = Double.NaN; continue; }
                fits[k] = fit.fitter().x1; fits[k + 1] = fit.fitter().y1; fits[k + 2] = fit.fitter().x2; fits[k + 3] = fit.fitter().y2;
            }
            outer:
            for (int i = 0; i < n; i++) {
                SupportRegion a = pool.active(i);
                if (Double.isNaN(fits[4 * a.index])) continue;
                for (int j = i + 1; j < n; j++) {
                    SupportRegion b = pool.active(j);
                    if (Double.isNaN(fits[4 * b.index]) || !collinear(4 * a.index, 4 * b.index)) continue;
                    pool.merge(a, b, tUs);
                    merged = true;
                    break outer;
                }
            }
        }
    }

    private boolean collinear(int a, int b) {
        double[] f = fits;
        double ax = f[a + 2] - f[a], ay = f[a + 3] - f[a + 1], la = Math.sqrt(ax * ax + ay * ay);
        double bx = f[b + 2] - f[b], by = f[b + 3] - f[b + 1], lb = Math.sqrt(bx * bx + by * by);
        if (la == 0 || lb == 0) return false;
        double cos = Math.abs(ax * bx + ay * by) / (la * lb);
        if (2 * cos * cos - 1 < cos2Tolerance) return false;
        double ux = ax / la, uy = ay / la, vx = bx / lb, vy = by / lb;
        for (int e = 0; e < 4; e += 2) {
            if (Math.abs(-(f[b + e] - f[a]) * uy + (f[b + e + 1] - f[a + 1]) * ux) > mergeDistancePx) return false;
            if (Math.abs(-(f[a + e] - f[b]) * vy + (f[a + e + 1] - f[b + 1]) * vx) > mergeDistancePx) return false;
        }
        double b1 = (f[b] - f[a]) * ux + (f[b + 1] - f[a + 1]) * uy;
        double b2 = (f[b + 2] - f[a]) * ux + (f[b + 3] - f[a + 1]) * uy;
        double gap = Math.max(Math.min(b1, b2) - la, -Math.max(b1, b2));
        return gap <= mergeGapPx;
    }
}
