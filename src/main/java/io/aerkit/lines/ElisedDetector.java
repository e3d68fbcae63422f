package io.aerkit.lines;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.surface.EventRingBuffer;
import io.aerkit.surface.TimestampSurface;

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

        /**
         * True when this sink can give again, unchanged, the segments of the last report it
         * received ({@link #repeat}); false (the default) to receive every segment every time.
         * A sink that can repeat serves one detector: the detector knows only its own last report.
         */
        default boolean canRepeat() { return false; }

        /**
         * Instead of the segment calls, when the segments are to the bit those of the last report
         * this detector gave this sink (only when {@link #canRepeat}).
         */
        default void repeat() { throw new UnsupportedOperationException("this sink does not repeat"); }
    }

    // ---- the state, all of it (the per-event steps, ElisedEventPath and ElisedFusedLoop, work on
    // these; package-private for them) ----

    final int width;
    final int height;
    /** The latest event time per pixel and polarity (stamped per event, read by the Sobel). */
    final TimestampSurface surface;
    /** The last bufferSize events (count-based purge). */
    final EventRingBuffer buffer;
    /** Per pixel: buffered count, polarity, angle, label, weights, time; the member lists. */
    final LevelLineMap map;
    /** The live support regions and their recycled slots. */
    final SupportPool pool;
    /** Members with a pending re-firing (see {@link #flush}); a pixel appears at most once while pending. */
    final int[] dirty;
    int dirtyCount;
    /** Changes with the parameters of the width check, so that every region is checked again. */
    private int splitStamp;
    /** Events outside the sensor skipped by the last {@link #addRun}. */
    int runOutside;
    /** Events analysed so far, and their number at the last width split and collinear merge. */
    long eventsSeen;
    long maintainedAt;
    /**
     * The width split and the collinear merge run at a snapshot when at least this many events
     * came since they last ran (or their settings changed): at every snapshot on a fast scene
     * (hundreds of events per millisecond), every few snapshots on a slow recording (ten events
     * per millisecond), where running them at every 1 ms snapshot cost more than the events did.
     * Counted in events, so it follows the event rate as the count-based buffer does.
     */
    static final int MAINTENANCE_EVENTS = 128;
    private int maintainedStamp = -1;
    /**
     * The activity clock: pixels that joined a region so far ({@link ElisedEventPath#join}). An
     * edge that moves adds pixels to its region all the time; isolated noise almost never joins
     * one (its neighbours fired too long ago for a gradient). So while a scene pauses and only
     * noise fires, this clock stands still, where the count of events goes on.
     */
    long joins;
    /**
     * Set per event before its clustering: its gradient had taps younger than maxAgeUs along one
     * axis only (aerkit's clustering; see {@link ElisedEventPath#cluster}). Scratch.
     */
    boolean oneAxis;
    /**
     * The event time at which {@link #joins} passed each multiple of {@link #JOIN_STEP} (the time of
     * the snapshot that saw it), for the last {@code joinTimes.length} multiples: a ring indexed
     * by multiple modulo its length; {@link #joinStepsSeen} multiples recorded so far.
     */
    final long[] joinTimes;
    long joinStepsSeen;
    static final int JOIN_STEP = 16;

    // scratch, rewritten before every use (no state carried from one event or snapshot to the next)
    private final SegmentFitter fitter = new SegmentFitter();
    /** The clustering's candidates (pixel indices) and, of each, its index k into NDX, NDY. */
    final int[] candidates = new int[8];
    final int[] candK = new int[8];
    /** The 8 neighbours' offsets ElisedEventPath.NDX + NDY·width. */
    final int[] nOffset = new int[8];
    private int[] emitOrder = new int[64];
    private long[] emitIds = new long[64];
    /**
     * The last report ({@link #emit}): the pool's largeEpoch its list was built at, its length,
     * each region's version and fit time when reported, the sink and the fit mode it went to.
     * The pool's clear and restoreState change its largeEpoch, so after {@link #clear} or
     * {@link #restoreState} the next report is built afresh.
     */
    private long reportEpoch = -1;
    private int reportCount;
    private long[] reportVersions = new long[64];
    private long[] reportFitUs = new long[64];
    private SegmentSink reportSink;
    private boolean reportCompensated;
    /** Reports given as {@link SegmentSink#repeat} so far (for tests). */
    long reportsRepeated;
    private final WidthSplit widthSplit;
    private final CollinearMerge collinearMerge;

    // ---- the settings (defaults: ElisedConfig, set in the constructor) ----

    double cos2Tolerance;
    int sobelSize;
    long maxAgeUs;
    /** ElisedConfig.minSlownessUsPerPx. */
    double minSlownessUsPerPx;
    /** ElisedConfig.memberAgeUs; Long.MAX_VALUE for 0 (never). */
    long memberAgeUs = Long.MAX_VALUE;
    int minNeighbours;
    int minSupport;
    private double widthToSplitPx;
    boolean compensated;
    double mergeDistancePx;
    private double mergeGapPx;
    boolean guardedMerges;
    /**
     * Test switch: true sends every pixel through {@link ElisedEventPath#cluster}'s general loop,
     * inner pixels too, instead of {@code clusterInside} (ElisedPathsTest compares the two to the
     * last bit).
     */
    boolean generalClustering;
    /**
     * Test switch: true makes {@link #pruneStale} walk the member list at every prune, the
     * reference for its record of the oldest members (ElisedPathsTest compares the two to the last
     * bit).
     */
    boolean walkEveryPrune;

    /** A detector with {@link ElisedConfig}'s defaults and a buffer of {@code bufferSize} events. */
    public ElisedDetector(int width, int height, int bufferSize) {
        this(width, height, bufferSize, new ElisedConfig());
    }

    /** A detector with the settings of {@code config} (its buffer size, following the sensor's, included). */
    public ElisedDetector(int width, int height, ElisedConfig config) {
        this(width, height, ElisedConfig.bufferSizeFor(config.bufferSize, config.pixelsPerBufferedEvent, width, height), config);
    }

    private ElisedDetector(int width, int height, int bufferSize, ElisedConfig config) {
        this.width = width;
        this.height = height;
        surface = new TimestampSurface(width, height);
        buffer = new EventRingBuffer(bufferSize);
        map = new LevelLineMap(width, height);
        dirty = new int[Math.max(1024, Math.min(width * height, 1 << 16))];
        joinTimes = new long[Math.max(retireJoins(bufferSize), quietJoins(bufferSize)) / JOIN_STEP + 2];
        pool = new SupportPool(map);
        for (int k = 0; k < 8; k++) nOffset[k] = ElisedEventPath.NDX[k] + ElisedEventPath.NDY[k] * width;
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
        setMinSlownessUsPerPx(config.minSlownessUsPerPx);
        setMemberAgeUs(config.memberAgeUs);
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
    /** See {@link ElisedConfig#minSlownessUsPerPx} (0: every non-zero gradient has an angle). */
    public void setMinSlownessUsPerPx(double v) { minSlownessUsPerPx = v; }
    /** See {@link ElisedConfig#memberAgeUs} (0: never). */
    public void setMemberAgeUs(long us) {
        long v = us <= 0 ? Long.MAX_VALUE : us;
        if (v != memberAgeUs) splitStamp++;
        memberAgeUs = v;
    }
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

    /**
     * Writes the whole state (see the block of fields "the state"): the surfaces, the buffer, the
     * pixel map, the regions with their cached checks and fits, the pending re-firings, the split
     * stamp, and the settings as last applied (so that applying the same values to a restored
     * detector changes nothing, as it would not have here). Scratch (candidates, fitter, emit
     * order, the merge's and split's arrays) is rewritten before every use and is not written.
     */
    public void saveState(StateWriter out) {
        out.tag("elised-detector 3").i32(width).i32(height).i32(buffer.capacity());
        surface.saveState(out);
        buffer.saveState(out);
        map.saveState(out);
        pool.saveState(out);
        out.ints(dirty, 0, dirtyCount).i32(splitStamp).i64(eventsSeen).i64(maintainedAt).i32(maintainedStamp);
        out.i64(joins).i64(joinStepsSeen);
        for (long t : joinTimes) out.i64(t);
        out.f64(cos2Tolerance).i32(sobelSize).i64(maxAgeUs).i64(memberAgeUs).f64(minSlownessUsPerPx).i32(minNeighbours).i32(minSupport).f64(widthToSplitPx)
                .bool(compensated).f64(mergeDistancePx).f64(mergeGapPx).bool(guardedMerges);
    }

    /**
     * Reads what {@link #saveState} wrote into this detector; an IllegalStateException (and this
     * detector to be cleared) when it was another sensor's or buffer size's, or is damaged.
     */
    public void restoreState(StateReader in) {
        in.expectTag("elised-detector 3");
        int w = in.i32(), h = in.i32(), cap = in.i32();
        if (w != width || h != height)
            throw new IllegalStateException("ELiSeD state of a " + w + "×" + h + " sensor, this detector's is " + width + "×" + height);
        if (cap != buffer.capacity())
            throw new IllegalStateException("ELiSeD state with a buffer of " + cap + " events, this detector's holds " + buffer.capacity());
        surface.restoreState(in);
        buffer.restoreState(in);
        map.restoreState(in);
        pool.restoreState(in);
        int[] pending = in.intArray();
        if (pending.length > dirty.length)
            throw new IllegalStateException("ELiSeD state with " + pending.length + " pending members, at most " + dirty.length);
        System.arraycopy(pending, 0, dirty, 0, pending.length);
        dirtyCount = pending.length;
        splitStamp = in.i32();
        eventsSeen = in.i64();
        maintainedAt = in.i64();
        maintainedStamp = in.i32();
        joins = in.i64();
        joinStepsSeen = in.i64();
        for (int k = 0; k < joinTimes.length; k++) joinTimes[k] = in.i64();
        cos2Tolerance = in.f64();
        sobelSize = in.i32();
        maxAgeUs = in.i64();
        memberAgeUs = in.i64();
        minSlownessUsPerPx = in.f64();
        minNeighbours = in.i32();
        minSupport = in.i32();
        widthToSplitPx = in.f64();
        compensated = in.bool();
        mergeDistancePx = in.f64();
        mergeGapPx = in.f64();
        guardedMerges = in.bool();
    }

    /** Back to the state after construction (parameters kept). */
    public void clear() {
        surface.clear();
        buffer.clear();
        map.clear();
        pool.clear();
        dirtyCount = 0;
        eventsSeen = 0;
        maintainedAt = 0;
        maintainedStamp = -1;
        joins = 0;
        joinStepsSeen = 0;
        java.util.Arrays.fill(joinTimes, 0);
    }

    /**
     * Processes one event through the surface's and the buffer's own methods ({@link ElisedEventPath#addOne});
     * (x, y) must be inside the sensor (an IllegalArgumentException names the event otherwise; a
     * packet's events outside go to {@link #addRun}, which skips and counts them). Events come in
     * time order, as in a packet (the member-age bounds and the pruning's record rely on a
     * member's time never going back).
     */
    public void addEvent(long tUs, int x, int y, boolean on) {
        if (x < 0 || y < 0 || x >= width || y >= height)
            throw new IllegalArgumentException("event at (" + x + ", " + y + ") outside the " + width + "×" + height + " sensor");
        ElisedEventPath.addOne(this, tUs, x, y, on);
        eventsSeen++;
    }

    /**
     * Processes events {@code from, to} of a packet's arrays (x, y unsigned) up to the first one
     * at or after {@code limitUs}, and returns its index ({@code to} when none is). Events outside
     * the sensor are skipped and counted in {@link #runOutside}. The 3×3 kernel runs the fused loop
     * ({@link ElisedFusedLoop}), the 5×5 one the reference path ({@link ElisedEventPath#addOne}).
     */
    int addRun(long[] ts, short[] xs, short[] ys, byte[] ps, int from, int to, long limitUs) {
        if (sobelSize == 3) {
            int end = ElisedFusedLoop.run(this, ts, xs, ys, ps, from, to, limitUs);
            eventsSeen += end - from - runOutside;
            return end;
        }
        int outside = 0;
        int i = from;
        for (; i < to; i++) {
            long tUs = ts[i];
            if (tUs >= limitUs) break;
            int x = xs[i] & 0xFFFF, y = ys[i] & 0xFFFF;
            if (x >= width || y >= height) outside++;
            else ElisedEventPath.addOne(this, tUs, x, y, ps[i] != 0);
        }
        runOutside = outside;
        eventsSeen += i - from - outside;
        return i;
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
    void flush() {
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
            int y = m.row(p);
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
     * Splits every region wider than {@code widthToSplitPx} along its fitted line (the part with
     * fewer pixels gets a new id) and merges collinear neighbouring regions (the older id
     * survives), when {@link #MAINTENANCE_EVENTS} events came since they last ran; then reports every region with at least {@code minSupport} pixels, fitted for time
     * {@code tUs}, in order of id ({@code sink} null: split and merge only).
     */
    public void snapshot(long tUs, SegmentSink sink) {
        flush();
        // the activity clock's multiples passed since the last snapshot, stamped with its time
        for (long k = joins / JOIN_STEP; joinStepsSeen < k; ) joinTimes[(int) (++joinStepsSeen % joinTimes.length)] = tUs;
        int stamp = splitStamp;
        boolean mergeOn = guardedMerges && mergeGapPx > 0;
        // the split and merge settings as a stamp too: a change runs them at once
        int settings = stamp * 31 + (mergeOn ? 1 : 0);
        if (eventsSeen - maintainedAt >= MAINTENANCE_EVENTS || settings != maintainedStamp) {
            maintainedAt = eventsSeen;
            maintainedStamp = settings;
            maintain(tUs, stamp, mergeOn);
        }
        if (sink == null) return;
        emit(tUs, sink);
    }

    /**
     * Retires the regions whose edge has left (see {@link #retireStale}), splits the regions that
     * changed since their last check, then merges collinear ones.
     */
    private void maintain(long tUs, int stamp, boolean mergeOn) {
        if (memberAgeUs != Long.MAX_VALUE) retireStale(tUs);
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            // only regions that changed since their last check: on a real recording most of the
            // hundreds of live regions are small and idle between two snapshots, and fitting all
            // of them every snapshot was most of the time spent
            if (r.checkedVersion == r.version && r.checkedStamp == stamp) continue;
            // members the region's edge has left: older than memberAgeUs before its newest
            if (memberAgeUs != Long.MAX_VALUE && pruneStale(r, tUs)) {
                // r died, and the last live region took its place: look at position i again
                i--;
                continue;
            }
            if (r.size() < Math.max(3, minNeighbours + 1)) continue;
            r.checkedVersion = r.version;
            r.checkedStamp = stamp;
            // exact: a region whose pixels span less than the threshold in every direction cannot
            // be wider (the margin covers rounding)
            if (fitter.widthBoundPx(r) < widthToSplitPx * (1 - 1e-9)) continue;
            // a fit of this version kept from the report (the region changed since its last check,
            // but not since it was last reported) says the width already: no split, no fit
            if (fitCached(r, tUs) && (!r.fitOk || r.fitWidthPx <= widthToSplitPx)) continue;
            // a fresh fit: the split needs the fitter's model, not only the cached endpoints
            if (!fitFresh(r, tUs)) continue;
            if (fitter.widthPx > widthToSplitPx) widthSplit.apply(r, fitter, pool, tUs);
        }
        if (mergeOn) {
            CollinearMerge c = collinearMerge;
            c.cos2Tolerance = cos2Tolerance;
            c.mergeDistancePx = mergeDistancePx;
            c.mergeGapPx = mergeGapPx;
            c.minSupport = minSupport;
            c.supersedeUs = memberAgeUs == Long.MAX_VALUE ? Long.MAX_VALUE : memberAgeUs / 2;
            c.apply(pool, tUs, compensated);
        }
        // the compensated fit's segments only: the plain fit's lie, by design (the paper's), behind a
        // moving edge, in the middle of its smear, where the edge's events are not
        if (memberAgeUs != Long.MAX_VALUE && compensated) retireUnsupported(tUs);
    }

    /**
     * {@link #retireUnsupported}: the fraction of a segment's length that must have had an event
     * within 2 px since the window began. Measured 2026-12-24 (support of the moving dark box and
     * tmpdiff; the stop-and-go scene, seed 1), with a window of bufferSize/28 joins: 0.5 gives
     * 0.87 and 0.81, 0.7 0.93 and 0.83, 0.85 0.95 and 0.84, 0.95 0.97 and 0.87 but the scene's
     * coverage 0.981 (0.985 otherwise); with bufferSize/40 joins and 0.85 (these defaults): 0.956
     * and 0.884, the scene 0.988 precision, 0.984 coverage.
     */
    static final double SUPPORTED_FRACTION = 0.85;

    /**
     * {@link #retireUnsupported}'s window on the activity clock: the last bufferSize/40 joins (200
     * on a DVS128), and at least {@link #QUIET_FLOOR_US}. A fourteenth of the buffer (the quiet
     * rule's) kept more of the stale segments (dark box 0.83 with half of the length required), a
     * fifty-sixth cost the stop-and-go scene coverage (0.90); without the 10 ms floor, the
     * flicker scene's fast bars, whose pixels fire along an edge a few at a time within 200
     * joins, were retired (coverage 0.61 instead of 1.00).
     */
    static int supportJoins(int bufferSize) { return Math.max(JOIN_STEP, bufferSize / 40); }

    /**
     * Retires every region of at least minSupport pixels whose fitted segment has had too few
     * events along it lately: sampled every pixel along its length, a sample is supported when a
     * pixel within 2 px of it (a 5×5 window, either polarity, any event, the
     * region's or not) fired since the window began; with fewer than {@link #SUPPORTED_FRACTION}
     * of the samples supported, the region dissolves. The window is on the activity clock, so
     * while a scene pauses (only noise fires, nothing joins) it stays where the motion was and
     * the segments of edges held still stay; while the scene moves, an edge the motion has left
     * (a region whose members fired hundreds of ms ago, kept alive by a few late ones: most of
     * the dark box's unsupported length) is retired. Runs at maintenance, on the timestamp
     * surfaces (at most 5·10 reads per sample, stopping at the first recent one).
     */
    private void retireUnsupported(long tUs) {
        long since = joinTimeBefore(supportJoins(buffer.capacity()));
        if (since == Long.MIN_VALUE) return;
        since = Math.min(since, tUs - (long) QUIET_FLOOR_US);
        int[] s = surface.cells();
        int stride = surface.stride();
        long rel = since - surface.epochUs();
        int from = rel <= -TimestampSurface.RANGE ? Integer.MIN_VALUE + 1 : rel >= TimestampSurface.RANGE ? Integer.MAX_VALUE : (int) rel;
        long epoch = surface.epochUs();
        for (int i = 0; i < pool.activeCount(); i++) {
            // the sizes from the pool's dense array: only the large regions are read
            int slot = pool.activeSlot(i);
            if (pool.sizeOf(slot) < minSupport) continue;
            SupportRegion r = pool.get(slot);
            // unchanged since it was found supported, with every sample counted then holding an
            // event at or after supportedSinceUs: those cells only get newer, so it is again
            if (r.supportCheckedVersion == r.version && since <= r.supportedSinceUs) continue;
            if (!fit(r, tUs)) continue;
            SegmentFitter f = fitter;
            double dx = f.x2 - f.x1, dy = f.y2 - f.y1, len = Math.sqrt(dx * dx + dy * dy);
            int n = Math.max(1, (int) Math.ceil(len));
            // the samples until the outcome is certain: enough supported, or too few left to be
            double need = SUPPORTED_FRACTION * (n + 1);
            int ok = 0, least = Integer.MAX_VALUE;
            // the last cell found recent (a witness) and its pixel: the samples are a pixel apart,
            // so it usually lies within the next one's window too, which then holds a recent
            // event without a search (any recent cell in the window decides the same; the cells
            // do not change during the pass)
            int wx = Integer.MIN_VALUE / 2, wy = 0, wt = 0;
            for (int k = 0; k <= n && ok < need && ok + (n + 1 - k) >= need; k++) {
                double u = (double) k / n;
                int px = Math.max(0, Math.min(width - 1, (int) Math.floor(f.x1 + u * dx)));
                int py = Math.max(0, Math.min(height - 1, (int) Math.floor(f.y1 + u * dy)));
                if (Math.abs(px - wx) <= 2 && Math.abs(py - wy) <= 2) {
                    ok++;
                    least = Math.min(least, wt);
                    continue;
                }
                int at = recentAround(s, stride, px, py, from);
                if (at >= 0) {
                    ok++;
                    wt = s[at];
                    least = Math.min(least, wt);
                    // the witness's pixel: its row and column relative to the sample's
                    int off = at - TimestampSurface.index(stride, px, py, false);
                    int dr = Math.floorDiv(off + 5, 2 * stride);
                    wy = py + dr;
                    wx = px + ((off - dr * 2 * stride) >> 1);
                }
            }
            if (ok < need) {
                // the region dies, and the last live region takes its place
                pool.dissolve(r, tUs);
                i--;
            } else {
                r.supportCheckedVersion = r.version;
                r.supportedSinceUs = epoch + least;
            }
        }
    }

    /**
     * The index in {@code s} of the first cell found within 2 px of (x, y) (a 5×5 window, either
     * polarity; the surfaces are padded by 2) that fired at or after relative time {@code from},
     * or -1 when none did.
     */
    private static int recentAround(int[] s, int stride, int x, int y, int from) {
        // the middle row first, then outwards: on an edge the event is usually found sooner
        int c = TimestampSurface.index(stride, x - 2, y, false), row = 2 * stride;
        for (int k = 0; k < 10; k++) if (s[c + k] >= from) return c + k;
        for (int d = 1; d <= 2; d++) {
            int up = c - d * row, down = c + d * row;
            for (int k = 0; k < 10; k++) {
                if (s[up + k] >= from) return up + k;
                if (s[down + k] >= from) return down + k;
            }
        }
        return -1;
    }

    /**
     * Dissolves the regions whose edge has moved on while the scene went on elsewhere. Time is
     * counted on the activity clock, pixels that joined a region ({@link #joins}), not in events:
     * while the whole scene pauses only noise fires, which joins no region, so a region whose edge
     * has stopped keeps its segment through the pause (counted in events, the 2000 events of noise
     * of a DVS128's 0.5 s pause retired the segments of a square held still by hand before it
     * moved again). A region retires
     * <ul>
     * <li>with no event for memberAgeUs and none among the last {@link #retireJoins} joins, or
     * <li>with no event among the last {@link #quietJoins} joins, and none for longer than
     * {@link #QUIET_SIGMAS} times the spread (standard deviation) of its members' times, at least
     * {@link #QUIET_FLOOR_US}: its own event rate says its edge has left (a small region left
     * behind where the edge turned fires for a few tens of ms, then holds still for hundreds
     * while the edge moves on; the first rule kept it for memberAgeUs, a diagonal off every edge).
     * </ul>
     * Where nothing joins for long, the count-based buffer still evicts the region's pixels, as
     * without this. On a fast scene every live region has events within the last ms: neither acts.
     */
    private void retireStale(long tUs) {
        long before = joinTimeBefore(retireJoins(buffer.capacity()));
        if (before == Long.MIN_VALUE) return;
        before = Math.min(before, tUs - memberAgeUs);
        long quiet = joinTimeBefore(quietJoins(buffer.capacity()));
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.lastUs >= before) {
                if (r.lastUs >= quiet) continue;
                if (tUs - r.lastUs <= Math.max(QUIET_FLOOR_US, QUIET_SIGMAS * Math.sqrt(r.timeVarianceUs2()))) continue;
            }
            // the region dies with its last member, and the last live region takes its place
            pool.dissolve(r, tUs);
            i--;
        }
    }

    /**
     * The time at or before which the last {@code q} joins began on the activity clock (the time
     * of the multiple of JOIN_STEP at or below joins − q), Long.MIN_VALUE when not known (fewer joins so far).
     */
    private long joinTimeBefore(long q) {
        long k = (joins - q) / JOIN_STEP;
        if (joins < q || k < 1 || k > joinStepsSeen || k <= joinStepsSeen - joinTimes.length) return Long.MIN_VALUE;
        return joinTimes[(int) (k % joinTimes.length)];
    }

    /** Joins after a region's last event that retire it with memberAgeUs ({@link #retireStale}): a quarter of the buffer. */
    static int retireJoins(int bufferSize) { return Math.max(JOIN_STEP, bufferSize / 4); }

    /**
     * Joins after a region's last event after which its own event rate decides ({@link #retireStale}):
     * a fourteenth of the buffer, 571 on a DVS128. Chosen on the stop-and-go scene (seed 1): from a
     * sixteenth to a tenth of the buffer its precision is 0.95–0.964 at the same coverage.
     */
    static int quietJoins(int bufferSize) { return Math.max(JOIN_STEP, bufferSize / 14); }

    /**
     * See {@link #retireStale}: from 1.5 to 4 (floors of 10 and 20 ms) the stop-and-go scene's
     * figures are the same; 1.5 with 10 ms gives the moving dark box 0.72 support instead of 0.69.
     */
    static final double QUIET_SIGMAS = 1.5;
    static final double QUIET_FLOOR_US = 10_000;

    /**
     * Detaches r's members older than memberAgeUs / 2 before the mean time of its members (so a
     * region spans about memberAgeUs of its edge's path; the mean, not the newest, so that a
     * single noise event joining a region whose edge has stopped does not empty it); true when r
     * died of it.
     */
    private boolean pruneStale(SupportRegion r, long tUs) {
        long limit = r.tRefUs + (long) r.meanTimeRelUs() - memberAgeUs / 2;
        // no member can be that old: no walk (on a fast scene the buffer spans far less than
        // memberAgeUs, so this is every region; the walk was a tenth of the time there)
        if (r.minMemberUs >= limit) return false;
        LevelLineMap m = map;
        int[] old = r.oldest;
        if (!walkEveryPrune && limit <= r.oldestBoundUs) {
            // every member older than the limit is recorded, in list order (SupportRegion.oldest):
            // the same detaches in the same order as the walk's, over at most OLDEST pixels
            long bound = r.oldestBoundUs, least = bound;
            int n = r.oldestCount, kept = 0;
            for (int i = 0; i < n; i++) {
                int p = old[i];
                if (m.label(p) != r.index) continue;
                long t = m.timeUs(p);
                if (t < limit) {
                    boolean last = r.count == 1;
                    pool.detach(p, tUs);
                    if (last) return true;
                } else if (t < bound) {
                    // still below the bound: still recorded. A member that left and joined
                    // again since the walk (a merge moves pixels with their old times) lowered
                    // the bound to its time (SupportPool.attach), so this runs only while the
                    // limit is at most that time: it never has to be detached here
                    old[kept++] = p;
                    least = Math.min(least, t);
                }
            }
            r.oldestCount = kept;
            r.minMemberUs = least;
            return false;
        }
        // the walk, recording in list order the members that stay but are older than a horizon
        // ahead of the limit (four times the limit's advance since this region's last walk, at
        // least PRUNE_HORIZON_US), as many as the record holds: every member not recorded is at
        // least as new as the horizon or as the least of those that did not fit
        long horizon = limit + Math.max(PRUNE_HORIZON_US, r.prunedLimitUs == Long.MIN_VALUE ? 0 : 4 * (limit - r.prunedLimitUs));
        if (horizon < limit) horizon = Long.MAX_VALUE;
        r.prunedLimitUs = limit;
        long bound = horizon, least = Long.MAX_VALUE;
        int no = 0;
        int p = r.head;
        while (p != LevelLineMap.NONE) {
            int nx = m.next(p);
            long t = m.timeUs(p);
            if (t < limit) {
                boolean last = r.count == 1;
                pool.detach(p, tUs);
                if (last) return true;
            } else {
                if (t < least) least = t;
                if (t < horizon) {
                    if (no < SupportRegion.OLDEST) old[no++] = p;
                    else bound = Math.min(bound, t);
                }
            }
            p = nx;
        }
        r.minMemberUs = least;
        r.oldestBoundUs = bound;
        r.oldestCount = no;
        return false;
    }

    /** {@link #pruneStale}'s least horizon of the record of the oldest members, µs. */
    static final long PRUNE_HORIZON_US = 2_000;

    /**
     * Reports every region of at least minSupport pixels, fitted, in order of id. The cost follows
     * what changed: the list of those regions is kept while the pool's {@link SupportPool#largeEpoch}
     * stays (on a real recording a few of the hundreds alive), and when each of them still has
     * the version and fit time it was last reported to this sink with, to a sink that can
     * {@link SegmentSink#repeat}, the report is the last one again (the same segments to the
     * bit: a fit depends on the region's version, its fit time and the mode alone).
     */
    private void emit(long tUs, SegmentSink sink) {
        SupportPool pl = pool;
        pl.setLargeMin(minSupport);
        int[] order = emitOrder;
        if (pl.largeEpoch() != reportEpoch) {
            reportEpoch = pl.largeEpoch();
            reportSink = null;
            long[] ids = emitIds;
            int n = 0, live = pl.activeCount(), min = minSupport;
            for (int i = 0; i < live; i++) {
                // the sizes from the pool's dense array: only the few large regions are read
                int slot = pl.activeSlot(i);
                if (pl.sizeOf(slot) < min) continue;
                SupportRegion r = pl.get(slot);
                if (n == order.length) {
                    emitOrder = order = java.util.Arrays.copyOf(order, 2 * n);
                    emitIds = ids = java.util.Arrays.copyOf(ids, 2 * n);
                    reportVersions = java.util.Arrays.copyOf(reportVersions, 2 * n);
                    reportFitUs = java.util.Arrays.copyOf(reportFitUs, 2 * n);
                }
                // insertion by id: a snapshot holds few segments, and this allocates nothing (the ids
                // beside the slots, so the comparisons read no region)
                long id = r.id;
                int j = n++;
                while (j > 0 && ids[j - 1] > id) { order[j] = order[j - 1]; ids[j] = ids[j - 1]; j--; }
                order[j] = r.index;
                ids[j] = id;
            }
            reportCount = n;
        }
        int n = reportCount;
        long[] ver = reportVersions, fitUs = reportFitUs;
        if (sink == reportSink && compensated == reportCompensated && sink.canRepeat()) {
            int i = 0;
            for (; i < n; i++) {
                SupportRegion r = pl.get(order[i]);
                if (r.version != ver[i] || fitTimeUs(r, tUs) != fitUs[i]) break;
            }
            if (i == n) {
                reportsRepeated++;
                sink.repeat();
                return;
            }
        }
        // no last report until this one is handed over whole (a sink that throws half-way has none)
        reportSink = null;
        for (int i = 0; i < n; i++) {
            SupportRegion r = pl.get(order[i]);
            ver[i] = r.version;
            fitUs[i] = fitTimeUs(r, tUs);
            if (fit(r, tUs)) sink.segment(r, fitter.x1, fitter.y1, fitter.x2, fitter.y2);
        }
        reportSink = sink;
        reportCompensated = compensated;
    }

    /**
     * The time a region's compensated fit is evaluated for at snapshot time tUs: its latest
     * member's time (never after tUs). A region with no event since then holds an edge that has
     * stopped or left, which extrapolating to the snapshot time would move on; and the fit of a
     * region that did not change is then the same at every snapshot, so it is fitted once, not
     * at every snapshot (the cost of a snapshot follows the regions that changed).
     */
    static long fitTimeUs(SupportRegion r, long tUs) { return Math.min(tUs, r.lastUs); }

    /**
     * Fits r for tUs into the fitter's endpoints, width and length; the fit of a region that has
     * not changed since it was last fitted (the same version, evaluation time and mode) is taken
     * from the region. {@link SegmentFitter#residual} is valid only after {@link #fitFresh}.
     */
    private boolean fit(SupportRegion r, long tUs) {
        if (!fitCached(r, tUs)) return fitFresh(r, tUs);
        if (r.fitOk) {
            SegmentFitter f = fitter;
            f.x1 = r.fitX1; f.y1 = r.fitY1; f.x2 = r.fitX2; f.y2 = r.fitY2;
            f.widthPx = r.fitWidthPx; f.lengthPx = r.fitLengthPx;
        }
        return r.fitOk;
    }

    /** True when r holds its fit for tUs: made for its version, at its fit time, in this mode. */
    private boolean fitCached(SupportRegion r, long tUs) {
        return r.fitVersion == r.version && r.fitUs == fitTimeUs(r, tUs) && r.fitCompensated == compensated;
    }

    private boolean fitFresh(SupportRegion r, long tUs) {
        SegmentFitter f = fitter;
        long te = fitTimeUs(r, tUs);
        boolean ok = compensated ? f.fitCompensated(r, te) : f.fitPlain(r);
        r.fitVersion = r.version;
        r.fitUs = te;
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
