package io.aerkit.io.dvnet;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Latencies (a packet's arrival to the chain's output), in a histogram of 10 µs bins up to 1 s
 * (later ones in one overflow bin, with the maximum kept exactly): constant memory however long
 * the stream runs; percentiles to 10 µs.
 */
public final class LatencyStats {
    private static final int BIN_NANOS = 10_000;
    private final long[] bins = new long[100_000];
    private long over;
    private long count;
    private long maxNanos;

    public void add(long nanos) {
        long n = Math.max(0, nanos);
        count++;
        maxNanos = Math.max(maxNanos, n);
        long b = n / BIN_NANOS;
        if (b < bins.length) bins[(int) b]++;
        else over++;
    }

    public long count() { return count; }

    /** The q-quantile (0..1) in ms: the upper edge of its bin (the maximum beyond 1 s). */
    public double quantileMs(double q) {
        if (count == 0) return Double.NaN;
        long rank = (long) Math.ceil(q * count);
        if (rank < 1) rank = 1;
        long seen = 0;
        for (int i = 0; i < bins.length; i++) {
            seen += bins[i];
            if (seen >= rank) return Math.min((i + 1) * (double) BIN_NANOS, maxNanos) / 1e6;
        }
        return maxNanos / 1e6;
    }

    /** {batches, median_ms, p90_ms, p99_ms, max_ms}. */
    public Map<String, Object> summary() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("batches", count);
        if (count > 0) {
            m.put("median_ms", quantileMs(0.5));
            m.put("p90_ms", quantileMs(0.9));
            m.put("p99_ms", quantileMs(0.99));
            m.put("max_ms", maxNanos / 1e6);
        }
        return m;
    }
}
