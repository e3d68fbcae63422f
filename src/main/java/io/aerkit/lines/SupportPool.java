package io.aerkit.lines;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/**
 * The live support regions, recycled: a region that empties goes back to a free list and is
 * reused with a new id, so steady-state operation allocates nothing (the pool grows only when more
 * regions are alive at once than ever before). Ids are unique and increase with birth, so "the
 * oldest region" is the one with the smallest id.
 *
 * <p>Live regions are kept in a dense array for iteration ({@link #active}), with O(1) removal.
 * Membership changes ({@link #attach}, {@link #detach}, {@link #merge}) keep the pixel map's
 * labels and member lists and the regions' moments consistent; an emptied region dies.
 */
public final class SupportPool {
    private final LevelLineMap map;
    private final int width;
    private SupportRegion[] regions = new SupportRegion[64];
    private int[] free = new int[64];
    private int freeCount;
    private int allocated;
    private int[] active = new int[64];
    private int[] activePos = new int[64];
    /**
     * Per slot, its region's member count (kept beside the regions by every attach, detach and
     * merge), so a pass over the live regions that wants only the large ones (a snapshot's
     * report: a few of the hundreds alive on a real recording) reads a dense array instead of
     * every region object.
     */
    private int[] sizes = new int[64];
    private int activeCount;
    /**
     * The member count from which a region is "large" (the snapshot report's minSupport), and a
     * counter that changes whenever the set of large live regions, or the order of their ids,
     * may have changed: a size reaching or leaving largeMin, a large region emptied, a merge that
     * gives a large region the other's id, a new largeMin, {@link #clear}, {@link #restoreState}. The
     * report keeps its list of large regions while the counter stays (ElisedDetector.emit), so a
     * snapshot reads only those, not the hundreds of small ones.
     */
    private int largeMin = Integer.MAX_VALUE;
    private long largeEpoch;
    private long nextId = 1;
    private long born;
    private long died;

    /** A pool for the regions over {@code map}, whose member lists it maintains. */
    public SupportPool(LevelLineMap map) {
        this.map = map;
        this.width = map.width;
    }

    /** The region in slot {@code index}. */
    public SupportRegion get(int index) { return regions[index]; }

    /** Number of live regions. */
    public int activeCount() { return activeCount; }

    /** The {@code i}-th live region (order changes as regions die). */
    public SupportRegion active(int i) { return regions[active[i]]; }

    /** The slot of the {@code i}-th live region. */
    int activeSlot(int i) { return active[i]; }

    /** The member count of the region in slot {@code index} (its {@link SupportRegion#size()}). */
    int sizeOf(int index) { return sizes[index]; }

    /** Sets the count from which a region is large (see {@link #largeEpoch}). */
    void setLargeMin(int n) {
        if (n != largeMin) {
            largeMin = n;
            largeEpoch++;
        }
    }

