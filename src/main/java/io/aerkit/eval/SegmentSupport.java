package io.aerkit.eval;

import io.aerkit.event.EventPacket;
import io.aerkit.lines.SegmentSnapshot;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Support of line segments by the events around them, on any recording (no truth needed).
 *
 * <p>Snapshots are scored every {@value #PERIOD_US} µs (the first snapshot at or after each
 * multiple of the period), or every {@value #PERIOD_EVENTS} events when those come sooner (the
 * first snapshot after that many events since the last one scored): on a fast sensor (an HD
 * street scene at 24 M events/s: 2 ms) a clip of a few ms holds several scored snapshots, where
 * every 20 ms it held one or two, both before the detector's buffer had filled; below 2.5 M
 * events/s the period is 20 ms as before. Each segment is sampled every pixel along its length; a sample is
 * supported when an event fired within {@value #RADIUS_PX} px of it (distance to the pixel's
 * centre) among the last {@value #WINDOW_EVENTS} events before the snapshot, or within the last
 * {@value #WINDOW_US} µs when those events span less. Support is the supported fraction of all
 * segment length. The window follows the activity: a segment that stays put while nothing moves
 * keeps its support, one the edge has left loses it.
 *
 * <p>The chance level is the support of the same segments moved {@value #CHANCE_SHIFT_PX} px along
 * their normals (half the length each way): on a busy or noisy recording chance is high, and
 * support says little unless it is well above it.
 *
 * <p>Feed the events in time order ({@link #addEvents}) and the snapshots ({@link #addSnapshot}) no
 * later than the events after their time: a snapshot is scored when the first event at or after
 * its time arrives (its window holds only the events before it), or at {@link #finish}.
 * Coordinates: segments in the overlay convention (pixel centre at +0.5). Events outside the
 * sensor are skipped and counted ({@link #outside()}).
 */
public final class SegmentSupport {
    public static final long PERIOD_US = 20_000;
    public static final long PERIOD_EVENTS = 50_000;
    public static final int WINDOW_EVENTS = 1000;
    public static final long WINDOW_US = 50_000;
    public static final double RADIUS_PX = 2;
    public static final double CHANCE_SHIFT_PX = 5;

    private final int width;
    private final int height;
    /** Per pixel, the time of its latest event (Long.MIN_VALUE: none yet). */
    private final long[] last;
    /** The times of the last WINDOW_EVENTS events, a ring. */
    private final long[] ring = new long[WINDOW_EVENTS];
    private long seen;
    private long outside;
    private final ArrayDeque<SegmentSnapshot> pending = new ArrayDeque<>();
    private long lastSlot = Long.MIN_VALUE;
    /** Events seen when the last snapshot was taken. */
    private long takenAtSeen;

    private long snapshots;
    private long segments;
    private double length;
    private double supported;
    private double chanceSupported;

    public SegmentSupport(int width, int height) {
        this.width = width;
        this.height = height;
        last = new long[width * height];
        Arrays.fill(last, Long.MIN_VALUE);
    }

    /**
     * Takes a snapshot if it is the first at or after a multiple of the period, or the first after
     * PERIOD_EVENTS events (those added so far) since the last one taken; scored later.
     */
    public void addSnapshot(SegmentSnapshot s) {
        long slot = Math.floorDiv(s.timeUs(), PERIOD_US);
        if (slot <= lastSlot && seen - takenAtSeen < PERIOD_EVENTS) return;
        lastSlot = Math.max(lastSlot, slot);
        takenAtSeen = seen;
        pending.add(s);
    }

    /** Adds events (in time order), scoring each pending snapshot when the stream passes its time. */
    public void addEvents(EventPacket p) {
        long[] ts = p.timestamps();
        short[] xs = p.xs(), ys = p.ys();
        for (int i = p.offset(), end = i + p.size(); i < end; i++) {
            long t = ts[i];
            while (!pending.isEmpty() && t >= pending.peekFirst().timeUs()) score(pending.pollFirst());
            int x = xs[i] & 0xFFFF, y = ys[i] & 0xFFFF;
            if (x >= width || y >= height) {
                outside++;
                continue;
            }
            last[y * width + x] = t;
            ring[(int) (seen++ % WINDOW_EVENTS)] = t;
        }
    }

    /** Scores the snapshots still pending (the stream ended). */
    public void finish() {
        while (!pending.isEmpty()) score(pending.pollFirst());
    }

    private void score(SegmentSnapshot s) {
        long t = s.timeUs();
        // the window: the last WINDOW_EVENTS events, or the last WINDOW_US when they span less
        long oldest = seen >= WINDOW_EVENTS ? ring[(int) (seen % WINDOW_EVENTS)] : Long.MIN_VALUE;
        // (never below MIN_VALUE + 1: MIN_VALUE marks a pixel that never fired)
        long from = Math.max(Long.MIN_VALUE + 1, Math.min(oldest, t - WINDOW_US));
        snapshots++;
        for (int i = 0; i < s.size(); i++) {
            double x1 = s.x1(i), y1 = s.y1(i), x2 = s.x2(i), y2 = s.y2(i);
            double len = Math.hypot(x2 - x1, y2 - y1);
            segments++;
            if (!(len > 0)) continue;
            double nx = -(y2 - y1) / len * CHANCE_SHIFT_PX, ny = (x2 - x1) / len * CHANCE_SHIFT_PX;
            int n = Math.max(1, (int) Math.ceil(len));
            double step = len / n;
            for (int k = 0; k < n; k++) {
                double f = (k + 0.5) / n;
                double sx = x1 + f * (x2 - x1), sy = y1 + f * (y2 - y1);
                if (near(sx, sy, from)) supported += step;
                if (near(sx + nx, sy + ny, from)) chanceSupported += 0.5 * step;
                if (near(sx - nx, sy - ny, from)) chanceSupported += 0.5 * step;
            }
            length += len;
        }
    }

    /** True when a pixel within RADIUS_PX of (sx, sy) fired at or after {@code from}. */
    private boolean near(double sx, double sy, long from) {
        double cx = sx - 0.5, cy = sy - 0.5;
        int x0 = Math.max(0, (int) Math.ceil(cx - RADIUS_PX)), x1 = Math.min(width - 1, (int) Math.floor(cx + RADIUS_PX));
        int y0 = Math.max(0, (int) Math.ceil(cy - RADIUS_PX)), y1 = Math.min(height - 1, (int) Math.floor(cy + RADIUS_PX));
        double r2 = RADIUS_PX * RADIUS_PX;
        for (int y = y0; y <= y1; y++) {
            double dy = y - cy;
            for (int x = x0; x <= x1; x++) {
                double dx = x - cx;
                if (dx * dx + dy * dy <= r2 && last[y * width + x] >= from) return true;
            }
        }
        return false;
    }

    /**
     * Writes the measure's state (pixel times, the event ring, the pending snapshots, the sums) so a
     * checkpointed replay (the Flink job) resumes it exactly.
     */
    public void saveState(io.aerkit.pipeline.StateWriter w) {
        w.tag("segment-support/2").i32(width).i32(height).longs(last).longs(ring);
        w.i64(seen).i64(outside).i64(lastSlot).i64(takenAtSeen).i64(snapshots).i64(segments).f64(length).f64(supported).f64(chanceSupported);
        w.i32(pending.size());
        for (SegmentSnapshot s : pending) {
            int n = s.size();
            long[] ids = new long[n];
            long[] birth = new long[n];
            int[] sup = new int[n];
            double[] c = new double[4 * n];
            for (int i = 0; i < n; i++) {
                ids[i] = s.id(i);
                birth[i] = s.birthUs(i);
                sup[i] = s.support(i);
                c[4 * i] = s.x1(i);
                c[4 * i + 1] = s.y1(i);
                c[4 * i + 2] = s.x2(i);
                c[4 * i + 3] = s.y2(i);
            }
            w.i64(s.timeUs()).longs(ids).doubles(c).ints(sup).longs(birth);
        }
    }

    /** Restores what {@link #saveState} wrote, into a measure of the same sensor size. */
    public void restoreState(io.aerkit.pipeline.StateReader r) {
        r.expectTag("segment-support/2");
        int w = r.i32(), h = r.i32();
        if (w != width || h != height) throw new IllegalStateException("segment support state of a " + w + "x" + h + " sensor, this one is " + width + "x" + height);
        r.longs(last);
        r.longs(ring);
        seen = r.i64();
        outside = r.i64();
        lastSlot = r.i64();
        takenAtSeen = r.i64();
        snapshots = r.i64();
        segments = r.i64();
        length = r.f64();
        supported = r.f64();
        chanceSupported = r.f64();
        int n = r.i32();
        pending.clear();
        for (int k = 0; k < n; k++) {
            long t = r.i64();
            long[] ids = r.longArray();
            pending.add(new SegmentSnapshot(t, ids.length, ids, r.doubleArray(), r.intArray(), r.longArray()));
        }
    }

    public long snapshots() { return snapshots; }
    public long outside() { return outside; }
    /** Supported fraction of all segment length (NaN without any segment). */
    public double support() { return length > 0 ? supported / length : Double.NaN; }
    /** The support of the segments moved CHANCE_SHIFT_PX along their normals. */
    public double chance() { return length > 0 ? chanceSupported / length : Double.NaN; }
    public double segmentsPerSnapshot() { return snapshots > 0 ? (double) segments / snapshots : 0.0; }
    /** Mean segment length, px. */
    public double meanLengthPx() { return segments > 0 ? length / segments : Double.NaN; }

    /** The measures as an ordered map (for JSON): NaN becomes null. */
    public Map<String, Object> report() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("support", nullIfNaN(support()));
        m.put("support_chance", nullIfNaN(chance()));
        m.put("support_snapshots", snapshots);
        m.put("segments_per_snapshot", segmentsPerSnapshot());
        m.put("mean_segment_length_px", nullIfNaN(meanLengthPx()));
        m.put("support_period_us", PERIOD_US);
        m.put("support_period_events", PERIOD_EVENTS);
        if (outside > 0) m.put("support_events_outside_sensor", outside);
        return m;
    }

    private static Double nullIfNaN(double v) { return Double.isNaN(v) ? null : v; }
}
