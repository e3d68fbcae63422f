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
    private final int[] scratch;

    private double cos2Tolerance = Math.cos(2 * Math.toRadians(22.5));
    private int sobelSize = 3;
    private long maxAgeUs = 40_000;
    private int minNeighbours = 2;
    private int minSupport = 10;
    private double widthToSplitPx = 15;
    private boolean compensated = true;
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
        if (ev >= 0 && --m.count[ev] == 0) {
            detach(ev, tUs);
            m.hasAngle[ev] = false;
        }
        m.count[idx]++;
        if (m.label[idx] != LevelLineMap.NONE) detach(idx, tUs);
        m.timeUs[idx] = tUs;
        if (surface.gradient(x, y, on, tUs, maxAgeUs, sobelSize) == 0
                || !m.setAngleFromGradient(idx, surface.gx(), surface.gy())) {
            return;
        }
        cluster(idx, x, y, tUs);
    }

    private void cluster(int idx, int x, int y, long tUs) {
        LevelLineMap m = map;
        float c2 = m.cos2[idx], s2 = m.sin2[idx];
        double thr = cos2Tolerance;
        int nc = 0;
        SupportRegion best = null;
        int x0 = x > 0 ? -1 : 0, x1 = x < width - 1 ? 1 : 0;
        int y0 = y > 0 ? -1 : 0, y1 = y < height - 1 ? 1 : 0;
        for (int dy = y0; dy <= y1; dy++) {
            for (int dx = x0; dx <= x1; dx++) {
                if ((dx | dy) == 0) continue;
                int q = idx + dy * width + dx;
                if (m.count[q] == 0 || !m.hasAngle[q]) continue;
                int lab = m.label[q];
                if (lab == LevelLineMap.NONE) {
                    if (c2 * m.cos2[q] + s2 * m.sin2[q] < thr) continue;
                } else {
                    // a region is joined on its own orientation, so a stray pixel cannot pull in a region at a corner
                    SupportRegion r = pool.get(lab);
                    double dot = c2 * r.cos2Sum + s2 * r.sin2Sum;
                    if (dot < thr * Math.sqrt(r.cos2Sum * r.cos2Sum + r.sin2Sum * r.sin2Sum)) continue;
                    if (best == null || r.id < best.id) best = r;
                }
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
            if (lab == LevelLineMap.NONE) attach(q, best);
            else best = merge(best, pool.get(lab), tUs);
        }
        attach(idx, best);
    }

    private void attach(int p, SupportRegion r) {
        LevelLineMap m = map;
        m.label[p] = r.index;
        m.prev[p] = LevelLineMap.NONE;
        m.next[p] = r.head;
        if (r.head != LevelLineMap.NONE) m.prev[r.head] = p;
        r.head = p;
        long t = m.timeUs[p];
        r.accumulate(p % width, p / width, t, m.cos2[p], m.sin2[p], 1);
        if (t > r.lastUs) r.lastUs = t;
        if (r.needsRecompute()) r.recompute(m);
    }

    private void detach(int p, long tUs) {
        LevelLineMap m = map;
        SupportRegion r = pool.get(m.label[p]);
        r.accumulate(p % width, p / width, m.timeUs[p], m.cos2[p], m.sin2[p], -1);
        int pr = m.prev[p], nx = m.next[p];
        if (pr != LevelLineMap.NONE) m.next[pr] = nx; else r.head = nx;
        if (nx != LevelLineMap.NONE) m.prev[nx] = pr;
        m.label[p] = LevelLineMap.NONE;
        m.next[p] = m.prev[p] = LevelLineMap.NONE;
        if (r.m00 == 0) pool.kill(r, tUs);
        else if (r.needsRecompute()) r.recompute(m);
    }

    /** Merges two regions; the survivor holds the pixels and the older id and birth time. */
    private SupportRegion merge(SupportRegion a, SupportRegion b, long tUs) {
        SupportRegion big = a.m00 >= b.m00 ? a : b;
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
     * fewer pixels gets a new id), then reports every region with at least {@code minSupport}
     * pixels, fitted for time {@code tUs}, in order of id ({@code sink} null: split only).
     */
    public void snapshot(long tUs, SegmentSink sink) {
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.size() < Math.max(3, minNeighbours + 1) || !fit(r, tUs)) continue;
            if (fitter.widthPx > widthToSplitPx) split(r, tUs);
        }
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
