package io.aerkit.eval;

import io.aerkit.lines.SegmentSnapshot;

/**
 * A histogram of segment lengths over many snapshots, in bins of {@code binPx}, to compare the
 * output of one scene at different speeds (count-based purging should make them equal).
 */
public final class SegmentLengthHistogram {
    private final double binPx;
    private final long[] counts;
    private long total;
    private double sum;
    private double sum2;

    public SegmentLengthHistogram(double binPx, double maxPx) {
        this.binPx = binPx;
        counts = new long[(int) Math.ceil(maxPx / binPx) + 1];
    }

    public void add(SegmentSnapshot s) {
        for (int i = 0; i < s.size(); i++) {
            int b = (int) Math.min(counts.length - 1, s.lengthPx(i) / binPx);
            counts[b]++;
            total++;
            sum += s.lengthPx(i);
            sum2 += s.lengthPx(i) * s.lengthPx(i);
        }
    }

    public long total() { return total; }

    /** Fraction of segments in bin {@code b}. */
    public double fraction(int b) { return total == 0 ? 0 : (double) counts[b] / total; }

    public int bins() { return counts.length; }

    /** Total variation distance to another histogram of the same binning: 0 equal, 1 disjoint. */
    public double distance(SegmentLengthHistogram o) {
        if (o.counts.length != counts.length || o.binPx != binPx) throw new IllegalArgumentException("histograms of different binning");
        double d = 0;
        for (int b = 0; b < counts.length; b++) d += Math.abs(fraction(b) - o.fraction(b));
        return d / 2;
    }

    /** Mean length, px (exact, not from the bins). */
    public double meanPx() { return total == 0 ? Double.NaN : sum / total; }

    /** Standard deviation of the lengths, px. */
    public double sdPx() {
        if (total == 0) return Double.NaN;
        double m = sum / total;
        return Math.sqrt(Math.max(0, sum2 / total - m * m));
    }
}
