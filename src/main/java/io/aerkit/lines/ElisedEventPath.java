package io.aerkit.lines;

/**
 * ELiSeD's per-event steps on an {@link ElisedDetector}'s state (which the detector declares): the
 * reference path of one event ({@link #addOne}, through the surface's and the buffer's own
 * methods: the 5×5 kernel and single events), and the steps both it and the hand-fused loop
 * ({@link ElisedFusedLoop}) end in: a member's re-firing ({@link #refire}), a non-member's end
 * ({@link #tail}), the clustering ({@link #cluster}, {@link #clusterInside}, {@link #join}) and the
 * tests they use. Static methods taking the detector, so that the fused loop calls them as it
 * called the detector's own methods (the same compiled code).
 */
final class ElisedEventPath {
    private ElisedEventPath() { }

    /**
     * A member fired again with orientation (c2, s2), which its region r accepts, and pending
     * weight bits pw: the orientation sums are updated now (the clustering test reads them per
     * event), the time and weight moments only at the next flush (see {@link ElisedDetector#flush}). Returns
     * the pending list's new length dc; the list is full when it reaches its capacity.
     */
    static int refire(SupportRegion r, int[] cell, int c, int idx, long tUs, int state, float c2, float s2,
                              int pw, int[] list, int dc) {
        r.cos2Sum += c2 - Float.intBitsToFloat(cell[c + LevelLineMap.C2]);
        r.sin2Sum += s2 - Float.intBitsToFloat(cell[c + LevelLineMap.S2]);
        r.lastUs = Math.max(r.lastUs, tUs);
        cell[c + LevelLineMap.TIME_LO] = (int) tUs;
        cell[c + LevelLineMap.TIME_HI] = (int) (tUs >>> 32);
        cell[c + LevelLineMap.C2] = Float.floatToRawIntBits(c2);
        cell[c + LevelLineMap.S2] = Float.floatToRawIntBits(s2);
        cell[c + LevelLineMap.PENDING_W] = pw;
        // into the pending list unless already there, without a branch (whether the pixel is
        // pending is data): the slot after the list's end is written either way, and counted
        // only when the pixel was not pending
        cell[c] = state | LevelLineMap.DIRTY;
        list[dc] = idx;
        return dc + (((state >>> LevelLineMap.DIRTY_BIT) & 1) ^ 1);
    }

    /**
     * One event, (x, y) inside the sensor, through the surface's and the buffer's own methods:
     * for the 5×5 kernel and single events ({@link ElisedFusedLoop} repeats it for the 3×3 kernel).
     */
    static void addOne(ElisedDetector d, long tUs, int x, int y, boolean on) {
        final int[] cell = d.map.cell;
        int idx = y * d.width + x;
        d.surface.update(x, y, on, tUs);
        int ev = d.buffer.push(idx, tUs);
        if (ev >= 0) {
            int ec = LevelLineMap.CELL * ev;
            int st = cell[ec] - LevelLineMap.COUNT_ONE;
            // -1 when that was the pixel's last buffered event: it loses its angle and leaves its region
            int gone = (st - LevelLineMap.COUNT_ONE) >> 31;
            if ((gone & ~cell[ec + LevelLineMap.LABEL]) < 0) d.pool.detach(ev, tUs);
            cell[ec] = st & ~(gone & (LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY));
            // its last event gone: no angle, no neighbour (else the open byte stays as it was)
            d.map.open[ev] &= (byte) ~gone;
        }
        int c = LevelLineMap.CELL * idx;
        int pol = on ? LevelLineMap.POLARITY : 0;
        int state = cell[c] + LevelLineMap.COUNT_ONE;
        cell[c] = state;
        d.surface.gradient(x, y, on, tUs, d.maxAgeUs, d.sobelSize);
        double gx = d.surface.scaledGx(), gy = d.surface.scaledGy();
        long scale = d.surface.gradientScale();
        double r2 = gx * gx + gy * gy;
        int lab = cell[c + LevelLineMap.LABEL];
        // the gradient is non-zero exactly when r2 > 0 (gx, gy are integers times at least 1)
        if (lab != LevelLineMap.NONE && r2 > 0 && !flat(d, r2, scale)
                && (!d.guardedMerges || (state & LevelLineMap.POLARITY) == pol)) {
            float inv = (float) (1 / r2);
            float fx = (float) gx, fy = (float) gy;
            float c2 = (fy * fy - fx * fx) * inv, s2 = -2 * fx * fy * inv;
            SupportRegion r = d.pool.get(lab);
            if (accepts(d, r, c2, s2)) {
                int pw = d.compensated ? weightBits(tUs - d.buffer.oldestTimeUs(), r2, scale) : ONE_BITS;
                d.dirtyCount = refire(r, cell, c, idx, tUs, state, c2, s2, pw, d.dirty, d.dirtyCount);
                if (d.dirtyCount == d.dirty.length) d.flush();
                return;
            }
        }
        d.oneAxis = d.guardedMerges && (d.surface.gradientNormX() == 0) != (d.surface.gradientNormY() == 0);
        tail(d, idx, tUs, lab, state, pol, gx, gy, scale, d.buffer.oldestTimeUs());
    }

