package io.aerkit.io.aedat2;

import java.util.Arrays;

/**
 * Seek index built while reading: for each fixed-size chunk of records, its file offset, the
 * largest timestamp kept before it, and the decoder state (wrap count, last raw timestamp, last
 * kept time per stream) needed to restart decoding there exactly as the first pass did.
 */
final class ChunkIndex {
    private static final int COLS = 8;
    private long[] v = new long[COLS * 64];
    private int size;
    private long end;

    /** Starts over with one entry at {@code firstRecord} and the initial decoder state. */
    void reset(long firstRecord) {
        size = 0;
        add(firstRecord, Long.MIN_VALUE, 0, -1, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE);
        end = firstRecord;
    }

    /** Offset up to which the file has been indexed. */
    long end() { return end; }

    void setEnd(long e) { end = e; }

    void add(long offset, long maxTimeBefore, long wraps, long lastRaw, long ev, long imu, long frame, long trig) {
        if (size > 0 && offset <= v[(size - 1) * COLS]) return;
        if ((size + 1) * COLS > v.length) v = Arrays.copyOf(v, v.length * 2);
        int b = size * COLS;
        v[b] = offset;
        v[b + 1] = maxTimeBefore;
        v[b + 2] = wraps;
        v[b + 3] = lastRaw;
        v[b + 4] = ev;
        v[b + 5] = imu;
        v[b + 6] = frame;
        v[b + 7] = trig;
        size++;
    }

    /** The last entry before which everything kept is earlier than {@code t}. */
    int entryBefore(long t) {
        for (int e = size - 1; e > 0; e--) if (v[e * COLS + 1] < t) return e;
        return 0;
    }

    long offset(int e) { return v[e * COLS]; }
    long wraps(int e) { return v[e * COLS + 2]; }
    long lastRaw(int e) { return v[e * COLS + 3]; }
    long lastEv(int e) { return v[e * COLS + 4]; }
    long lastImu(int e) { return v[e * COLS + 5]; }
    long lastFrame(int e) { return v[e * COLS + 6]; }
    long lastTrig(int e) { return v[e * COLS + 7]; }
}
