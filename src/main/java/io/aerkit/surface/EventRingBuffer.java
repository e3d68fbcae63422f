package io.aerkit.surface;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * The last {@code capacity} events as pixel indices (and times), oldest first. Purging is by
 * count: pushing into a full buffer evicts the oldest event. Because the buffer always spans the
 * same number of events, whatever the scene's speed, what it holds covers the same stretch of an
 * edge's travel at any speed.
 *
 * <p>Not thread-safe. No allocation after construction.
 */
public final class EventRingBuffer {
    // read through pixels(), times(), head() and size() by per-event loops that push with these
    // in locals (io.aerkit.lines.ElisedFusedLoop; it writes head and size back with setPosition
    // before returning, and does not keep evictedTimeUs)
    private final int[] pixel;
    private final long[] timeUs;
    private int head;
    private int size;
    private long evictedTimeUs;

    public EventRingBuffer(int capacity) {
        if (capacity < 1) throw new IllegalArgumentException("buffer capacity must be >= 1, got " + capacity);
        pixel = new int[capacity];
        timeUs = new long[capacity];
    }

    public int capacity() { return pixel.length; }
    public int size() { return size; }

    /**
     * The slots, for a per-event loop that pushes with them in locals (as {@link #push} does) and
     * writes {@link #setPosition} back before anything else reads the buffer: event i (oldest
     * first) at {@code (head() + i) % capacity()}.
     */
    public int[] pixels() { return pixel; }

    /** The slots' times ({@link #pixels()}). */
    public long[] times() { return timeUs; }

    /** The slot of the oldest event. */
    public int head() { return head; }

    /** Sets the oldest event's slot and the number of events, after pushes into {@link #pixels()}, {@link #times()}. */
    public void setPosition(int head, int size) {
        if (head < 0 || head >= pixel.length || size < 0 || size > pixel.length)
            throw new IllegalArgumentException("head " + head + ", size " + size + " in a buffer of " + pixel.length);
        this.head = head;
        this.size = size;
    }
    public boolean isFull() { return size == pixel.length; }

    /**
     * Appends an event; when the buffer was full, the oldest event leaves and its pixel index is
     * returned (its time is then {@link #evictedTimeUs()}), else -1. io.aerkit.lines.ElisedFusedLoop repeats
     * this in its own loop: a change here belongs there too.
     */
    public int push(int pixelIndex, long tUs) {
        int cap = pixel.length;
        int slot = head + size;
        if (slot >= cap) slot -= cap;
        int evicted = -1;
        if (size == cap) {
            evicted = pixel[head];
            evictedTimeUs = timeUs[head];
            head = head + 1 == cap ? 0 : head + 1;
        } else {
            size++;
        }
        pixel[slot] = pixelIndex;
        timeUs[slot] = tUs;
        return evicted;
    }

    /** Time of the event evicted by the last {@link #push} that returned an index. */
    public long evictedTimeUs() { return evictedTimeUs; }

    /** Time of the oldest buffered event; the buffer must not be empty. */
    public long oldestTimeUs() {
        if (size == 0) throw new IllegalStateException("buffer is empty");
        return timeUs[head];
    }

    /** Pixel index of the {@code i}-th oldest buffered event. */
    public int pixelAt(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException(i + " of " + size);
        int k = head + i;
        return pixel[k >= pixel.length ? k - pixel.length : k];
    }

    /** Writes the events held, their order and the last eviction's time. */
    public void saveState(StateWriter out) {
        out.i32(head).i32(size).i64(evictedTimeUs).ints(pixel).longs(timeUs);
    }

    /** Reads what {@link #saveState} wrote; an IllegalStateException when it was another capacity's. */
    public void restoreState(StateReader in) {
        int h = in.i32(), n = in.i32();
        long ev = in.i64();
        in.ints(pixel);
        in.longs(timeUs);
        if (h < 0 || h >= pixel.length || n < 0 || n > pixel.length)
            throw new IllegalStateException("ring buffer state with head " + h + " and size " + n + " in a buffer of " + pixel.length);
        head = h;
        size = n;
        evictedTimeUs = ev;
    }

    public void clear() {
        head = 0;
        size = 0;
    }
}