    /**
     * The end of an event at pixel idx that is no accepted member (its region label lab, its
     * state after the count's increment, its polarity bit pol, its scaled gradient; the oldest
     * buffered time after its push): it leaves its region, takes the new polarity and angle,
     * and clusters. Its coordinates are derived here, so that the per-event loop does not keep
     * them for it.
     */
    static void tail(ElisedDetector d, int idx, long tUs, int lab, int state, int pol, double gx, double gy, long scale, long oldestUs) {
        int y = d.map.row(idx), x = idx - y * d.width;
        if (lab != LevelLineMap.NONE) d.pool.detach(idx, x, y, tUs);
        LevelLineMap m = d.map;
        int c = LevelLineMap.CELL * idx;
        m.setTime(idx, tUs);
        m.cell[c] = (state & ~(LevelLineMap.POLARITY | LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY)) | pol;
        m.open[idx] = 0;
        double r2 = gx * gx + gy * gy;
        if (flat(d, r2, scale) || !m.setAngleFromGradient(idx, gx, gy)) {
            m.cell[c] &= ~LevelLineMap.HAS_ANGLE;
            return;
        }
        m.cell[c + LevelLineMap.W] = d.compensated ? weightBits(tUs - oldestUs, r2, scale) : ONE_BITS;
        cluster(d, idx, x, y, tUs);
        d.oneAxis = false;
    }

    /**
     * The compensated fit's pixel weight: the edge's slowness |∇T| (µs/px) over the buffer's time
     * span, at most 1. Where an edge moves fast, the buffer holds a wide smear of its pixels (about
     * speed × span of them across the edge); where it moves slowly (near the centre of a rotation)
     * only one. Weighting each pixel by 1 / max(1, speed × span) makes every stretch of the edge
     * count the same in the moments, so the segment's extent (√12·σ along the line) and centre
     * are those of the edge rather than of the smear. The gradient comes times {@code scale}.
     * Returned as raw float bits, how the pixel map stores it.
     */
    static int weightBits(long spanUs, double scaledGradient2, long scale) {
        // spanUs: the event's time less the oldest buffered one's (the event pushed)
        if (spanUs <= 0) return ONE_BITS;
        float slowness = (float) Math.sqrt((float) scaledGradient2);
        // 1/scale from a table: one division per event instead of two
        float invScale = scale < INV.length ? INV[(int) scale] : 1f / scale;
        // clamped to [1e-3, 1] on the bits: the value is never negative or NaN, and the bits of
        // non-negative floats order like ints (two cmovs; Math.min/max on floats compile to a
        // chain of blends for NaN and -0.0)
        int bits = Float.floatToRawIntBits(slowness * invScale / spanUs);
        return Math.min(ONE_BITS, Math.max(MIN_BITS, bits));
    }

    /**
     * True when the time surface around the event is flat: its gradient (scaled by
     * {@code scale}) is below ElisedConfig.minSlownessUsPerPx, i.e. the neighbours fired within a
     * few µs per pixel of the event, as all the pixels of a flickering lamp do at once. Such a
     * burst has no level line, and its pixels get no angle (an edge that fast would cross the
     * sensor in a few ms).
     */
    static boolean flat(ElisedDetector d, double scaledGradient2, long scale) {
        double m = d.minSlownessUsPerPx * scale;
        return scaledGradient2 < m * m;
    }

    static final int ONE_BITS = Float.floatToRawIntBits(1f);
    static final int MIN_BITS = Float.floatToRawIntBits(1e-3f);

    /** 1/n for the gradient scales of the 3×3 and 5×5 kernels (products of two tap norms). */
    static final float[] INV = new float[1025];
    static {
        for (int i = 1; i < INV.length; i++) INV[i] = 1f / i;
    }

