package io.aerkit.io.aedat4;

import java.util.ArrayDeque;
import java.util.function.BooleanSupplier;

/**
 * The parts of one reader's lanes: at most {@code limit} of them, made when first needed (so that
 * opening a file stays cheap) and reused. Memory is bounded by the limit, whatever the file.
 * Thread-safe: lanes take parts, the reader returns them.
 */
final class PartPool {
    private final PacketLayout layout;
    private final int capacity;
    private final int limit;
    /** Parts not in use (guarded by itself; lanes wait on it for one). */
    private final ArrayDeque<Part> free;
    /** Parts made so far (at most limit); guarded by free. */
    private int made;

    /** Parts for events of {@code capacity} each, at most {@code limit} of them. */
    PartPool(PacketLayout layout, int capacity, int limit) {
        this.layout = layout;
        this.capacity = capacity;
        this.limit = limit;
        free = new ArrayDeque<>(limit);
    }

    /** A free part, made if fewer than the limit exist; null when none is free now. */
    Part poll() {
        synchronized (free) {
            Part p = free.poll();
            if (p == null && made < limit) {
                made++;
                p = new Part(layout, capacity);
            }
            return p;
        }
    }

    /** A free part, waiting while every part is in use; null once {@code stopping} (see {@link #wakeAll}). */
    Part take(BooleanSupplier stopping) throws InterruptedException {
        synchronized (free) {
            while (!stopping.getAsBoolean()) {
                Part p = poll();
                if (p != null) return p;
                free.wait();
            }
            return null;
        }
    }

    void release(Part p) {
        synchronized (free) {
            free.add(p);
            free.notifyAll();
        }
    }

    /** Wakes the lanes waiting in {@link #take}, so that they see a stop. */
    void wakeAll() {
        synchronized (free) {
            free.notifyAll();
        }
    }
}
