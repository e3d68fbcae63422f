package io.aerkit.lines;

/**
 * A support region: a connected set of pixels of similar level-line orientation, with image
 * moments kept up to date as pixels join and leave, so fitting its segment costs O(1).
 *
 * <p>All moments are taken relative to a local origin (ox, oy) and reference time tRefUs. The
 * spatial moments m00..m02 are exact {@code long}s: a term is below 2³⁰ even on a 32767-pixel-wide
 * sensor, so no sum can overflow (jAER's int sums overflow on large sensors). The time-weighted
 * moments Σ τ^k·{1, x, y, x², xy, y²} (k = 1, 2; τ in µs) and the pixel-weighted spatial moments
 * Σ w·{…} (w: the pixel's weight, see {@link ElisedDetector}; used only for the segment's extent)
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
    /** First pixel of the member list, or {@link LevelLineMap#NONE}. */
    int head = LevelLineMap.NONE;

    int ox;
    int oy;
    long tRefUs;
    /** Member pixels. */
    long count;
    /** Moments Σ {1, x, y, xx, xy, yy}, exact. */
    long m00, m10, m01, m20, m11, m02;
    /** Weighted moments Σ w·{1, x, y, xx, xy, yy}, for the segment's extent. */
    double w00, w10, w01, w20, w11, w02;
    /** Σ τ·{1, x, y, xx, xy, yy}. */
    final double[] t1 = new double[6];
    /** Σ τ²·{1, x, y, xx, xy, yy}. */
    final double[] t2 = new double[6];
    double cos2Sum;
    double sin2Sum;
    int updatesSinceRecompute;

    SupportRegion(int index) {
        this.index = index;
    }

    public long id() { return id; }
    public long birthUs() { return birthUs; }
    /** Event time at which the region emptied, or -1 while alive. */
    public long deathUs() { return deathUs; }
    public long lastUs() { return lastUs; }
    /** Number of member pixels. */
    public int size() { return (int) count; }

    void start(long newId, long tUs, int x, int y) {
        id = newId;
        birthUs = tUs;
        deathUs = -1;
        lastUs = tUs;
        head = LevelLineMap.NONE;
        ox = x;
        oy = y;
        tRefUs = tUs;
        count = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        m00 = m10 = m01 = m20 = m11 = m02 = 0;
        w00 = w10 = w01 = w20 = w11 = w02 = 0;
        java.util.Arrays.fill(t1, 0);
        java.util.Arrays.fill(t2, 0);
        cos2Sum = sin2Sum = 0;
        updatesSinceRecompute = 0;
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
        double[] a = t1;
        a[0] += tau; a[1] += tau * lx; a[2] += tau * ly; a[3] += tau * xx; a[4] += tau * xy; a[5] += tau * yy;
        double tau2 = tau * (tUs - tRefUs);
        double[] b = t2;
        b[0] += tau2; b[1] += tau2 * lx; b[2] += tau2 * ly; b[3] += tau2 * xx; b[4] += tau2 * xy; b[5] += tau2 * yy;
        cos2Sum += sign * c2;
        sin2Sum += sign * s2;
        updatesSinceRecompute++;
    }

    /** True when the double sums should be recomputed to bound their drift. */
    boolean needsRecompute() {
        return updatesSinceRecompute > 4 * count + 1024;
    }

    /** Recomputes every sum exactly from the member list, with the origin at the centroid. */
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
        java.util.Arrays.fill(t1, 0);
        java.util.Arrays.fill(t2, 0);
        cos2Sum = sin2Sum = 0;
        for (int p = head; p != LevelLineMap.NONE; p = map.next[p]) {
            accumulate(p % w, p / w, map.timeUs[p], map.cos2[p], map.sin2[p], map.weight[p], 1);
        }
        updatesSinceRecompute = 0;
    }

    /** Mean doubled-angle vector length, in [0, 1]: 1 when all members share one orientation. */
    double orientationCoherence() {
        return count == 0 ? 0 : Math.hypot(cos2Sum, sin2Sum) / count;
    }

    /** Mean level-line orientation of the members, degrees in [0, 180). */
    public double meanAngleDeg() {
        double a = Math.toDegrees(0.5 * Math.atan2(sin2Sum, cos2Sum));
        return a < 0 ? a + 180 : a;
    }

    /** Centroid x in pixel coordinates (pixel centres at +0.5). */
    public double centroidX() { return ox + (double) m10 / m00 + 0.5; }

    public double centroidY() { return oy + (double) m01 / m00 + 0.5; }
}
