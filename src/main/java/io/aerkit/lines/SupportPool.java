package io.aerkit.lines;

import java.util.Arrays;

/**
 * The live support regions, recycled: a region that empties goes back to a free list and is
 * reused with a new id, so steady-state operation allocates nothing (the pool grows only when more
 * regions are alive at once than ever before). Ids are unique and increase with birth, so "the
 * oldest region" is the one with the smallest id.
 *
 * <p>Live regions are kept in a dense array for iteration ({@link #active}), with O(1) removal.
 */
public final class SupportPool {
    private SupportRegion[] regions = new SupportRegion[64];
    private int[] free = new int[64];
    private int freeCount;
    private int allocated;
    private int[] active = new int[64];
    private int[] activePos = new int[64];
    private int activeCount;
    private long nextId = 1;
    private long born;
    private long died;

    /** The region in slot {@code index}. */
    public SupportRegion get(int index) { return regions[index]; }

    /** Number of live regions. */
    public int activeCount() { return activeCount; }

    /** The {@code i}-th live region (order changes as regions die). */
    public SupportRegion active(int i) { return regions[active[i]]; }

    public long born() { return born; }
    public long died() { return died; }

    /** A fresh region, born at {@code tUs}, with its local origin at (x, y). */
    SupportRegion create(long tUs, int x, int y) {
        int idx;
        if (freeCount > 0) {
            idx = free[--freeCount];
        } else {
            idx = allocated++;
            if (idx == regions.length) {
                int cap = regions.length * 2;
                regions = Arrays.copyOf(regions, cap);
                active = Arrays.copyOf(active, cap);
                activePos = Arrays.copyOf(activePos, cap);
                free = Arrays.copyOf(free, cap);
            }
            regions[idx] = new SupportRegion(idx);
        }
        SupportRegion r = regions[idx];
        r.start(nextId++, tUs, x, y);
        activePos[idx] = activeCount;
        active[activeCount++] = idx;
        born++;
        return r;
    }

    /** Marks an empty region dead at {@code tUs} and recycles its slot. */
    void kill(SupportRegion r, long tUs) {
        r.deathUs = tUs;
        int pos = activePos[r.index];
        int last = active[--activeCount];
        active[pos] = last;
        activePos[last] = pos;
        free[freeCount++] = r.index;
        died++;
    }

    /** Forgets every region; ids restart at 1. */
    public void clear() {
        for (int i = 0; i < activeCount; i++) free[freeCount++] = active[i];
        activeCount = 0;
        nextId = 1;
        born = 0;
        died = 0;
    }
}
