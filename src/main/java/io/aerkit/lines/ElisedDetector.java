package io.aerkit.lines;

/**
 * ELiSeD (Brändli et al. 2016), the per-event algorithm, independent of the pipeline: timestamp
 * surfaces → Sobel level-line angle → count-based event buffer → level-line pixel map →
 * clustering into support regions with incremental moments → width split → segment fit.
 *
 * <p>Per event ({@link #addEvent}): the event stamps its polarity's surface, enters the buffer
 * (evicting the oldest event: a pixel with no buffered event left loses its angle and leaves its
 * region), leaves its old region, and gets the level-line angle ω of its surface. Its 8
 * neighbours are candidates when they are buffered and either unassigned with an angle within ρ
 * of ω, or in a region whose mean angle is within ρ of ω. The pixel and the candidates join the
 * oldest candidate region (other candidate regions merge into it); with no region among the
 * candidates, at least {@code minNeighbours} of them found a new one.
 *
 * <p>Unlike the paper, which splits after each packet, wide regions are split at the snapshot
 * times ({@link #snapshot}), which are event times: the result does not depend on how the stream
 * is cut into packets.
 *
 * <p>Not thread-safe. No allocation per event (the region pool grows only to the largest number of
 * regions alive at once).
 */
public final class ElisedDetector {
    /** Receives the segments of a snapshot. */
    public interface SegmentSink {
        void segment(SupportRegion region, double x1, double y1, double x2, double y2);
    }

    private final int width;
    private final int height;
    private final TimestampSurface surface;
    private final EventRingBuffer buffer;
    private final LevelLineMap map;
    private final SupportPool pool = new SupportPool();
    private final SegmentFitter fitter = new SegmentFitter();
    private final int[] candidates = new int[8];
    private final int[] candX = new int[8];
    private final int[] candY = new int[8];
    private final int[] scratch;

    private double cos2Tolerance = Math.cos(2 * Math.toRadians(22.5));
    private int sobelSize = 3;
    private long maxAgeUs = 40_000;
    private int minNeighbours = 2;
    private int minSupport = 10;
    private double widthToSplitPx = 4;
    private boolean compensated = true;
    private double mergeDistancePx = 3.5;
    private double mergeGapPx = 6;
    private boolean guardedMerges = true;
    /** Per region slot: the last fit's endpoints, for the collinear merge. */
    private double[] fits = new double[4 * 64];
    private int[] emitOrder = new int[64];

    public ElisedDetector(int width, int height, int bufferSize) {
        this.width = width;
        this.height = height;
        surface = new TimestampSurface(width, height);
        buffer = new EventRingBuffer(bufferSize);
        map = new LevelLineMap(width, height);
        scratch = new int[width * height];
    }

    public void setToleranceDeg(double deg) { cos2Tolerance = Math.cos(2 * Math.toRadians(deg)); }
    public void setSobelSize(int size) {
        if (size != 3 && size != 5) throw new IllegalArgumentException("Sobel size must be 3 or 5, got " + size);
        sobelSize = size;
    }
    public void setMaxAgeUs(long us) { maxAgeUs = us; }
    public void setMinNeighbours(int n) { minNeighbours = n; }
    public void setMinSupport(int n) { minSupport = n; }
    public void setWidthToSplitPx(double px) { widthToSplitPx = px; }
    /** Collinear regions merge when each one's endpoints are this close to the other's line (jAER maxDistance). */
    public void setMergeDistancePx(double px) { mergeDistancePx = px; }
    /** ... and the gap between them along the line is at most this (0 disables merging). */
    public void setMergeGapPx(double px) { mergeGapPx = px; }
    /**
     * True (aerkit): established regions merge through a touching pixel only when on one line,
     * and collinear regions are merged at snapshots; false: the paper's clustering.
     */
    public void setGuardedMerges(boolean g) { guardedMerges = g; }
    /** True: lag-compensated segment fit; false: the paper's plain moment fit. */
    public void setCompensated(boolean c) { compensated = c; }

    public int bufferSize() { return buffer.capacity(); }
    public SupportPool regions() { return pool; }
    public LevelLineMap pixelMap() { return map; }
    public TimestampSurface surface() { return surface; }

    /** Back to the state after construction (parameters kept). */
    public void clear() {
        surface.clear();
        buffer.clear();
        map.clear();
        pool.clear();
    }

