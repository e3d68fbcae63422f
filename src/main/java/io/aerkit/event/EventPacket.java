package io.aerkit.event;

import java.util.Arrays;

/**
 * A packet of polarity events stored as a struct of arrays: timestamp (int64 µs), x, y (origin
 * top-left, x right, y down) and polarity (1 = ON, 0 = OFF).
 *
 * <p>A packet owns growable primitive arrays and is meant to be reused: {@link #clear()} keeps the
 * capacity. A <em>view</em> ({@link #slice}, {@link #sliceByTime}) shares the arrays of its parent
 * over a window {@code [offset, offset + size)} and copies nothing; views are read-only (appending
 * to one throws). Hot loops should read the raw arrays ({@link #timestamps()}, ...) from
 * {@link #offset()} to {@link #offset()} {@code + } {@link #size()}.
 *
 * <p>Not thread-safe; a packet belongs to one thread at a time.
 */
public final class EventPacket {
    private static final int DEFAULT_CAPACITY = 1024;

    private long[] t;
    private short[] x;
    private short[] y;
    private byte[] p;
    private int offset;
    private int size;
    private final boolean view;

    /** An empty packet with a default capacity. */
    public EventPacket() {
        this(DEFAULT_CAPACITY);
    }

    /** An empty packet that can hold {@code capacity} events before it grows. */
    public EventPacket(int capacity) {
        if (capacity < 0) throw new IllegalArgumentException("capacity must be >= 0, got " + capacity);
        t = new long[capacity];
        x = new short[capacity];
        y = new short[capacity];
        p = new byte[capacity];
        view = false;
    }

    private EventPacket(EventPacket parent, int from, int to) {
        t = parent.t;
        x = parent.x;
        y = parent.y;
        p = parent.p;
        offset = parent.offset + from;
        size = to - from;
        view = true;
    }

    public int size() { return size; }
    public boolean isEmpty() { return size == 0; }
    public int capacity() { return t.length - offset; }
    public boolean isView() { return view; }
    /** Index in the raw arrays of this packet's first event. */
    public int offset() { return offset; }

    /** Raw timestamp array (µs); valid indices are {@code offset() .. offset()+size()-1}. */
    public long[] timestamps() { return t; }
    public short[] xs() { return x; }
    public short[] ys() { return y; }
    /** Raw polarity array: 1 = ON, 0 = OFF. */
    public byte[] polarities() { return p; }

    public long t(int i) { return t[offset + checkIndex(i)]; }
    public int x(int i) { return x[offset + checkIndex(i)]; }
    public int y(int i) { return y[offset + checkIndex(i)]; }
    public boolean on(int i) { return p[offset + checkIndex(i)] != 0; }

    /** Timestamp of the first event; the packet must not be empty. */
    public long firstTimestamp() { return t(0); }
    /** Timestamp of the last event; the packet must not be empty. */
    public long lastTimestamp() { return t(size - 1); }

    private int checkIndex(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException("event " + i + " of " + size);
        return i;
    }

    /** Removes all events, keeping the capacity. */
    public EventPacket clear() {
        checkWritable();
        size = 0;
        return this;
    }

    /** Appends one event, growing the arrays when needed (amortised O(1), no allocation otherwise). */
    public void add(long timestampUs, int xPix, int yPix, boolean on) {
        checkWritable();
        if (size == t.length) grow(size + 1);
        t[size] = timestampUs;
        x[size] = (short) xPix;
        y[size] = (short) yPix;
        p[size] = on ? (byte) 1 : (byte) 0;
        size++;
    }

    /** Appends the event at index {@code i} of {@code src}. */
    public void addFrom(EventPacket src, int i) {
        int j = src.offset + src.checkIndex(i);
        add(src.t[j], src.x[j], src.y[j], src.p[j] != 0);
    }

    /** Appends all events of {@code src}. */
    public void addAll(EventPacket src) {
        checkWritable();
        ensureCapacity(size + src.size);
        System.arraycopy(src.t, src.offset, t, size, src.size);
        System.arraycopy(src.x, src.offset, x, size, src.size);
        System.arraycopy(src.y, src.offset, y, size, src.size);
        System.arraycopy(src.p, src.offset, p, size, src.size);
        size += src.size;
    }