    /** True when orientation (c2, s2) is within ρ of the region's mean orientation. */
    static boolean accepts(ElisedDetector d, SupportRegion r, float c2, float s2) {
        double cs = r.cos2Sum, ss = r.sin2Sum;
        double dot = c2 * cs + s2 * ss;
        double thr = d.cos2Tolerance;
        // dot ≥ thr·|mean| without a square root (thr ≥ 0 for ρ ≤ 45°)
        if (thr >= 0) return dot >= 0 && dot * dot >= thr * thr * (cs * cs + ss * ss);
        return dot >= thr * Math.sqrt(cs * cs + ss * ss);
    }

    static void cluster(ElisedDetector d, int idx, int x, int y, long tUs) {
        if (!d.generalClustering && x > 0 && y > 0 && x < d.width - 1 && y < d.height - 1) {
            clusterInside(d, idx, x, y, tUs);
            return;
        }
        LevelLineMap m = d.map;
        float c2 = m.c2(idx), s2 = m.s2(idx);
        // a neighbour needs buffered events and an angle; aerkit: also the event's polarity
        int mask = d.guardedMerges ? LevelLineMap.HAS_ANGLE | LevelLineMap.POLARITY : LevelLineMap.HAS_ANGLE;
        int want = LevelLineMap.HAS_ANGLE | (m.state(idx) & mask & LevelLineMap.POLARITY);
        double thr = d.cos2Tolerance;
        int nc = 0;
        SupportRegion best = null;
        int lastLab = LevelLineMap.NONE;
        boolean lastOk = false;
        int x0 = x > 0 ? -1 : 0, x1 = x < d.width - 1 ? 1 : 0;
        int y0 = y > 0 ? -1 : 0, y1 = y < d.height - 1 ? 1 : 0;
        for (int dy = y0; dy <= y1; dy++) {
            for (int dx = x0; dx <= x1; dx++) {
                if ((dx | dy) == 0) continue;
                int q = idx + dy * d.width + dx;
                int st = m.state(q);
                if (st < LevelLineMap.COUNT_ONE || (st & mask) != want) continue;
                int lab = m.label(q);
                if (lab == LevelLineMap.NONE) {
                    if (c2 * m.c2(q) + s2 * m.s2(q) < thr) continue;
                    // a pixel the edge left long ago is no candidate (ElisedConfig.memberAgeUs)
                    if (tUs - m.timeUs(q) > d.memberAgeUs) continue;
                } else {
                    // a region is joined on its own orientation, so a stray pixel cannot pull in a region at a corner
                    SupportRegion r = d.pool.get(lab);
                    if (lab != lastLab) {
                        lastLab = lab;
                        lastOk = accepts(d, r, c2, s2);
                    }
                    if (!lastOk || (d.oneAxis && r.count >= d.minSupport)) continue;
                    if (best == null || r.id < best.id) best = r;
                }
                // k of (dx, dy) in the row-by-row order of NDX, NDY (the centre has none)
                int k = 3 * dy + dx + 4;
                d.candK[nc] = k > 4 ? k - 1 : k;
                d.candidates[nc++] = q;
            }
        }
        join(d, idx, x, y, tUs, nc, best);
    }

    /**
     * The end of {@link #cluster}: pixel idx = (x, y) and its nc candidates ({@link ElisedDetector#candidates},
     * {@link ElisedDetector#candK}) join the oldest candidate region {@code best}, whose other
     * candidate regions merge into it; with none, at least {@code minNeighbours} candidates found
     * a new one.
     */
    static void join(ElisedDetector d, int idx, int x, int y, long tUs, int nc, SupportRegion best) {
        if (best == null) {
            if (nc < d.minNeighbours) return;
            best = d.pool.create(tUs, x, y);
        }
        for (int i = 0; i < nc; i++) {
            int q = d.candidates[i];
            int lab = d.map.label(q);
            if (lab == best.index) continue;
            if (lab == LevelLineMap.NONE) {
                int k = d.candK[i];
                d.pool.attach(q, x + NDX[k], y + NDY[k], best);
            } else {
                SupportRegion other = d.pool.get(lab);
                if (d.guardedMerges && best.count >= d.minSupport && other.count >= d.minSupport && !onOneLine(d, best, other)) continue;
                best = d.pool.merge(best, other, tUs);
            }
        }
        d.pool.attach(idx, x, y, best);
        // the detector's activity clock (ElisedDetector.retireStale): pixels that joined a region
        d.joins++;
    }

    /** The 8 neighbours' offsets, dx and dy, in the order {@link #cluster} visits them (row by row). */
    static final int[] NDX = {-1, 0, 1, -1, 1, -1, 0, 1};
    static final int[] NDY = {-1, -1, -1, 0, 0, 1, 1, 1};

