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
    private final SupportPool pool;
    private final SegmentFitter fitter = new SegmentFitter();
    private final int[] candidates = new int[8];
    /** Of each candidate: its index k into NDX, NDY (its offset from the pixel). */
    private final int[] candK = new int[8];
    private final WidthSplit widthSplit;
    private final CollinearMerge collinearMerge;

    // the settings (defaults: ElisedConfig, set in the constructor)
    private double cos2Tolerance;
    private int sobelSize;
    private long maxAgeUs;
    private int minNeighbours;
    private int minSupport;
    private double widthToSplitPx;
    private boolean compensated;
    private double mergeDistancePx;
    private double mergeGapPx;
    private boolean guardedMerges;
    private int[] emitOrder = new int[64];
    /** Members with a pending re-firing (see {@link #flush}); a pixel appears at most once while pending. */
    private final int[] dirty;
    private int dirtyCount;
    /** Changes with the parameters of the width check, so that every region is checked again. */
    private int splitStamp;

    /** A detector with {@link ElisedConfig}'s defaults and a buffer of {@code bufferSize} events. */
    public ElisedDetector(int width, int height, int bufferSize) {
        this(width, height, bufferSize, new ElisedConfig());
    }

    /** A detector with the settings of {@code config} (its buffer size included). */
    public ElisedDetector(int width, int height, ElisedConfig config) {
        this(width, height, config.bufferSize, config);
    }

    private ElisedDetector(int width, int height, int bufferSize, ElisedConfig config) {
        this.width = width;
        this.height = height;
        surface = new TimestampSurface(width, height);
        buffer = new EventRingBuffer(bufferSize);
        map = new LevelLineMap(width, height);
        dirty = new int[Math.max(1024, Math.min(width * height, 1 << 16))];
        pool = new SupportPool(map);
        for (int k = 0; k < 8; k++) nOffset[k] = NDX[k] + NDY[k] * width;
        widthSplit = new WidthSplit(map);
        collinearMerge = new CollinearMerge(new CollinearMerge.Fit() {
            @Override public boolean fit(SupportRegion r, long tUs) { return ElisedDetector.this.fit(r, tUs); }
            @Override public SegmentFitter fitter() { return fitter; }
        });
        configure(config);
        splitStamp = 0;
    }

    /** Applies every setting of {@code config} but the buffer size (which needs a new detector). */
    public void configure(ElisedConfig config) {
        setToleranceDeg(config.toleranceDeg);
        setSobelSize(config.sobelSize);
        setMaxAgeUs(config.maxAgeUs);
        setMinNeighbours(config.minNeighbours);
        setMinSupport(config.minSupport);
        setWidthToSplitPx(config.widthToSplitPx);
        setGuardedMerges(config.guardedMerges);
        setCompensated(config.compensated);
        setMergeDistancePx(config.mergeDistancePx);
        setMergeGapPx(config.mergeGapPx);
    }

    public void setToleranceDeg(double deg) { cos2Tolerance = StrictMath.cos(2 * Math.toRadians(deg)); }
    public void setSobelSize(int size) {
        if (size != 3 && size != 5) throw new IllegalArgumentException("Sobel size must be 3 or 5, got " + size);
        sobelSize = size;
    }
    public void setMaxAgeUs(long us) { maxAgeUs = us; }
    public void setMinNeighbours(int n) {
        if (n != minNeighbours) splitStamp++;
        minNeighbours = n;
    }
    public void setMinSupport(int n) { minSupport = n; }
    public void setWidthToSplitPx(double px) {
        if (px != widthToSplitPx) splitStamp++;
        widthToSplitPx = px;
    }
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
    public void setCompensated(boolean c) {
        if (c != compensated) splitStamp++;
        compensated = c;
    }

    public int bufferSize() { return buffer.capacity(); }
    public SupportPool regions() { return pool; }
    public LevelLineMap pixelMap() { return map; }
    /**
     * The detector's timestamp surfaces (their stamps; with the 3×3 kernel the detector takes the
     * Sobel in its own loop, so the surface's last-gradient accessors such as {@code gx()} do not
     * describe its events).
     */
    public TimestampSurface surface() { return surface; }

    /** Back to the state after construction (parameters kept). */
    public void clear() {
        surface.clear();
        buffer.clear();
        map.clear();
        pool.clear();
        dirtyCount = 0;
    }

    /**
     * Processes one event through the surface's and the buffer's own methods ({@link #addOne});
     * (x, y) must be inside the sensor (an IllegalArgumentException names the event otherwise; a
     * packet's events outside go to {@link #addRun}, which skips and counts them).
     */
    public void addEvent(long tUs, int x, int y, boolean on) {
        if (x < 0 || y < 0 || x >= width || y >= height)
            throw new IllegalArgumentException("event at (" + x + ", " + y + ") outside the " + width + "×" + height + " sensor");
        addOne(tUs, x, y, on);
    }

    /** Events outside the sensor skipped by the last {@link #addRun}. */
    int runOutside;

    /**
     * Processes events {@code from, to} of a packet's arrays (x, y unsigned) up to the first one
     * at or after {@code limitUs}, and returns its index ({@code to} when none is). Events outside
     * the sensor are skipped and counted in {@link #runOutside}. The loop over events lives here,
     * not in the caller, so the per-event path is one compiled unit: a call per event cost its
     * own time and made the JIT spill and reload the loop's state around it. It does what
     * {@link #addOne} does (for the 3×3 kernel, with the surfaces, the buffer and the Sobel in
     * locals), in the same order: a change to either belongs in both.
     */
    int addRun(long[] ts, short[] xs, short[] ys, byte[] ps, int from, int to, long limitUs) {
        int outside = 0;
        int i = from;
        if (sobelSize != 3) {
            for (; i < to; i++) {
                long tUs = ts[i];
                if (tUs >= limitUs) break;
                int x = xs[i] & 0xFFFF, y = ys[i] & 0xFFFF;
                if (x >= width || y >= height) outside++;
                else addOne(tUs, x, y, ps[i] != 0);
            }
            runOutside = outside;
            return i;
        }
        final int w = width, h = height;
        final LevelLineMap m = map;
        final int[] cell = m.cell;
        final TimestampSurface sf = surface;
        final EventRingBuffer buf = buffer;
        final SupportPool pl = pool;
        final long maxAge = maxAgeUs;
        final boolean guarded = guardedMerges, comp = compensated;
        // the surfaces in locals: the stamp and the 3×3 Sobel below work on them directly (one
        // array, the polarities interleaved: TimestampSurface.us)
        final int[] s = sf.us;
        final int sst = sf.stride, row = 2 * sst;
        long epoch = sf.epochUs;
        // the ring buffer in locals too (EventRingBuffer.push), written back on return (its
        // evictedTimeUs is not kept: nothing reads it of the detector's buffer; an exception out
        // of this loop, which only running out of memory could cause, leaves the buffer's head
        // and size behind its slots)
        final int[] rpix = buf.pixel;
        final long[] rtime = buf.timeUs;
        final int cap = rpix.length;
        int head = buf.head, size = buf.size;
        for (; i < to; i++) {
            // all four loaded before the first exit, so that the JIT checks their bounds once per run
            long tUs = ts[i];
            int x = xs[i] & 0xFFFF;
            int y = ys[i] & 0xFFFF;
            boolean on = ps[i] != 0;
            if (tUs >= limitUs) break;
            if (x >= w || y >= h) {
                outside++;
                continue;
            }
            int idx = y * w + x;
            // the stamp (TimestampSurface.update), in epoch-relative time
            int sc = TimestampSurface.index(sst, x, y, on);
            long rel = tUs - epoch;
            if (rel >= TimestampSurface.RANGE || rel <= -TimestampSurface.RANGE) {
                sf.update(x, y, on, tUs);
                epoch = sf.epochUs;
                rel = tUs - epoch;
            } else {
                s[sc] = (int) rel;
            }
            // the push (EventRingBuffer.push): into a full buffer at the evicted slot
            int ev;
            if (size == cap) {
                ev = rpix[head];
                rpix[head] = idx;
                rtime[head] = tUs;
                head = head + 1 == cap ? 0 : head + 1;
            } else {
                ev = -1;
                int slot = head + size;
                if (slot >= cap) slot -= cap;
                rpix[slot] = idx;
                rtime[slot] = tUs;
                size++;
            }
            if (ev >= 0) {
                int ec = LevelLineMap.CELL * ev;
                int st = cell[ec] - LevelLineMap.COUNT_ONE;
                // gone: -1 when that was the pixel's last buffered event (it loses its angle and
                // leaves its region), else 0; one branch, taken only for a member that leaves
                // (whether a pixel's last event went is data, badly predicted as a branch)
                int gone = (st - LevelLineMap.COUNT_ONE) >> 31;
                if ((gone & ~cell[ec + LevelLineMap.LABEL]) < 0) pl.detach(ev, tUs);
                cell[ec] = st & ~(gone & (LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY));
            }
            // one cell holds all of the pixel's state the per-event path needs (LevelLineMap.cell)
            int c = LevelLineMap.CELL * idx;
            int pol = on ? LevelLineMap.POLARITY : 0;
            int state = cell[c] + LevelLineMap.COUNT_ONE;
            cell[c] = state;
            // TimestampSurface's 3×3 Sobel (gradient3) with every partial sum in a local:
            // u = rel − t, the tap's age; it counts when 0 ≤ u ≤ maxAge (q = 0, else −1); u & ~q
            // is then the age, else 0, and the tap's term w·(t − rel) is −w·(u & ~q). The norms
            // (Σ w·dx over the taps that count, per axis) are packed in one long, x in the low
            // 16 bits and y above: all taps' less those that do not count. Fewer values alive
            // than a sum per axis and tap kind.
            long u, q, e, sx, sy, off;
            u = rel - s[sc - row - 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx = e; sy = e; off = q & 0x10001;
            u = rel - s[sc - row + 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx -= e; sy += e; off += q & 0x10001;
            u = rel - s[sc + row - 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx += e; sy -= e; off += q & 0x10001;
            u = rel - s[sc + row + 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx -= e; sy -= e; off += q & 0x10001;
            u = rel - s[sc - 2]; q = (u | (maxAge - u)) >> 63; sx += 2 * (u & ~q); off += q & 2;
            u = rel - s[sc + 2]; q = (u | (maxAge - u)) >> 63; sx -= 2 * (u & ~q); off += q & 2;
            u = rel - s[sc - row]; q = (u | (maxAge - u)) >> 63; sy += 2 * (u & ~q); off += q & 0x20000;
            u = rel - s[sc + row]; q = (u | (maxAge - u)) >> 63; sy -= 2 * (u & ~q); off += q & 0x20000;
            long used = 0x80008 - off;
            long nx = used & 0xFFFF, ny = used >>> 16;
            if (nx <= 0) nx = 1;
            if (ny <= 0) ny = 1;
            boolean gradient = (sx | sy) != 0;
            // the gradient times an integer scale: the orientation needs no division, the weight one
            double gx = sx * ny, gy = sy * nx;
            long scale = nx * ny;
            double r2 = gx * gx + gy * gy;
            int lab = cell[c + LevelLineMap.LABEL];
            if (lab != LevelLineMap.NONE) {
                SupportRegion r = pl.get(lab);
                if (gradient && r2 > 0 && (!guarded || (state & LevelLineMap.POLARITY) == pol)) {
                    // a member fires again with an orientation its region still accepts
                    float inv = (float) (1 / r2);
                    float fx = (float) gx, fy = (float) gy;
                    float c2 = (fy * fy - fx * fx) * inv, s2 = -2 * fx * fy * inv;
                    if (accepts(r, c2, s2)) {
                        int pw = comp ? weightBits(tUs - rtime[head], r2, scale) : ONE_BITS;
                        int dc = refire(r, cell, c, idx, tUs, state, c2, s2, pw, dirty, dirtyCount);
                        dirtyCount = dc;
                        if (dc == dirty.length) flush();
                        continue;
                    }
                }
            } else if (!gradient) {
                m.setTime(idx, tUs);
                cell[c] = (state & ~(LevelLineMap.POLARITY | LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY)) | pol;
                continue;
            }
            tail(idx, tUs, lab, state, pol, gx, gy, scale, rtime[head]);
        }
        buf.head = head;
        buf.size = size;
        runOutside = outside;
        return i;
    }

    /**
     * A member fired again with orientation (c2, s2), which its region r accepts, and pending
     * weight bits pw: the orientation sums are updated now (the clustering test reads them per
     * event), the time and weight moments only at the next flush (see {@link #flush}). Returns
     * the pending list's new length dc; the list is full when it reaches its capacity.
     */
    private static int refire(SupportRegion r, int[] cell, int c, int idx, long tUs, int state, float c2, float s2,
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
     * for the 5×5 kernel and single events ({@link #addRun} repeats it for the 3×3 kernel).
     */
    private void addOne(long tUs, int x, int y, boolean on) {
        final int[] cell = map.cell;
        int idx = y * width + x;
        surface.update(x, y, on, tUs);
        int ev = buffer.push(idx, tUs);
        if (ev >= 0) {
            int ec = LevelLineMap.CELL * ev;
            int st = cell[ec] - LevelLineMap.COUNT_ONE;
            // -1 when that was the pixel's last buffered event: it loses its angle and leaves its region
            int gone = (st - LevelLineMap.COUNT_ONE) >> 31;
            if ((gone & ~cell[ec + LevelLineMap.LABEL]) < 0) pool.detach(ev, tUs);
            cell[ec] = st & ~(gone & (LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY));
        }
        int c = LevelLineMap.CELL * idx;
        int pol = on ? LevelLineMap.POLARITY : 0;
        int state = cell[c] + LevelLineMap.COUNT_ONE;
        cell[c] = state;
        surface.gradient(x, y, on, tUs, maxAgeUs, sobelSize);
        double gx = surface.scaledGx(), gy = surface.scaledGy();
        long scale = surface.gradientScale();
        double r2 = gx * gx + gy * gy;
        int lab = cell[c + LevelLineMap.LABEL];
        // the gradient is non-zero exactly when r2 > 0 (gx, gy are integers times at least 1)
        if (lab != LevelLineMap.NONE && r2 > 0
                && (!guardedMerges || (state & LevelLineMap.POLARITY) == pol)) {
            float inv = (float) (1 / r2);
            float fx = (float) gx, fy = (float) gy;
            float c2 = (fy * fy - fx * fx) * inv, s2 = -2 * fx * fy * inv;
            SupportRegion r = pool.get(lab);
            if (accepts(r, c2, s2)) {
                int pw = compensated ? weightBits(tUs - buffer.oldestTimeUs(), r2, scale) : ONE_BITS;
                dirtyCount = refire(r, cell, c, idx, tUs, state, c2, s2, pw, dirty, dirtyCount);
                if (dirtyCount == dirty.length) flush();
                return;
            }
        }
        tail(idx, tUs, lab, state, pol, gx, gy, scale, buffer.oldestTimeUs());
    }

    /**
     * The end of an event at pixel idx that is no accepted member (its region label lab, its
     * state after the count's increment, its polarity bit pol, its scaled gradient; the oldest
     * buffered time after its push): it leaves its region, takes the new polarity and angle,
     * and clusters. Its coordinates are derived here, so that the per-event loop does not keep
     * them for it.
     */
    private void tail(int idx, long tUs, int lab, int state, int pol, double gx, double gy, long scale, long oldestUs) {
        int y = idx / width, x = idx - y * width;
        if (lab != LevelLineMap.NONE) pool.detach(idx, x, y, tUs);
        LevelLineMap m = map;
        int c = LevelLineMap.CELL * idx;
        m.setTime(idx, tUs);
        m.cell[c] = (state & ~(LevelLineMap.POLARITY | LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY)) | pol;
        if (!m.setAngleFromGradient(idx, gx, gy)) return;
        double r2 = gx * gx + gy * gy;
        m.cell[c + LevelLineMap.W] = compensated ? weightBits(tUs - oldestUs, r2, scale) : ONE_BITS;
        cluster(idx, x, y, tUs);
    }

    /**
     * Brings the time and weight moments up to date with the members that fired again since the
     * last flush. A member typically fires several events while an edge crosses it (one per
     * contrast step), each of which used to move its contribution in 18 moment sums; now its
     * latest time and weight are kept in the pixel map and its contribution is moved once, from
     * the time and weight its region holds to the latest ones, here: at every snapshot (the only
     * reader of those moments), when the list is full, and, for one pixel, when it leaves its
     * region. The result is the same sums (up to rounding) at a fraction of the per-event work.
     */
    private void flush() {
        int n = dirtyCount;
        // the re-times run in a loop without calls, which stops at a region due for a recompute
        // (rare) and is resumed after it: a call in the loop made the JIT keep the loop's values
        // on the stack
        for (int i = retimeRun(0, n); i < n; i = retimeRun(i + 1, n)) {
            SupportRegion r = pool.get(map.label(dirty[i]));
            r.recompute(map);
        }
        dirtyCount = 0;
    }

    /**
     * Re-times the pending members dirty[from, to) in order, and returns the index of the first
     * whose region then needs a recompute ({@code to} when none does).
     */
    private int retimeRun(int from, int to) {
        LevelLineMap m = map;
        int[] cell = m.cell;
        long[] accounted = m.accountedUs;
        int[] list = dirty;
        SupportPool pl = pool;
        int w = width;
        for (int i = from; i < to; i++) {
            int p = list[i];
            int c = LevelLineMap.CELL * p;
            int st = cell[c];
            if ((st & LevelLineMap.DIRTY) == 0) continue;
            cell[c] = st & ~LevelLineMap.DIRTY;
            SupportRegion r = pl.get(cell[c + LevelLineMap.LABEL]);
            int y = p / w;
            float newW = Float.intBitsToFloat(cell[c + LevelLineMap.PENDING_W]);
            long t = m.timeUs(p);
            r.retime(p - y * w, y, accounted[p], t, Float.intBitsToFloat(cell[c + LevelLineMap.W]), newW);
            accounted[p] = t;
            cell[c + LevelLineMap.W] = Float.floatToRawIntBits(newW);
            if (r.needsRecompute()) return i;
        }
        return to;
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
    private static int weightBits(long spanUs, double scaledGradient2, long scale) {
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

    private static final int ONE_BITS = Float.floatToRawIntBits(1f);
    private static final int MIN_BITS = Float.floatToRawIntBits(1e-3f);

    /** 1/n for the gradient scales of the 3×3 and 5×5 kernels (products of two tap norms). */
    private static final float[] INV = new float[1025];
    static {
        for (int i = 1; i < INV.length; i++) INV[i] = 1f / i;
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

    /**
     * Test switch: true sends every pixel through {@link #cluster}'s general loop, inner pixels
     * too, instead of {@link #clusterInside} (ElisedPathsTest compares the two to the last bit).
     */
    boolean generalClustering;

    private void cluster(int idx, int x, int y, long tUs) {
        if (!generalClustering && x > 0 && y > 0 && x < width - 1 && y < height - 1) {
            clusterInside(idx, x, y, tUs);
            return;
        }
        LevelLineMap m = map;
        float c2 = m.c2(idx), s2 = m.s2(idx);
        // a neighbour needs buffered events and an angle; aerkit: also the event's polarity
        int mask = guardedMerges ? LevelLineMap.HAS_ANGLE | LevelLineMap.POLARITY : LevelLineMap.HAS_ANGLE;
        int want = LevelLineMap.HAS_ANGLE | (m.state(idx) & mask & LevelLineMap.POLARITY);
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
                int st = m.state(q);
                if (st < LevelLineMap.COUNT_ONE || (st & mask) != want) continue;
                int lab = m.label(q);
                if (lab == LevelLineMap.NONE) {
                    if (c2 * m.c2(q) + s2 * m.s2(q) < thr) continue;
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
                // k of (dx, dy) in the row-by-row order of NDX, NDY (the centre has none)
                int k = 3 * dy + dx + 4;
                candK[nc] = k > 4 ? k - 1 : k;
                candidates[nc++] = q;
            }
        }
        join(idx, x, y, tUs, nc, best);
    }

    /**
     * The end of {@link #cluster}: pixel idx = (x, y) and its nc candidates ({@link #candidates},
     * {@link #candK}) join the oldest candidate region {@code best}, whose other
     * candidate regions merge into it; with none, at least {@code minNeighbours} candidates found
     * a new one.
     */
    private void join(int idx, int x, int y, long tUs, int nc, SupportRegion best) {
        if (best == null) {
            if (nc < minNeighbours) return;
            best = pool.create(tUs, x, y);
        }
        for (int i = 0; i < nc; i++) {
            int q = candidates[i];
            int lab = map.label(q);
            if (lab == best.index) continue;
            if (lab == LevelLineMap.NONE) {
                int k = candK[i];
                pool.attach(q, x + NDX[k], y + NDY[k], best);
            } else {
                SupportRegion other = pool.get(lab);
                if (guardedMerges && best.count >= minSupport && other.count >= minSupport && !onOneLine(best, other)) continue;
                best = pool.merge(best, other, tUs);
            }
        }
        pool.attach(idx, x, y, best);
    }

    /** The 8 neighbours' offsets, dx and dy, in the order {@link #cluster} visits them (row by row). */
    private static final int[] NDX = {-1, 0, 1, -1, 1, -1, 0, 1};
    private static final int[] NDY = {-1, -1, -1, 0, 0, 1, 1, 1};
    /** NDX + NDY·width. */
    private final int[] nOffset = new int[8];

    /**
     * {@link #cluster} for a pixel whose 8 neighbours are all inside the sensor (all but the
     * border): the same candidates in the same order and the same region, with fewer branches
     * (the neighbours without the border's bounds and the centre, and which of them are buffered
     * with the wanted flags as a bit mask computed without a branch, before a loop over those
     * only: these are data, which branches predict badly). It repeats the tests of {@link #cluster}'s loop, a change there belongs
     * here too: one loop over a list of the neighbours inside the sensor, for both, cost 8
     * instructions per event more (docs/performance.md, ELiSeD, seventh look).
     */
    private void clusterInside(int idx, int x, int y, long tUs) {
        final int[] cell = map.cell;
        final int[] off = nOffset, cand = candidates, ck = candK;
        final int c = LevelLineMap.CELL * idx;
        final float c2 = Float.intBitsToFloat(cell[c + LevelLineMap.C2]), s2 = Float.intBitsToFloat(cell[c + LevelLineMap.S2]);
        // a neighbour needs buffered events and an angle; aerkit: also the event's polarity
        final int mask = guardedMerges ? LevelLineMap.HAS_ANGLE | LevelLineMap.POLARITY : LevelLineMap.HAS_ANGLE;
        final int want = LevelLineMap.HAS_ANGLE | (cell[c] & mask & LevelLineMap.POLARITY);
        final double thr = cos2Tolerance;
        int nc = 0;
        SupportRegion best = null;
        int lastLab = LevelLineMap.NONE;
        boolean lastOk = false;
        // first which neighbours are buffered with the wanted flags, a bit each and no branch:
        // the sign of (COUNT_ONE − 1 − st) & (((st & mask) ^ want) − 1) is set when the count is
        // at least 1 and the flags are the wanted ones
        int open = 0;
        for (int k = 0; k < 8; k++) {
            int st = cell[LevelLineMap.CELL * (idx + off[k])];
            open |= (((LevelLineMap.COUNT_ONE - 1 - st) & (((st & mask) ^ want) - 1)) >>> 31) << k;
        }
        // then those, in the same order
        for (; open != 0; open &= open - 1) {
            int k = Integer.numberOfTrailingZeros(open);
            int q = idx + off[k];
            int cq = LevelLineMap.CELL * q;
            int lab = cell[cq + LevelLineMap.LABEL];
            if (lab == LevelLineMap.NONE) {
                if (c2 * Float.intBitsToFloat(cell[cq + LevelLineMap.C2]) + s2 * Float.intBitsToFloat(cell[cq + LevelLineMap.S2]) < thr) continue;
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
            cand[nc] = q;
            ck[nc++] = k;
        }
        join(idx, x, y, tUs, nc, best);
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

    /**
     * Splits every region wider than {@code widthToSplitPx} along its fitted line (the part with
     * fewer pixels gets a new id), merges collinear neighbouring regions (the older id survives),
     * then reports every region with at least {@code minSupport} pixels, fitted for time
     * {@code tUs}, in order of id ({@code sink} null: split and merge only).
     */
    public void snapshot(long tUs, SegmentSink sink) {
        flush();
        int stamp = splitStamp;
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.size() < Math.max(3, minNeighbours + 1)) continue;
            // only regions that changed since their last check: on a real recording most of the
            // hundreds of live regions are small and idle between two snapshots, and fitting all
            // of them every snapshot was most of the time spent
            if (r.checkedVersion == r.version && r.checkedStamp == stamp) continue;
            r.checkedVersion = r.version;
            r.checkedStamp = stamp;
            // exact: a region whose pixels span less than the threshold in every direction cannot
            // be wider (the margin covers rounding)
            if (fitter.widthBoundPx(r) < widthToSplitPx * (1 - 1e-9)) continue;
            // a fresh fit: the split needs the fitter's model, not only the cached endpoints
            if (!fitFresh(r, tUs)) continue;
            if (fitter.widthPx > widthToSplitPx) widthSplit.apply(r, fitter, pool, tUs);
        }
        if (guardedMerges && mergeGapPx > 0) {
            CollinearMerge c = collinearMerge;
            c.cos2Tolerance = cos2Tolerance;
            c.mergeDistancePx = mergeDistancePx;
            c.mergeGapPx = mergeGapPx;
            c.minSupport = minSupport;
            c.apply(pool, tUs);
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

    /**
     * Fits r for tUs into the fitter's endpoints, width and length; the fit of a region that has
     * not changed since it was last fitted for the same time and mode is taken from the region
     * (a snapshot fits a region up to three times: width check, collinear merge, output).
     * {@link SegmentFitter#residual} is valid only after {@link #fitFresh}.
     */
    private boolean fit(SupportRegion r, long tUs) {
        if (r.fitVersion != r.version || r.fitUs != tUs || r.fitCompensated != compensated) return fitFresh(r, tUs);
        if (r.fitOk) {
            SegmentFitter f = fitter;
            f.x1 = r.fitX1; f.y1 = r.fitY1; f.x2 = r.fitX2; f.y2 = r.fitY2;
            f.widthPx = r.fitWidthPx; f.lengthPx = r.fitLengthPx;
        }
        return r.fitOk;
    }

    private boolean fitFresh(SupportRegion r, long tUs) {
        SegmentFitter f = fitter;
        boolean ok = compensated ? f.fitCompensated(r, tUs) : f.fitPlain(r);
        r.fitVersion = r.version;
        r.fitUs = tUs;
        r.fitCompensated = compensated;
        r.fitOk = ok;
        if (ok) {
            r.fitX1 = f.x1; r.fitY1 = f.y1; r.fitX2 = f.x2; r.fitY2 = f.y2;
            r.fitWidthPx = f.widthPx; r.fitLengthPx = f.lengthPx;
        }
        return ok;
    }

    /** The segment fitter (its fields hold the last fit). */
    SegmentFitter fitter() { return fitter; }
}