    /** Processes one event; (x, y) must be inside the sensor. */
    public void addEvent(long tUs, int x, int y, boolean on) {
        int idx = y * width + x;
        LevelLineMap m = map;
        surface.update(x, y, on, tUs);
        int ev = buffer.push(idx, tUs);
        if (ev >= 0) {
            int st = m.state[ev] - LevelLineMap.COUNT_ONE;
            if (st < LevelLineMap.COUNT_ONE) {
                if (m.label[ev] != LevelLineMap.NONE) detach(ev, tUs);
                st &= ~LevelLineMap.HAS_ANGLE;
            }
            m.state[ev] = st;
        }
        int pol = on ? LevelLineMap.POLARITY : 0;
        int state = m.state[idx] + LevelLineMap.COUNT_ONE;
        m.state[idx] = state;
        float[] o = m.orient;
        int oi = 4 * idx;
        boolean gradient = surface.gradient(x, y, on, tUs, maxAgeUs, sobelSize) != 0;
        double gx = surface.gx(), gy = surface.gy();
        double r2 = gx * gx + gy * gy;
        int lab = m.label[idx];
        if (lab != LevelLineMap.NONE) {
            SupportRegion r = pool.get(lab);
            if (gradient && r2 > 0 && (!guardedMerges || (state & LevelLineMap.POLARITY) == pol)) {
                // fast path: a member fires again with an orientation its region still accepts
                float inv = (float) (1 / r2);
                float fx = (float) gx, fy = (float) gy;
                float c2 = (fy * fy - fx * fx) * inv, s2 = -2 * fx * fy * inv;
                if (accepts(r, c2, s2)) {
                    float w = compensated ? weight(tUs, r2) : 1f;
                    r.retime(x, y, m.timeUs[idx], tUs, c2 - o[oi], s2 - o[oi + 1], o[oi + 2], w);
                    m.timeUs[idx] = tUs;
                    o[oi] = c2;
                    o[oi + 1] = s2;
                    o[oi + 2] = w;
                    if (r.needsRecompute()) r.recompute(m);
                    return;
                }
            }
            detach(idx, x, y, tUs);
        }
        m.timeUs[idx] = tUs;
        m.state[idx] = (state & ~(LevelLineMap.POLARITY | LevelLineMap.HAS_ANGLE)) | pol;
        if (!gradient || !m.setAngleFromGradient(idx, gx, gy)) return;
        o[oi + 2] = compensated ? weight(tUs, r2) : 1f;
        cluster(idx, x, y, tUs);
    }

    /**
     * The compensated fit's pixel weight: the edge's slowness |∇T| (µs/px) over the buffer's time
     * span, at most 1. Where an edge moves fast, the buffer holds a wide smear of its pixels (about
     * speed × span of them across the edge); where it moves slowly (near the centre of a rotation)
     * only one. Weighting each pixel by 1 / max(1, speed × span) makes every stretch of the edge
     * count the same in the moments, so the segment's extent (√12·σ along the line) and centre
     * are those of the edge rather than of the smear.
     */
    private float weight(long tUs, double gradient2) {
        long spanUs = tUs - buffer.oldestTimeUs();
        if (spanUs <= 0) return 1f;
        float slowness = (float) Math.sqrt((float) gradient2);
        return Math.max(1e-3f, Math.min(1f, slowness / spanUs));
    }

    /** True when orientation (c2, s2) is within ρ of the region's mean orientation. */
    private boolean accepts(SupportRegion r, float c2, float s2) {
        double cs = r.cos2Sum, ss = r.sin2Sum;
        double dot = c2 * cs + s2 * ss;
        double thr = cos2Tolerance;
        // dot ≥ thr·|mean| without a square root (thr ≥ 0 for ρ ≤ 45°)
        if (thr >= 0) return dot >= 0 && dot * dot >= thr * thr * (cs * cs + ss * ss);
        return dot >= thr * Math.sqrt(cs * cs + ss * ss);
    }

