package io.aerkit.track;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * The last {@link #SIZE} positions of a feature, for drawing its trail: a ring of positions at
 * least {@code spacingUs} apart in time, the newest position replacing the newest entry while it
 * is closer than that. Shared by the trackers that publish {@link TrackUpdates}.
 */
final class Trail {
    /** Positions kept. */
    static final int SIZE = 48;
    private final float[] xs = new float[SIZE];
    private final float[] ys = new float[SIZE];
    private final long[] ts = new long[SIZE];
    private int count;
    private int head;

    /** The feature is at (x, y) at {@code tUs}. */
    void add(long tUs, double x, double y, int spacingUs) {
        if (count > 0 && tUs - ts[(head + SIZE - 1) % SIZE] < spacingUs) {
            int last = (head + SIZE - 1) % SIZE;
            xs[last] = (float) x;
            ys[last] = (float) y;
            return;
        }
        xs[head] = (float) x;
        ys[head] = (float) y;
        ts[head] = tUs;
        head = (head + 1) % SIZE;
        if (count < SIZE) count++;
    }

    /** The positions, oldest first, into xy (x0, y0, x1, ...); returns how many. */
    int copy(float[] xy) {
        for (int k = 0; k < count; k++) {
            int i = (head - count + k + 2 * SIZE) % SIZE;
            xy[2 * k] = xs[i];
            xy[2 * k + 1] = ys[i];
        }
        return count;
    }

    void save(StateWriter out) {
        out.floats(xs).floats(ys).longs(ts).i32(count).i32(head);
    }

    void restore(StateReader in) {
        in.floats(xs);
        in.floats(ys);
        in.longs(ts);
        count = in.i32();
        head = in.i32();
    }
}
