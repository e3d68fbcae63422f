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
    /**
     * A region is retired when a region beside it on its line (side by side, within
     * {@code 2 · mergeDistancePx}) had events more than this after its last one: the edge has
     * moved on to the newer region and left the older behind (ElisedConfig.memberAgeUs / 2;
     * Long.MAX_VALUE: never).
     */
    long supersedeUs = Long.MAX_VALUE;
    /** Per candidate: retired (superseded by a newer region beside it). */
    private boolean[] retired = new boolean[64];
    private static final int GEOM = 8;
    /** The largest overlap along the line of two merged segments, a fraction of the shorter one. */
    static final double MAX_OVERLAP = 0.5;
    /** Slots of the regions taking part (-1: merged away), and their segments (GEOM each). */
    private int[] candidates = new int[64];
    private double[] geom = new double[GEOM * 64];
    /**
     * Per candidate, its segment's doubled-angle unit vector (cos 2θ, sin 2θ), beside geom: a
     * pair whose dot product is below ρ's by a margin far above rounding cannot pass
     * {@link #parallel}, so it is neither collinear nor beside on its line, and is passed over
     * with two loads and a multiply-add instead of the full tests (most pairs of a busy scene
     * are not parallel; the tests of the rest are the same, so the outcome is exact).
     */
    private double[] dir2 = new double[2 * 64];
    static final double PARALLEL_MARGIN = 1e-9;
    /** Per candidate: changed since the last apply (its pairs are tested), or not (its pairs with unchanged ones are not). */
    private boolean[] changed = new boolean[64];
    /**
     * Per region slot, the region's version when its pairs were last tested. A region's fit depends
     * on its version alone (ElisedDetector.fitTimeUs), so a pair of regions neither of which has
     * changed since would be found as it was then: not collinear. Only pairs with a changed
     * region are tested, so a snapshot's cost follows the regions that changed, not all of them.
     * Not part of the saved state: a restored detector tests every pair once, with the same
     * outcome.
     */
    private long[] testedVersion = new long[64];
    /** The settings of the last apply (a change tests every pair again). */
    private double lastCos2 = Double.NaN, lastDistance = Double.NaN, lastGap = Double.NaN;
    private int lastMinSupport = -1;
    private long lastSupersede = -1;
    private boolean lastCompensated;

    CollinearMerge(Fit fit) {
        this.fit = fit;
    }

    /**
     * Merges collinear regions of {@code pool} until none are left: passes over the pairs of the
     * regions with at least {@code minSupport} pixels, in the order of the live regions, merging
     * each collinear pair found and testing the survivor's new segment against the rest; another
     * pass follows a pass that merged.
     */
    void apply(SupportPool pool, long tUs, boolean compensated) {
        int n = pool.activeCount();
        if (candidates.length < n) {
            candidates = new int[Math.max(2 * candidates.length, n)];
            geom = new double[GEOM * candidates.length];
            dir2 = new double[2 * candidates.length];
            changed = new boolean[candidates.length];
            retired = new boolean[candidates.length];
        }
        boolean all = cos2Tolerance != lastCos2 || mergeDistancePx != lastDistance || mergeGapPx != lastGap
                || minSupport != lastMinSupport || compensated != lastCompensated || supersedeUs != lastSupersede;
        lastSupersede = supersedeUs;
        lastCos2 = cos2Tolerance; lastDistance = mergeDistancePx; lastGap = mergeGapPx;
        lastMinSupport = minSupport; lastCompensated = compensated;
        // the regions large enough to take part, with their fitted segments (a real recording
        // has hundreds of small live regions: only these few are compared pairwise)
        int nc = 0;
        for (int i = 0; i < n; i++) {
            // the sizes from the pool's dense array: only the large regions are read
            int slot = pool.activeSlot(i);
            if (pool.sizeOf(slot) < minSupport) continue;
            SupportRegion r = pool.get(slot);
            if (!fit.fit(r, tUs)) continue;
            setGeometry(nc, fit.fitter());
            if (r.index >= testedVersion.length) testedVersion = java.util.Arrays.copyOf(testedVersion, Math.max(2 * testedVersion.length, r.index + 1));
            changed[nc] = all || testedVersion[r.index] != r.version;
            retired[nc] = false;
            candidates[nc++] = r.index;
        }
        if (partners.length < nc) partners = new int[Math.max(2 * partners.length, nc)];
        final int[] pj = partners;
        boolean merged = true;
        while (merged) {
            merged = false;
            for (int i = 0; i < nc; i++) {
                if (candidates[i] < 0) continue;
                // the partners j > i that may be parallel to i, ascending: the pairs the tests
                // below are for, in the order they were tested one by one
                int np = parallelPartners(i, nc);
                for (int k = 0; k < np; k++) {
                    int j = pj[k];
                    if (candidates[j] < 0) continue;
                    if (!collinear(GEOM * i, GEOM * j)
                            || (sideBySide(GEOM * i, GEOM * j) && apartInTime(pool.get(candidates[i]), pool.get(candidates[j])))) {
                        if (supersedeUs != Long.MAX_VALUE && besideOnItsLine(GEOM * i, GEOM * j)) {
                            long ti = pool.get(candidates[i]).lastUs, tj = pool.get(candidates[j]).lastUs;
                            if (ti < tj - supersedeUs) retired[i] = true;
                            else if (tj < ti - supersedeUs) retired[j] = true;
                        }
                        continue;
                    }
                    SupportRegion s = pool.merge(pool.get(candidates[i]), pool.get(candidates[j]), tUs);
                    merged = true;
                    candidates[j] = -1;
                    candidates[i] = s.index;
                    changed[i] = true;
                    retired[i] = false;
                    // the survivor has a new segment: test it against all the others again
                    if (!fit.fit(s, tUs)) {
                        candidates[i] = -1;
                        break;
                    }
                    setGeometry(i, fit.fitter());
                    // i changed: its partners from i + 1 on again
                    np = parallelPartners(i, nc);
                    k = -1;
                }
            }
        }
        for (int i = 0; i < nc; i++) {
            if (candidates[i] >= 0) testedVersion[candidates[i]] = pool.get(candidates[i]).version;
        }
        for (int i = 0; i < nc; i++) {
            if (candidates[i] >= 0 && retired[i]) pool.dissolve(pool.get(candidates[i]), tUs);
        }
    }

    /** Scratch of {@link #parallelPartners}. */
    private int[] partners = new int[64];

    /**
     * The candidates j > i, ascending, into {@link #partners} (returns their number) whose pair
     * with i is to be tested: one of the two changed since the last apply, and their segments'
     * doubled-angle vectors' dot product not below ρ's less {@link #PARALLEL_MARGIN} (NaN, a
     * segment without length, is kept for the tests). The same pairs, in the same order, as
     * testing each j in turn, but a pair that cannot be parallel costs a few arithmetic
     * operations and no branch: on a busy scene most pairs are not parallel, and a branch on that
     * (data) was mispredicted about as often as not. Merged-away candidates are kept (their
     * geometry is stale; the caller skips them).
     */
    private int parallelPartners(int i, int nc) {
        final double[] d2 = dir2;
        final int[] out = partners;
        final boolean[] ch = changed;
        final double notParallel = cos2Tolerance - PARALLEL_MARGIN;
        final double cx = d2[2 * i], cy = d2[2 * i + 1];
        final boolean ci = ch[i];
        int np = 0;
        for (int j = i + 1; j < nc; j++) {
            out[np] = j;
            // kept unless below the margin: !(dot < notParallel) holds for NaN too
            boolean keep = !(cx * d2[2 * j] + cy * d2[2 * j + 1] < notParallel) & (ci | ch[j]);
            np += keep ? 1 : 0;
        }
        return np;
    }

    /** Segments a and b side by side on one line: parallel, overlapping along it, centres within 2 · mergeDistancePx across it. */
    private boolean besideOnItsLine(int a, int b) {
        if (!parallel(a, b)) return false;
        double[] f = geom;
        double ux = f[a + 4], uy = f[a + 5];
        double mx = 0.5 * (f[b] + f[b + 2]) - 0.5 * (f[a] + f[a + 2]), my = 0.5 * (f[b + 1] + f[b + 3]) - 0.5 * (f[a + 1] + f[a + 3]);
        return Math.abs(-mx * uy + my * ux) <= 2 * mergeDistancePx && sideBySide(a, b);
    }

    /** Both segments have a length and their orientations are within ρ. */
    private boolean parallel(int a, int b) {
        double[] f = geom;
        if (!(f[a + 6] > 0) || !(f[b + 6] > 0)) return false;
        double cos = Math.abs(f[a + 4] * f[b + 4] + f[a + 5] * f[b + 5]);
        return 2 * cos * cos - 1 >= cos2Tolerance;
    }

    /** b's endpoints projected on a's line, {b1, b2} along a from its first endpoint, into {@link #proj}. */
    private void project(int a, int b) {
        double[] f = geom;
        double ux = f[a + 4], uy = f[a + 5];
        proj[0] = (f[b] - f[a]) * ux + (f[b + 1] - f[a + 1]) * uy;
        proj[1] = (f[b + 2] - f[a]) * ux + (f[b + 3] - f[a + 1]) * uy;
    }

    private final double[] proj = new double[2];

    /**
     * True when b overlaps a along a's line by more than MAX_OVERLAP of the shorter: side by side
     * rather than end to end.
     */
    private boolean sideBySide(int a, int b) {
        project(a, b);
        double la = geom[a + 6], b1 = proj[0], b2 = proj[1];
        double overlap = Math.min(la, Math.max(b1, b2)) - Math.max(0, Math.min(b1, b2));
        return overlap > MAX_OVERLAP * Math.min(la, geom[b + 6]);
    }

    private void setGeometry(int c, SegmentFitter f) {
        double[] g = geom;
        int k = GEOM * c;
        double ax = f.x2 - f.x1, ay = f.y2 - f.y1, la = Math.sqrt(ax * ax + ay * ay);
        g[k] = f.x1; g[k + 1] = f.y1; g[k + 2] = f.x2; g[k + 3] = f.y2;
        g[k + 4] = ax / la; g[k + 5] = ay / la; g[k + 6] = la;
        double ux = g[k + 4], uy = g[k + 5];
        dir2[2 * c] = ux * ux - uy * uy;
        dir2[2 * c + 1] = 2 * ux * uy;
    }

    /** Segments a and b (offsets into geom) on one line: angle, distances, gap. */
    private boolean collinear(int a, int b) {
        if (!parallel(a, b)) return false;
        double[] f = geom;
        double ux = f[a + 4], uy = f[a + 5], vx = f[b + 4], vy = f[b + 5];
        for (int e = 0; e < 4; e += 2) {
            if (Math.abs(-(f[b + e] - f[a]) * uy + (f[b + e + 1] - f[a + 1]) * ux) > mergeDistancePx) return false;
            if (Math.abs(-(f[a + e] - f[b]) * vy + (f[a + e + 1] - f[b + 1]) * vx) > mergeDistancePx) return false;
        }
        project(a, b);
        double b1 = proj[0], b2 = proj[1];
        double gap = Math.max(Math.min(b1, b2) - f[a + 6], -Math.max(b1, b2));
        return gap <= mergeGapPx;
    }

    /**
     * How far apart in time two regions side by side on one line may be and still merge: their
     * mean member times within this many times the larger of their standard deviations of member
     * time. Two fragments of one edge (the pixels of its two ends joining separate regions) hold
     * the same stretch of time and merge; the older and the newer part of a slow edge's smear,
     * which the width split has just cut apart, are about √12 standard deviations of each apart
     * and do not (merging them back made every snapshot split and merge the same pixels again,
     * and kept the stretch the edge had left). Relative to the regions' own spread, so it follows
     * the event rate as the count-based buffer does.
     */
    static final double SIDE_BY_SIDE_TIME_SIGMAS = 1.5;

    /** The mean member times of a and b further apart than SIDE_BY_SIDE_TIME_SIGMAS of their spreads in time. */
    private static boolean apartInTime(SupportRegion a, SupportRegion b) {
        double d = (a.tRefUs - b.tRefUs) + a.meanTimeRelUs() - b.meanTimeRelUs();
        return d * d > SIDE_BY_SIDE_TIME_SIGMAS * SIDE_BY_SIDE_TIME_SIGMAS * Math.max(a.timeVarianceUs2(), b.timeVarianceUs2());
    }
}
