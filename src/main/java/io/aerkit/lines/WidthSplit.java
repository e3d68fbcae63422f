package io.aerkit.lines;

/**
 * The width split of ELiSeD: a region wider than the threshold (two edges joined, or a smear the
 * fit cannot explain) is cut along its fitted line: the members on the side with fewer of them
 * (by the sign of their residual from the last fit) move into a new region with a new id, so the
 * larger part keeps the identity. No allocation (a scratch array of one sensor's pixels).
 */
final class WidthSplit {
    private final LevelLineMap map;
    private final int width;
    private final int[] scratch;

    WidthSplit(LevelLineMap map) {
        this.map = map;
        this.width = map.width;
        scratch = new int[map.width * map.height];
    }

    /** Splits {@code r} by the model last fitted by {@code fitter} (which must have fitted r). */
    void apply(SupportRegion r, SegmentFitter fitter, SupportPool pool, long tUs) {
        LevelLineMap m = map;
        int[] s = scratch;
        int end = s.length;
        // one walk: the negative side from the front of scratch, the other from its back (in
        // reverse list order), so the side that moves needs no second walk over the residuals
        int neg = 0, pos = 0;
        for (int p = r.head; p != LevelLineMap.NONE; p = m.next(p)) {
            int y = m.row(p);
            if (fitter.residual(p - y * width, y, m.timeUs(p)) < 0) s[neg++] = p; else s[end - 1 - pos++] = p;
        }
        if (neg == 0 || pos == 0) return;
        // the smaller side moves, in list order
        int from, step, k;
        if (neg > pos) { from = end - 1; step = -1; k = pos; } else { from = 0; step = 1; k = neg; }
        int first = s[from];
        SupportRegion fresh = pool.create(tUs, first % width, first / width);
        fresh.lastUs = Long.MIN_VALUE;
        for (int i = 0, j = from; i < k; i++, j += step) {
            pool.detach(s[j], tUs);
            pool.attach(s[j], fresh);
        }
    }
}