    /**
     * Exchanges the contents (arrays and sizes) of two owning packets in O(1): a decoder can hand
     * a whole decoded chunk to a consumer without copying it (double buffering).
     */
    public void swapContents(EventPacket other) {
        checkWritable();
        other.checkWritable();
        long[] t2 = t; t = other.t; other.t = t2;
        short[] x2 = x; x = other.x; other.x = x2;
        short[] y2 = y; y = other.y; other.y = y2;
        byte[] p2 = p; p = other.p; other.p = p2;
        int s2 = size; size = other.size; other.size = s2;
    }

    /**
     * Appends the events of {@code src} whose entry in {@code keep} is 1 ({@code keep[i]} belongs to
     * {@code src}'s event i and must be 0 or 1). Branch-free, so selection filters cost about a
     * nanosecond per event whatever fraction they pass.
     */
    public void addSelected(EventPacket src, byte[] keep) {
        checkWritable();
        int n = src.size;
        ensureCapacity(size + n + 1);
        long[] st = src.t;
        short[] sx = src.x;
        short[] sy = src.y;
        byte[] sp = src.p;
        int k = size;
        int o = src.offset;
        for (int i = 0; i < n; i++) {
            int j = o + i;
            t[k] = st[j];
            x[k] = sx[j];
            y[k] = sy[j];
            p[k] = sp[j];
            k += keep[i];
        }
        size = k;
    }

    /** Makes room for at least {@code capacity} events. */
    public void ensureCapacity(int capacity) {
        checkWritable();
        if (capacity > t.length) grow(capacity);
    }

    /**
     * Sets the number of events after the caller wrote the raw arrays directly (decoders do this
     * after {@link #ensureCapacity}).
     */
    public void setSize(int newSize) {
        checkWritable();
        if (newSize < 0 || newSize > t.length) {
            throw new IllegalArgumentException("size " + newSize + " outside 0.." + t.length);
        }
        size = newSize;
    }

    private void grow(int min) {
        int cap = Math.max(min, Math.max(16, t.length + (t.length >> 1)));
        t = Arrays.copyOf(t, cap);
        x = Arrays.copyOf(x, cap);
        y = Arrays.copyOf(y, cap);
        p = Arrays.copyOf(p, cap);
    }

    private void checkWritable() {
        if (view) throw new UnsupportedOperationException("a packet view is read-only");
    }

    /** A view of events {@code [from, to)} by index, sharing this packet's arrays. */
    public EventPacket slice(int from, int to) {
        if (from < 0 || to > size || from > to) {
            throw new IndexOutOfBoundsException("slice [" + from + ", " + to + ") of " + size);
        }
        return new EventPacket(this, from, to);
    }

    /**
     * A view of the events with {@code fromUs <= t < toUs} (half-open), found by binary search;
     * the packet must be sorted by time.
     */
    public EventPacket sliceByTime(long fromUs, long toUs) {
        int a = lowerBound(fromUs);
        int b = Math.max(a, lowerBound(toUs));
        return new EventPacket(this, a, b);
    }

    /** Index of the first event with {@code t >= timeUs} (size() when none). */
    public int lowerBound(long timeUs) {
        int lo = offset;
        int hi = offset + size;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (t[mid] < timeUs) lo = mid + 1; else hi = mid;
        }
        return lo - offset;
    }

    /** A new packet owning a copy of these events. */
    public EventPacket copy() {
        EventPacket c = new EventPacket(Math.max(size, 1));
        c.addAll(this);
        return c;
    }

    /** True when both hold the same events in the same order. */
    public boolean contentEquals(EventPacket o) {
        if (o.size != size) return false;
        for (int i = 0; i < size; i++) {
            int a = offset + i;
            int b = o.offset + i;
            if (t[a] != o.t[b] || x[a] != o.x[b] || y[a] != o.y[b] || p[a] != o.p[b]) return false;
        }
        return true;
    }

    /** Number of ON events. */
    public int countOn() {
        int n = 0;
        for (int i = offset, e = offset + size; i < e; i++) n += p[i];
        return n;
    }

    @Override
    public String toString() {
        return size == 0 ? "EventPacket[0]"
                : "EventPacket[" + size + ", t=" + t[offset] + ".." + t[offset + size - 1] + "]";
    }
}
