package io.aerkit.io;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.TriggerPacket;

import java.util.Arrays;

/**
 * A seek index that readers of formats without one build on their first pass: for each restart
 * point (a chunk or packet start) its file offset, the largest timestamp kept before it, and a few
 * longs of decoder state needed to restart decoding there exactly as the first pass did.
 */
public final class ResumeIndex {
    private final int cols;
    private long[] v;
    private int size;
    private long end;

    /** @param stateWords decoder state longs per entry */
    public ResumeIndex(int stateWords) {
        cols = stateWords + 2;
        v = new long[cols * 64];
    }

    /** Starts over with one entry at {@code first} and the given initial state. */
    public void reset(long first, long... initialState) {
        size = 0;
        add(first, Long.MIN_VALUE, initialState);
        end = first;
    }

    /** File offset up to which the first pass has indexed. */
    public long end() { return end; }

    public void setEnd(long e) { end = e; }

    public int size() { return size; }

    /** Adds a restart point (ignored unless beyond the last one). */
    public void add(long offset, long maxTimeBefore, long... state) {
        if (state.length != cols - 2) throw new IllegalArgumentException("expected " + (cols - 2) + " state words");
        if (size > 0 && offset <= v[(size - 1) * cols]) return;
        if ((size + 1) * cols > v.length) v = Arrays.copyOf(v, v.length * 2);
        int b = size * cols;
        v[b] = offset;
        v[b + 1] = maxTimeBefore;
        System.arraycopy(state, 0, v, b + 2, state.length);
        size++;
    }

    /** The last entry before which everything kept is earlier than {@code t} (0 when none). */
    public int entryBefore(long t) {
        for (int e = size - 1; e > 0; e--) if (v[e * cols + 1] < t) return e;
        return 0;
    }

    public long offset(int e) { return v[e * cols]; }

    public long state(int e, int word) { return v[e * cols + 2 + word]; }

    /**
     * Removes the data earlier than {@code t} from a chunk decoded after a seek (each stream sorted);
     * returns true when it removed any or the chunk is empty (keep filtering the next chunk).
     */
    public static boolean dropBefore(Batch chunk, long t) {
        boolean any = false;
        EventPacket ev = chunk.events();
        int cut = ev.lowerBound(t);
        if (cut > 0) {
            int rest = ev.size() - cut;
            System.arraycopy(ev.timestamps(), cut, ev.timestamps(), 0, rest);
            System.arraycopy(ev.xs(), cut, ev.xs(), 0, rest);
            System.arraycopy(ev.ys(), cut, ev.ys(), 0, rest);
            System.arraycopy(ev.polarities(), cut, ev.polarities(), 0, rest);
            ev.setSize(rest);
            any = true;
        }
        any |= chunk.frames().removeIf((Frame f) -> f.timestampUs() < t);
        ImuPacket im = chunk.imu();
        if (im.size() > 0 && im.t(0) < t) {
            ImuPacket keep = new ImuPacket();
            for (int i = 0; i < im.size(); i++) if (im.t(i) >= t) keep.addFrom(im, i);
            im.clear();
            im.addAll(keep);
            any = true;
        }
        TriggerPacket tr = chunk.triggers();
        if (tr.size() > 0 && tr.t(0) < t) {
            TriggerPacket keep = new TriggerPacket();
            for (int i = 0; i < tr.size(); i++) if (tr.t(i) >= t) keep.add(tr.t(i), tr.type(i));
            tr.clear();
            tr.addAll(keep);
            any = true;
        }
        return any || chunk.isEmpty();
    }
}