    /**
     * {@link #cluster} for a pixel whose 8 neighbours are all inside the sensor (all but the
     * border): the same candidates in the same order and the same region, with fewer branches
     * (the neighbours without the border's bounds and the centre, and which of them are buffered
     * with the wanted flags as a bit mask computed without a branch from their open bytes, before
     * a loop over those only: these are data, which branches predict badly). It repeats the tests of {@link #cluster}'s loop, a change there belongs
     * here too: one loop over a list of the neighbours inside the sensor, for both, cost 8
     * instructions per event more (docs/performance.md, ELiSeD, seventh look).
     */
    static void clusterInside(ElisedDetector d, int idx, int x, int y, long tUs) {
        final int[] cell = d.map.cell;
        final int[] off = d.nOffset, cand = d.candidates, ck = d.candK;
        final int c = LevelLineMap.CELL * idx;
        final float c2 = Float.intBitsToFloat(cell[c + LevelLineMap.C2]), s2 = Float.intBitsToFloat(cell[c + LevelLineMap.S2]);
        // a neighbour needs buffered events and an angle; aerkit: also the event's polarity. Read
        // from the neighbours' open bytes (LevelLineMap.open), which say exactly that of their
        // states, so only the cells of the neighbours that pass are read: the event's polarity's
        // byte (aerkit) or either (the paper)
        final int wantOpen = !d.guardedMerges ? LevelLineMap.OPEN_ON | LevelLineMap.OPEN_OFF
                : (cell[c] & LevelLineMap.POLARITY) != 0 ? LevelLineMap.OPEN_ON : LevelLineMap.OPEN_OFF;
        final byte[] ob = d.map.open;
        final double thr = d.cos2Tolerance;
        int nc = 0;
        SupportRegion best = null;
        int lastLab = LevelLineMap.NONE;
        boolean lastOk = false;
        // first which neighbours are buffered with the wanted flags, a bit each and no branch:
        // the sign of −(byte & wantOpen) is set when the byte has a wanted bit
        int open = 0;
        for (int k = 0; k < 8; k++) {
            open |= ((-(ob[idx + off[k]] & wantOpen)) >>> 31) << k;
        }
        // then those, in the same order
        for (; open != 0; open &= open - 1) {
            int k = Integer.numberOfTrailingZeros(open);
            int q = idx + off[k];
            int cq = LevelLineMap.CELL * q;
            int lab = cell[cq + LevelLineMap.LABEL];
            if (lab == LevelLineMap.NONE) {
                if (c2 * Float.intBitsToFloat(cell[cq + LevelLineMap.C2]) + s2 * Float.intBitsToFloat(cell[cq + LevelLineMap.S2]) < thr) continue;
                // a pixel the edge left long ago is no candidate (ElisedConfig.memberAgeUs)
                long tq = ((long) cell[cq + LevelLineMap.TIME_HI] << 32) | (cell[cq + LevelLineMap.TIME_LO] & 0xFFFFFFFFL);
                if (tUs - tq > d.memberAgeUs) continue;
            } else {
                // a region is joined on its own orientation, so a stray pixel cannot pull in a region at a corner
                SupportRegion r = d.pool.get(lab);
                if (lab != lastLab) {
                    lastLab = lab;
                    lastOk = accepts(d, r, c2, s2);
                }
                if (!lastOk || (d.oneAxis && r.count >= d.minSupport)) continue;
                if (best == null || r.id < best.id) best = r;
            }
            cand[nc] = q;
            ck[nc++] = k;
        }
        join(d, idx, x, y, tUs, nc, best);
    }

    /**
     * True when b's centroid lies within {@code mergeDistancePx} of the line through a's centroid
     * along a's mean orientation. Two established regions touching through a pixel are merged only
     * then: the level-line angle follows the motion's wavefront, so at the ends of a moving bar
     * the pixels of its short sides carry the long sides' angle and would otherwise join both long
     * sides into one region.
     */
    static boolean onOneLine(ElisedDetector d, SupportRegion a, SupportRegion b) {
        double len = Math.sqrt(a.cos2Sum * a.cos2Sum + a.sin2Sum * a.sin2Sum);
        if (len == 0) return true;
        double c = a.cos2Sum / len, s = a.sin2Sum / len;
        double ux = Math.sqrt(Math.max(0, (1 + c) / 2)), uy = Math.copySign(Math.sqrt(Math.max(0, (1 - c) / 2)), s);
        double dx = (b.ox + b.m10 / b.m00) - (a.ox + a.m10 / a.m00);
        double dy = (b.oy + b.m01 / b.m00) - (a.oy + a.m01 / a.m00);
        return Math.abs(-dx * uy + dy * ux) <= d.mergeDistancePx;
    }
}