    private void cluster(int idx, int x, int y, long tUs) {
        LevelLineMap m = map;
        float[] o = m.orient;
        float c2 = o[4 * idx], s2 = o[4 * idx + 1];
        // a neighbour needs buffered events and an angle; aerkit: also the event's polarity
        int mask = guardedMerges ? LevelLineMap.HAS_ANGLE | LevelLineMap.POLARITY : LevelLineMap.HAS_ANGLE;
        int want = LevelLineMap.HAS_ANGLE | (m.state[idx] & mask & LevelLineMap.POLARITY);
        double thr = cos2Tolerance;
        int nc = 0;
        SupportRegion best = null;
        int lastLab = LevelLineMap.NONE;
        boolean lastOk = false;
        int x0 = x > 0 ? -1 : 0, x1 = x < width - 1 ? 1 : 0;
        int y0 = y > 0 ? -1 : 0, y1 = y < height - 1 ? 1 : 0;
        for (int dy = y0; dy <= y1; dy++) {
            for (int dx = x0; dx <= x1; dx++) {
                if ((dx | dy) == 0) continue;
                int q = idx + dy * width + dx;
                int st = m.state[q];
                if (st < LevelLineMap.COUNT_ONE || (st & mask) != want) continue;
                int lab = m.label[q];
                if (lab == LevelLineMap.NONE) {
                    if (c2 * o[4 * q] + s2 * o[4 * q + 1] < thr) continue;
                } else {
                    // a region is joined on its own orientation, so a stray pixel cannot pull in a region at a corner
                    SupportRegion r = pool.get(lab);
                    if (lab != lastLab) {
                        lastLab = lab;
                        lastOk = accepts(r, c2, s2);
                    }
                    if (!lastOk) continue;
                    if (best == null || r.id < best.id) best = r;
                }
                candX[nc] = x + dx;
                candY[nc] = y + dy;
                candidates[nc++] = q;
            }
        }
        if (best == null) {
            if (nc < minNeighbours) return;
            best = pool.create(tUs, x, y);
        }
        for (int i = 0; i < nc; i++) {
            int q = candidates[i];
            int lab = m.label[q];
            if (lab == best.index) continue;
            if (lab == LevelLineMap.NONE) {
                attach(q, candX[i], candY[i], best);
            } else {
                SupportRegion other = pool.get(lab);
                if (guardedMerges && best.count >= minSupport && other.count >= minSupport && !onOneLine(best, other)) continue;
                best = merge(best, other, tUs);
            }
        }
        attach(idx, x, y, best);
    }

    /**
     * True when b's centroid lies within {@code mergeDistancePx} of the line through a's centroid
     * along a's mean orientation. Two established regions touching through a pixel are merged only
     * then: the level-line angle follows the motion's wavefront, so at the ends of a moving bar
     * the pixels of its short sides carry the long sides' angle and would otherwise join both long
     * sides into one region.
     */
    private boolean onOneLine(SupportRegion a, SupportRegion b) {
        double len = Math.sqrt(a.cos2Sum * a.cos2Sum + a.sin2Sum * a.sin2Sum);
        if (len == 0) return true;
        double c = a.cos2Sum / len, s = a.sin2Sum / len;
        double ux = Math.sqrt(Math.max(0, (1 + c) / 2)), uy = Math.copySign(Math.sqrt(Math.max(0, (1 - c) / 2)), s);
        double dx = (b.ox + b.m10 / b.m00) - (a.ox + a.m10 / a.m00);
        double dy = (b.oy + b.m01 / b.m00) - (a.oy + a.m01 / a.m00);
        return Math.abs(-dx * uy + dy * ux) <= mergeDistancePx;
    }

    private void attach(int p, SupportRegion r) {
        int y = p / width;
        attach(p, p - y * width, y, r);
    }

    /** Adds pixel p = (x, y) to r (coordinates passed in: the division is costly per event). */
    private void attach(int p, int x, int y, SupportRegion r) {
        LevelLineMap m = map;
        m.label[p] = r.index;
        m.prev[p] = LevelLineMap.NONE;
        m.next[p] = r.head;
        if (r.head != LevelLineMap.NONE) m.prev[r.head] = p;
        r.head = p;
        long t = m.timeUs[p];
        r.accumulate(x, y, t, m.orient[4 * p], m.orient[4 * p + 1], m.orient[4 * p + 2], 1);
        if (t > r.lastUs) r.lastUs = t;
        if (r.needsRecompute()) r.recompute(m);
    }

    private void detach(int p, long tUs) {
        int y = p / width;
        detach(p, p - y * width, y, tUs);
    }

    private void detach(int p, int x, int y, long tUs) {
        LevelLineMap m = map;
        SupportRegion r = pool.get(m.label[p]);
        r.accumulate(x, y, m.timeUs[p], m.orient[4 * p], m.orient[4 * p + 1], m.orient[4 * p + 2], -1);
        int pr = m.prev[p], nx = m.next[p];
        if (pr != LevelLineMap.NONE) m.next[pr] = nx; else r.head = nx;
        if (nx != LevelLineMap.NONE) m.prev[nx] = pr;
        m.label[p] = LevelLineMap.NONE;
        m.next[p] = m.prev[p] = LevelLineMap.NONE;
        if (r.count == 0) pool.kill(r, tUs);
        else if (r.needsRecompute()) r.recompute(m);
    }

    /** Merges two regions; the survivor holds the pixels and the older id and birth time. */
    private SupportRegion merge(SupportRegion a, SupportRegion b, long tUs) {
        SupportRegion big = a.count >= b.count ? a : b;
        SupportRegion small = big == a ? b : a;
        long id = Math.min(a.id, b.id);
        long birth = Math.min(a.birthUs, b.birthUs);
        int p = small.head;
        while (p != LevelLineMap.NONE) {
            int nx = map.next[p];
            detach(p, tUs);
            attach(p, big);
            p = nx;
        }
        big.id = id;
        big.birthUs = birth;
        return big;
    }

