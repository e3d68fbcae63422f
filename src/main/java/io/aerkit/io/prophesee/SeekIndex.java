package io.aerkit.io.prophesee;

import java.util.Arrays;

/**
 * Checkpoints recorded while a file is decoded for the first time: at the start of a chunk, at
 * least every MiB, the file offset, the largest timestamp returned before it, and the decoder
 * state. Seeking restores the last checkpoint whose key is below the target, so no event at or
 * after the target lies before it. About 50 bytes per MiB of file.
 */
final class SeekIndex {
    private final int stateSize;
    private long[] offsets = new long[64];
    private long[] keys = new long[64];
    private long[] states;
    private int size;
    /** True once the whole file has been indexed. */
    boolean complete;

    SeekIndex(int stateSize) {
        this.stateSize = stateSize;
        states = new long[64 * stateSize];
    }

    int size() { return size; }

    long lastOffset() { return size == 0 ? -1 : offsets[size - 1]; }

    long lastKey() { return size == 0 ? Long.MIN_VALUE : keys[size - 1]; }

    long offset(int i) { return offsets[i]; }

    long key(int i) { return keys[i]; }

    /** Appends a checkpoint; its state is written by the caller into {@link #states()} at {@link #stateAt}. */
    int add(long offset, long key) {
        if (size == offsets.length) {
            offsets = Arrays.copyOf(offsets, size * 2);
            keys = Arrays.copyOf(keys, size * 2);
            states = Arrays.copyOf(states, size * 2 * stateSize);
        }
        offsets[size] = offset;
        keys[size] = key;
        return size++;
    }

    long[] states() { return states; }

    int stateAt(int i) { return i * stateSize; }

    /** The last checkpoint whose key (largest earlier timestamp) is below {@code timeUs}; 0 when none. */
    int lastBelow(long timeUs) {
        int lo = 0;
        int hi = size;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (keys[mid] < timeUs) lo = mid + 1; else hi = mid;
        }
        return Math.max(0, lo - 1);
    }
}