    /** Changes whenever the set of live regions of at least largeMin members, or their ids, may have changed. */
    long largeEpoch() { return largeEpoch; }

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
                sizes = Arrays.copyOf(sizes, cap);
            }
            regions[idx] = new SupportRegion(idx);
        }
        SupportRegion r = regions[idx];
        r.start(nextId++, tUs, x, y);
        sizes[idx] = 0;
        activePos[idx] = activeCount;
        active[activeCount++] = idx;
        // an empty region is large only for a threshold of 0 or below
        if (largeMin <= 0) largeEpoch++;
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
        if (largeMin <= 0) largeEpoch++;
        died++;
    }

    /** Forgets every region; ids restart at 1. */
    public void clear() {
        for (int i = 0; i < activeCount; i++) free[freeCount++] = active[i];
        activeCount = 0;
        largeEpoch++;
        nextId = 1;
        born = 0;
        died = 0;
    }

    /**
     * Writes every slot ever allocated (live and free: a free slot's counters carry into the
     * region that reuses it), the free list, the live order and the counters.
     */
    void saveState(StateWriter out) {
        out.i32(regions.length).i32(allocated);
        for (int i = 0; i < allocated; i++) regions[i].saveState(out);
        out.ints(free, 0, freeCount).ints(active, 0, activeCount).ints(activePos, 0, allocated);
        out.i64(nextId).i64(born).i64(died);
    }

    void restoreState(StateReader in) {
        int cap = in.i32(), n = in.i32();
        if (cap < 1 || n < 0 || n > cap || cap > (1 << 28))
            throw new IllegalStateException("region pool state with " + n + " of " + cap + " slots");
        // read into new arrays, taken only once all is read: a damaged state leaves the pool as it was
        SupportRegion[] rs = new SupportRegion[cap];
        int[] fr = new int[cap], ac = new int[cap], pos = new int[cap];
        for (int i = 0; i < n; i++) {
            rs[i] = new SupportRegion(i);
            rs[i].restoreState(in);
        }
        int nf = readSlots(in, fr, n), na = readSlots(in, ac, n);
        if (nf + na != n)
            throw new IllegalStateException("region pool state: " + nf + " free and " + na + " live of " + n + " slots");
        in.ints(pos, 0, n);
        long id = in.i64(), b = in.i64(), d = in.i64();
        int[] sz = new int[cap];
        for (int i = 0; i < n; i++) sz[i] = rs[i].size();
        regions = rs;
        sizes = sz;
        free = fr;
        active = ac;
        activePos = pos;
        allocated = n;
        freeCount = nf;
        activeCount = na;
        nextId = id;
        born = b;
        died = d;
        largeEpoch++;
    }

    /** An array of slot numbers, each below n, into dst; returns its length. */
    private static int readSlots(StateReader in, int[] dst, int n) {
        int[] a = in.intArray();
        if (a.length > n) throw new IllegalStateException("region pool state: " + a.length + " slots listed of " + n);
        for (int v : a) if (v < 0 || v >= n) throw new IllegalStateException("region pool state: slot " + v + " of " + n);
        System.arraycopy(a, 0, dst, 0, a.length);
        return a.length;
    }

    void attach(int p, SupportRegion r) {
        int y = map.row(p);
        attach(p, p - y * width, y, r);
    }

    /** Adds pixel p = (x, y) to r (coordinates passed in: the division is costly per event). */
    void attach(int p, int x, int y, SupportRegion r) {
        LevelLineMap m = map;
        m.setLabel(p, r.index);
        m.setPrev(p, LevelLineMap.NONE);
        m.setNext(p, r.head);
        if (r.head != LevelLineMap.NONE) m.setPrev(r.head, p);
        r.head = p;
        long t = m.timeUs(p);
        m.accountedUs[p] = t;
        r.accumulate(x, y, t, m.c2(p), m.s2(p), m.weight(p), 1);
        sizes[r.index] = (int) r.count;
        if (r.count == largeMin) largeEpoch++;
        r.lastUs = Math.max(r.lastUs, t);
        r.minMemberUs = Math.min(r.minMemberUs, t);
        r.oldestBoundUs = Math.min(r.oldestBoundUs, t);
        if (r.needsRecompute()) r.recompute(m);
    }

    void detach(int p, long tUs) {
        int y = map.row(p);
        detach(p, p - y * width, y, tUs);
    }

    void detach(int p, int x, int y, long tUs) {
        LevelLineMap m = map;
        SupportRegion r = regions[m.label(p)];
        r.accumulate(x, y, m.accountedUs[p], m.c2(p), m.s2(p), m.weight(p), -1);
        sizes[r.index] = (int) r.count;
        if (r.count == largeMin - 1) largeEpoch++;
        settle(m.cell, p);
        int pr = m.prev(p), nx = m.next(p);
        if (pr != LevelLineMap.NONE) m.setNext(pr, nx); else r.head = nx;
        if (nx != LevelLineMap.NONE) m.setPrev(nx, pr);
        m.setLabel(p, LevelLineMap.NONE);
        m.setNext(p, LevelLineMap.NONE);
        m.setPrev(p, LevelLineMap.NONE);
        if (r.count == 0) kill(r, tUs);
        else if (r.needsRecompute()) r.recompute(m);
    }

    /**
     * A pending re-firing of pixel p settles: the pixel leaves its region with its latest time and
     * weight (without a branch: whether the pixel is pending is data; pend is -1 when it is, else 0).
     */
    private static void settle(int[] cell, int p) {
        int c = LevelLineMap.CELL * p;
        int st = cell[c];
        int pend = (st << (31 - LevelLineMap.DIRTY_BIT)) >> 31;
        cell[c] = st & ~LevelLineMap.DIRTY;
        cell[c + LevelLineMap.W] = (cell[c + LevelLineMap.PENDING_W] & pend) | (cell[c + LevelLineMap.W] & ~pend);
    }

    /**
     * Detaches every member of r, which dies: what {@link #detach} does to each member's cell,
     * without the removals from r's sums (and the recomputes they call for), which nothing reads
     * once r is dead. The other regions and every member's cell end as a detach of each would
     * leave them; only the dead slot's sums differ (a reused slot starts them afresh).
     */
    void dissolve(SupportRegion r, long tUs) {
        emptyInto(r, null, tUs);
    }

    /**
     * Moves every member of r, in list order, into {@code into} as a {@link #detach} and an
     * {@link #attach} would (so into's sums get the same additions and recompute at the same
     * points), or out of any region for null, and kills r, whose own sums are not kept: nothing
     * reads them once it is dead (their removals were half of a merge's work), and a reused slot
     * starts them afresh.
     */
    private void emptyInto(SupportRegion r, SupportRegion into, long tUs) {
        LevelLineMap m = map;
        int[] cell = m.cell;
        int p = r.head;
        while (p != LevelLineMap.NONE) {
            int nx = m.next(p);
            settle(cell, p);
            if (into != null) {
                attach(p, into);
            } else {
                m.setLabel(p, LevelLineMap.NONE);
                m.setNext(p, LevelLineMap.NONE);
                m.setPrev(p, LevelLineMap.NONE);
            }
            p = nx;
        }
        r.head = LevelLineMap.NONE;
        if (r.count >= largeMin) largeEpoch++;
        r.count = 0;
        sizes[r.index] = 0;
        r.m00 = r.m10 = r.m01 = r.m20 = r.m11 = r.m02 = 0;
        r.version++;
        kill(r, tUs);
    }

    /** Merges two regions; the survivor holds the pixels and the older id and birth time. */
    SupportRegion merge(SupportRegion a, SupportRegion b, long tUs) {
        SupportRegion big = a.count >= b.count ? a : b;
        SupportRegion small = big == a ? b : a;
        long id = Math.min(a.id, b.id);
        long birth = Math.min(a.birthUs, b.birthUs);
        emptyInto(small, big, tUs);
        if (big.count >= largeMin && big.id != id) largeEpoch++;
        big.id = id;
        big.birthUs = birth;
        return big;
    }
}
