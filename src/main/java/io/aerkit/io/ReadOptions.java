package io.aerkit.io;

/**
 * How a reader cuts the stream into batches: at most {@code maxEvents} events per batch, and when
 * {@code sliceUs > 0} batches that cover at most that much time (cut at multiples of sliceUs from
 * the first timestamp). Readers may return smaller batches.
 */
public record ReadOptions(int maxEvents, long sliceUs) {
    public static final ReadOptions DEFAULT = new ReadOptions(1 << 16, 0);

    public ReadOptions {
        if (maxEvents <= 0) throw new IllegalArgumentException("maxEvents must be > 0, got " + maxEvents);
        if (sliceUs < 0) throw new IllegalArgumentException("sliceUs must be >= 0, got " + sliceUs);
    }

    public static ReadOptions byCount(int n) { return new ReadOptions(n, 0); }

    public static ReadOptions byTime(long us) { return new ReadOptions(1 << 20, us); }
}