    /**
     * Splits every region wider than {@code widthToSplitPx} along its fitted line (the part with
     * fewer pixels gets a new id), merges collinear neighbouring regions (the older id survives),
     * then reports every region with at least {@code minSupport} pixels, fitted for time
     * {@code tUs}, in order of id ({@code sink} null: split and merge only).
     */
    public void snapshot(long tUs, SegmentSink sink) {
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.size() < Math.max(3, minNeighbours + 1) || !fit(r, tUs)) continue;
            if (fitter.widthPx > widthToSplitPx) split(r, tUs);
        }
        if (guardedMerges && mergeGapPx > 0) mergeCollinear(tUs);
        if (sink == null) return;
        int n = 0;
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.size() < minSupport) continue;
            if (n == emitOrder.length) emitOrder = java.util.Arrays.copyOf(emitOrder, 2 * n);
            // insertion by id: a snapshot holds few segments, and this allocates nothing
            int j = n++;
            while (j > 0 && pool.get(emitOrder[j - 1]).id > r.id) { emitOrder[j] = emitOrder[j - 1]; j--; }
            emitOrder[j] = r.index;
        }
        for (int i = 0; i < n; i++) {
            SupportRegion r = pool.get(emitOrder[i]);
            if (fit(r, tUs)) sink.segment(r, fitter.x1, fitter.y1, fitter.x2, fitter.y2);
        }
    }

    /**
     * Merges pairs of reported-size regions whose segments lie on one line: angle within ρ, both
     * endpoints of each within {@code mergeDistancePx} of the other's line, and a gap along the
     * line of at most {@code mergeGapPx}. This joins what one edge splits into where it hardly
     * moves (the middle of a bar rotating about its centre fires no events), so an edge keeps
     * one segment and one id.
     */
    private void mergeCollinear(long tUs) {
        boolean merged = true;
        while (merged) {
            merged = false;
            int n = pool.activeCount();
            for (int i = 0; i < n; i++) {
                SupportRegion r = pool.active(i);
                int k = 4 * r.index;
                if (k + 4 > fits.length) fits = java.util.Arrays.copyOf(fits, Math.max(2 * fits.length, k + 4));
                if (r.size() < minSupport || !fit(r, tUs)) { fits[k] = Double.NaN; continue; }
                fits[k] = fitter.x1; fits[k + 1] = fitter.y1; fits[k + 2] = fitter.x2; fits[k + 3] = fitter.y2;
            }
            outer:
            for (int i = 0; i < n; i++) {
                SupportRegion a = pool.active(i);
                if (Double.isNaN(fits[4 * a.index])) continue;
                for (int j = i + 1; j < n; j++) {
                    SupportRegion b = pool.active(j);
                    if (Double.isNaN(fits[4 * b.index]) || !collinear(4 * a.index, 4 * b.index)) continue;
                    merge(a, b, tUs);
                    merged = true;
                    break outer;
                }
            }
        }
    }

    private boolean collinear(int a, int b) {
        double[] f = fits;
        double ax = f[a + 2] - f[a], ay = f[a + 3] - f[a + 1], la = Math.hypot(ax, ay);
        double bx = f[b + 2] - f[b], by = f[b + 3] - f[b + 1], lb = Math.hypot(bx, by);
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

    private boolean fit(SupportRegion r, long tUs) {
        return compensated ? fitter.fitCompensated(r, tUs) : fitter.fitPlain(r);
    }

    /** Moves the members on the smaller side of the last fitted model into a new region. */
    private void split(SupportRegion r, long tUs) {
        LevelLineMap m = map;
        int neg = 0, pos = 0;
        for (int p = r.head; p != LevelLineMap.NONE; p = m.next[p]) {
            if (fitter.residual(p % width, p / width, m.timeUs[p]) < 0) scratch[neg++] = p; else pos++;
        }
        if (neg == 0 || pos == 0) return;
        int k = 0;
        if (neg > pos) {
            for (int p = r.head; p != LevelLineMap.NONE; p = m.next[p]) {
                if (fitter.residual(p % width, p / width, m.timeUs[p]) >= 0) scratch[k++] = p;
            }
        } else {
            k = neg;
        }
        int first = scratch[0];
        SupportRegion fresh = pool.create(tUs, first % width, first / width);
        fresh.lastUs = Long.MIN_VALUE;
        for (int i = 0; i < k; i++) {
            detach(scratch[i], tUs);
            attach(scratch[i], fresh);
        }
    }

    /** The segment fitter (its fields hold the last fit). */
    SegmentFitter fitter() { return fitter; }
}
