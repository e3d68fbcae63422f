package io.aerkit.lines;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * A support region: a connected set of pixels of similar level-line orientation, with image
 * moments kept up to date as pixels join and leave, so fitting its segment costs O(1).
 *
 * <p>All moments are taken relative to a local origin (ox, oy) and reference time tRefUs. The
 * spatial moments m00..m02 are exact {@code long}s: a term is below 2³⁰ even on a 32767-pixel-wide
 * sensor, so no sum can overflow (jAER's int sums overflow on large sensors). The time-weighted
 * moments Σ τ^k·{1, x, y, x², xy, y²} (k = 1, 2; τ in µs) and the pixel-weighted spatial moments
 * Σ w·{…} (w: the pixel's weight, see ElisedEventPath.weightBits; used only for the segment's extent)
 * are doubles. Their rounding drift from adding and removing is bounded by recomputing every sum
 * exactly from the member list after a few times the region's size in updates (amortised O(1)),
 * which also moves the origin and the reference time next to the current members.
 *
 * <p>Besides the moments it sums the pixels' doubled-angle orientation vectors, whose mean is the
 * region's orientation for the clustering test. Identity: {@link #id()} is unique over the
 * detector's life; birth and death are event times in µs.
 */
public final class SupportRegion {
    final int index;
    long id;
    long birthUs;
    long deathUs;
    /** Time of the latest pixel added. */
    long lastUs;
    /**
     * Σ cos 2ω, Σ sin 2ω of the members (declared next to lastUs: the per-event path reads and
     * writes these three, and HotSpot lays fields of one size out in declaration order, so they
     * share a cache line).
     */
    double cos2Sum;
    double sin2Sum;
    /** First pixel of the member list, or {@link LevelLineMap#NONE}. */
    int head = LevelLineMap.NONE;
    /**
     * A lower bound on the members' latest event times (LevelLineMap.timeUs): the least time a
     * member had when it joined, or the exact least after the last walk over the members. A
     * member's time only grows while it is a member, so the bound holds until then; it lets
     * ElisedDetector.pruneStale skip the walk when no member can be old enough to leave. Not
     * part of the saved state (a restored region walks once, with the same outcome).
     */
    long minMemberUs = Long.MIN_VALUE;
    /**
     * ElisedDetector.pruneStale's record of the oldest members: up to {@link #OLDEST} member
     * pixels in list order ({@code oldest}, {@code oldestCount}: the first ones from the list's
     * head, at the last walk, older than its horizon) and a bound such that every member not
     * recorded has a time of at least {@code oldestBoundUs} (the horizon, or the least time of
     * those that did not fit, at the last walk; lowered to its time by every join since, as
     * {@link #minMemberUs} is, in SupportPool.attach). A member list only grows at its head and
     * loses pixels anywhere, so the recorded pixels that are still members keep their order; a
     * pixel that left and joined again (a merge moves pixels with their old times) lowered the
     * bound to its time, so while the pruning's limit is at most the bound no member outside the
     * record is older than the limit: the members to detach are the recorded ones older than it,
     * in the recorded order, and no walk is needed. This relies, as minMemberUs does, on a
     * member's time never going back (events in time order). Long.MIN_VALUE: no record (a fresh
     * or restored region walks). Not part of the saved state.
     */
    long oldestBoundUs = Long.MIN_VALUE;
    final int[] oldest = new int[OLDEST];
    int oldestCount;
    static final int OLDEST = 64;
    /** The member-age limit of the last walk over the members (Long.MIN_VALUE: none). */
    long prunedLimitUs = Long.MIN_VALUE;
    /**
     * ElisedDetector.retireUnsupported's last verdict "supported": the version it was given for,
     * and the least time of the events that supported the samples counted then (a cache: a
     * region unchanged since, with the window not past that time, is supported again without
     * sampling). Not part of the saved state (a restored region is sampled once, with the same
     * outcome).
     */
    long supportCheckedVersion = -1;
    long supportedSinceUs;

    int ox;
    int oy;
    long tRefUs;
    /** Member pixels. */
    long count;
    /** Moments Σ {1, x, y, xx, xy, yy}, exact. */
    long m00, m10, m01, m20, m11, m02;
    /** Weighted moments Σ w·{1, x, y, xx, xy, yy}, for the segment's extent. */
    double w00, w10, w01, w20, w11, w02;
    /** Σ τ·{1, x, y, xx, xy, yy} (fields, not an array: this is the per-event hot path). */
    double a0, a1, a2, a3, a4, a5;
    /** Σ τ²·{1, x, y, xx, xy, yy}. */
    double b0, b1, b2, b3, b4, b5;
    int updatesSinceRecompute;
    /**
     * Bumped by every change of the sums (start, add, remove, re-time; a recompute re-adds), so a
     * fit of this version is still valid. The per-event orientation update of a re-firing member
     * changes the orientation sums directly, but always leaves the pixel pending, and the pending
     * re-time runs (and bumps this) before any fit (see ElisedDetector.flush).
     */
    long version;
    /** {@link #version} at the last width check, and the detector's split-parameter stamp then. */
    long checkedVersion = -1;
    int checkedStamp;
    /** The last fit, valid for (fitVersion, fitUs, fitCompensated): its outcome and results. */
    long fitVersion = -1;
    long fitUs;
    boolean fitCompensated;
    boolean fitOk;
    double fitX1, fitY1, fitX2, fitY2, fitWidthPx, fitLengthPx;

    SupportRegion(int index) {
        this.index = index;
    }

    /** Writes every field but the slot index (the pool's), caches included: they decide later checks and fits. */
    void saveState(StateWriter o) {
        o.i64(id).i64(birthUs).i64(deathUs).i64(lastUs).f64(cos2Sum).f64(sin2Sum).i32(head).i32(ox).i32(oy).i64(tRefUs).i64(count);
        o.i64(m00).i64(m10).i64(m01).i64(m20).i64(m11).i64(m02);
        o.f64(w00).f64(w10).f64(w01).f64(w20).f64(w11).f64(w02);
        o.f64(a0).f64(a1).f64(a2).f64(a3).f64(a4).f64(a5);
        o.f64(b0).f64(b1).f64(b2).f64(b3).f64(b4).f64(b5);
        o.i32(updatesSinceRecompute).i64(version).i64(checkedVersion).i32(checkedStamp);
        o.i64(fitVersion).i64(fitUs).bool(fitCompensated).bool(fitOk);
        o.f64(fitX1).f64(fitY1).f64(fitX2).f64(fitY2).f64(fitWidthPx).f64(fitLengthPx);
    }

    void restoreState(StateReader i) {
        id = i.i64(); birthUs = i.i64(); deathUs = i.i64(); lastUs = i.i64(); cos2Sum = i.f64(); sin2Sum = i.f64();
        minMemberUs = Long.MIN_VALUE;
        oldestBoundUs = Long.MIN_VALUE;
        oldestCount = 0;
        prunedLimitUs = Long.MIN_VALUE;
        head = i.i32(); ox = i.i32(); oy = i.i32(); tRefUs = i.i64(); count = i.i64();
        m00 = i.i64(); m10 = i.i64(); m01 = i.i64(); m20 = i.i64(); m11 = i.i64(); m02 = i.i64();
        w00 = i.f64(); w10 = i.f64(); w01 = i.f64(); w20 = i.f64(); w11 = i.f64(); w02 = i.f64();
        a0 = i.f64(); a1 = i.f64(); a2 = i.f64(); a3 = i.f64(); a4 = i.f64(); a5 = i.f64();
        b0 = i.f64(); b1 = i.f64(); b2 = i.f64(); b3 = i.f64(); b4 = i.f64(); b5 = i.f64();
        updatesSinceRecompute = i.i32(); version = i.i64(); checkedVersion = i.i64(); checkedStamp = i.i32();
        fitVersion = i.i64(); fitUs = i.i64(); fitCompensated = i.bool(); fitOk = i.bool();
        fitX1 = i.f64(); fitY1 = i.f64(); fitX2 = i.f64(); fitY2 = i.f64(); fitWidthPx = i.f64(); fitLengthPx = i.f64();
    }

    public long id() { return id; }
    public long birthUs() { return birthUs; }
    /** Event time at which the region emptied, or -1 while alive. */
    public long deathUs() { return deathUs; }
    public long lastUs() { return lastUs; }
    /** Number of member pixels. */
    public int size() { return (int) count; }

    /** The mean of the members' event times, µs after {@link #tRefUs} (from the time moments). */
    double meanTimeRelUs() { return a0 / m00; }

    /** The variance of the members' event times, µs² (from the time moments; never negative). */
    double timeVarianceUs2() {
        double mt = a0 / m00;
        return Math.max(0, b0 / m00 - mt * mt);
    }

    void start(long newId, long tUs, int x, int y) {
        id = newId;
        birthUs = tUs;
        deathUs = -1;
        lastUs = tUs;
        head = LevelLineMap.NONE;
        minMemberUs = Long.MAX_VALUE;
        oldestBoundUs = Long.MIN_VALUE;
        oldestCount = 0;
        prunedLimitUs = Long.MIN_VALUE;
        ox = x;
        oy = y;
        tRefUs = tUs;
        count = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        m00 = m10 = m01 = m20 = m11 = m02 = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        a0 = a1 = a2 = a3 = a4 = a5 = 0;
        b0 = b1 = b2 = b3 = b4 = b5 = 0;
        cos2Sum = sin2Sum = 0;
        updatesSinceRecompute = 0;
        version++;
    }

    /** Adds (sign +1) or removes (sign -1) one pixel's contribution, of weight {@code w}. */
    void accumulate(int x, int y, long tUs, float c2, float s2, float w, int sign) {
        long lx = x - ox;
        long ly = y - oy;
        long xx = lx * lx, xy = lx * ly, yy = ly * ly;
        count += sign;
        m00 += sign;
        m10 += sign * lx;
        m01 += sign * ly;
        m20 += sign * xx;
        m11 += sign * xy;
        m02 += sign * yy;
        double sw = sign * (double) w;
        w00 += sw;
        w10 += sw * lx;
        w01 += sw * ly;
        w20 += sw * xx;
        w11 += sw * xy;
        w02 += sw * yy;
        double tau = sign * (double) (tUs - tRefUs);
        a0 += tau; a1 += tau * lx; a2 += tau * ly; a3 += tau * xx; a4 += tau * xy; a5 += tau * yy;
        double tau2 = tau * (tUs - tRefUs);
        b0 += tau2; b1 += tau2 * lx; b2 += tau2 * ly; b3 += tau2 * xx; b4 += tau2 * xy; b5 += tau2 * yy;
        cos2Sum += sign * c2;
        sin2Sum += sign * s2;
        updatesSinceRecompute++;
        version++;
    }

    /**
     * A member pixel fired again: moves its contribution from its old time and weight to the new
     * ones. Same result as removing and adding it, at half the cost (its position, hence the
     * exact spatial moments, does not change). Its orientation is not part of this: the
     * per-event path moves it in {@link #cos2Sum} and {@link #sin2Sum} when the pixel fires.
     */
    void retime(int x, int y, long oldUs, long newUs, float oldW, float newW) {
        long lx = x - ox;
        long ly = y - oy;
        double to = oldUs - tRefUs, tn = newUs - tRefUs;
        moveMoments(lx, ly, (double) (lx * lx), (double) (lx * ly), (double) (ly * ly), (double) newW - oldW,
                tn - to, (tn - to) * (tn + to));
        if (newUs > lastUs) lastUs = newUs;
        updatesSinceRecompute++;
        version++;
    }

    /**
     * The 18 double sums' part of {@link #retime}: weight change dw, Δτ d1 and Δτ² d2 times
     * {1, x, y, xx, xy, yy}. A method of its own so that both halves are small enough for the
     * JIT to inline into the snapshot's flush (one method was not, and the call per re-time
     * spilled the flush's loop around it).
     */
    private void moveMoments(double fx, double fy, double xx, double xy, double yy, double dw, double d1, double d2) {
        // fused multiply-adds (one instruction each, and one rounding instead of two)
        w00 += dw; w10 = Math.fma(dw, fx, w10); w01 = Math.fma(dw, fy, w01);
        w20 = Math.fma(dw, xx, w20); w11 = Math.fma(dw, xy, w11); w02 = Math.fma(dw, yy, w02);
        a0 += d1; a1 = Math.fma(d1, fx, a1); a2 = Math.fma(d1, fy, a2);
        a3 = Math.fma(d1, xx, a3); a4 = Math.fma(d1, xy, a4); a5 = Math.fma(d1, yy, a5);
        b0 += d2; b1 = Math.fma(d2, fx, b1); b2 = Math.fma(d2, fy, b2);
        b3 = Math.fma(d2, xx, b3); b4 = Math.fma(d2, xy, b4); b5 = Math.fma(d2, yy, b5);
    }

    /** Copies Σ τ·{…} into t1 and Σ τ²·{…} into t2 (6 each). */
    void timeMoments(double[] t1, double[] t2) {
        t1[0] = a0; t1[1] = a1; t1[2] = a2; t1[3] = a3; t1[4] = a4; t1[5] = a5;
        t2[0] = b0; t2[1] = b1; t2[2] = b2; t2[3] = b3; t2[4] = b4; t2[5] = b5;
    }

    /** True when the double sums should be recomputed to bound their drift. */
    boolean needsRecompute() {
        return updatesSinceRecompute > 4 * count + 1024;
    }

    /**
     * Recomputes every sum exactly from the member list, with the origin at the centroid (from
     * the members' accounted times and weights: a pending re-firing stays pending).
     */
    void recompute(LevelLineMap map) {
        int w = map.width;
        if (m00 > 0) {
            ox += (int) Math.floorDiv(m10, m00);
            oy += (int) Math.floorDiv(m01, m00);
        }
        tRefUs = lastUs;
        count = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        m00 = m10 = m01 = m20 = m11 = m02 = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        a0 = a1 = a2 = a3 = a4 = a5 = 0;
        b0 = b1 = b2 = b3 = b4 = b5 = 0;
        cos2Sum = sin2Sum = 0;
        for (int p = head; p != LevelLineMap.NONE; p = map.next(p)) {
            int y = map.row(p);
            accumulate(p - y * w, y, map.accountedUs[p], map.c2(p), map.s2(p), map.weight(p), 1);
        }
        updatesSinceRecompute = 0;
        version++;
    }

    /** Mean doubled-angle vector length, in [0, 1]: 1 when all members share one orientation. */
    double orientationCoherence() {
        return count == 0 ? 0 : Math.sqrt(cos2Sum * cos2Sum + sin2Sum * sin2Sum) / count;
    }

    /** Mean level-line orientation of the members, degrees in [0, 180). */
    public double meanAngleDeg() {
        double a = Math.toDegrees(0.5 * StrictMath.atan2(sin2Sum, cos2Sum));
        return a < 0 ? a + 180 : a;
    }

    /** Centroid x in pixel coordinates (pixel centres at +0.5). */
    public double centroidX() { return ox + (double) m10 / m00 + 0.5; }

    public double centroidY() { return oy + (double) m01 / m00 + 0.5; }
}
