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
    private static final int GEOM = 8;
    /** Slots of the regions taking part (-1: merged away), and their segments (GEOM each). */
    private int[] candidates = new int[64];
    private double[] geom = new double[GEOM * 64];

    CollinearMerge(Fit fit) {
        this.fit = fit;
    }

    /**
     * Merges collinear regions of {@code pool} until none are left: passes over the pairs of the
     * regions with at least {@code minSupport} pixels, in the order of the live regions, merging
     * each collinear pair found and testing the survivor's new segment against the rest; another
     * pass follows a pass that merged.
     */
    void apply(SupportPool pool, long tUs) {
        int n = pool.activeCount();
        if (candidates.length < n) {
            candidates = new int[Math.max(2 * candidates.length, n)];
            geom = new double[GEOM * candidates.length];
        }
        // the regions large enough to take part, with their fitted segments (a real recording
        // has hundreds of small live regions: only these few are compared pairwise)
        int nc = 0;
        for (int i = 0; i < n; i++) {
            SupportRegion r = pool.active(i);
            if (r.size() < minSupport || !fit.fit(r, tUs)) continue;
            setGeometry(nc, fit.fitter());
            candidates[nc++] = r.index;
        }
        boolean merged = true;
        while (merged) {
            merged = false;
            for (int i = 0; i < nc; i++) {
                if (candidates[i] < 0) continue;
                for (int j = i + 1; j < nc; j++) {
                    if (candidates[j] < 0 || !collinear(GEOM * i, GEOM * j)) continue;
                    SupportRegion s = pool.merge(pool.get(candidates[i]), pool.get(candidates[j]), tUs);
                    merged = true;
                    candidates[j] = -1;
                    candidates[i] = s.index;
                    // the survivor has a new segment: test it against all the others again
                    if (!fit.fit(s, tUs)) {
                        candidates[i] = -1;
                        break;
                    }
                    setGeometry(i, fit.fitter());
                    j = i;
                }
            }
        }
    }

    private void setGeometry(int c, SegmentFitter f) {
        double[] g = geom;
        int k = GEOM * c;
        double ax = f.x2 - f.x1, ay = f.y2 - f.y1, la = Math.sqrt(ax * ax + ay * ay);
        g[k] = f.x1; g[k + 1] = f.y1; g[k + 2] = f.x2; g[k + 3] = f.y2;
        g[k + 4] = ax / la; g[k + 5] = ay / la; g[k + 6] = la;
    }

    /** Segments a and b (offsets into geom) on one line: angle, distances, gap. */
    private boolean collinear(int a, int b) {
        double[] f = geom;
        double la = f[a + 6], lb = f[b + 6];
        if (!(la > 0) || !(lb > 0)) return false;
        double ux = f[a + 4], uy = f[a + 5], vx = f[b + 4], vy = f[b + 5];
        double cos = Math.abs(ux * vx + uy * vy);
        if (2 * cos * cos - 1 < cos2Tolerance) return false;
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
