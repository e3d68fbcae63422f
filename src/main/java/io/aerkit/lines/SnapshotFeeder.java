package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.function.LongConsumer;

/**
 * Feeds a packet's events to an {@link ElisedDetector} and asks for a snapshot at every multiple
 * of the period of event time that the stream passes (one only across a gap with no events), so
 * snapshots depend on event time alone, never on how the stream is cut into packets. Shared by
 * the filters built on the detector.
 */
final class SnapshotFeeder {
    private long nextUs;
    private boolean started;

    void saveState(StateWriter out) { out.bool(started).i64(nextUs); }

    void restoreState(StateReader in) {
        started = in.bool();
        nextUs = in.i64();
    }

    /** Forgets the snapshot clock (the next event starts it again). */
    void reset() { started = false; }

    /**
     * Adds every event of {@code in} inside the detector's sensor to {@code d}, calling
     * {@code snapshot} with each snapshot time before the first event inside the sensor at or
     * after it (events outside are counted, and change nothing: neither the detector nor the clock).
     *
     * @return the number of events outside the sensor (not analysed)
     */
    int feed(EventPacket in, long periodUs, ElisedDetector d, LongConsumer snapshot) {
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        int outside = 0;
        long next = nextUs;
        int i = in.offset(), end = i + in.size();
        final int w = d.width, h = d.height;
        while (i < end) {
            long ti = t[i];
            // an event outside the sensor is not analysed, and does not move the snapshot clock
            // either (within a run, addRun skips it after its time test; here it is the event a
            // run stopped at)
            if ((xs[i] & 0xFFFF) >= w || (ys[i] & 0xFFFF) >= h) {
                outside++;
                i++;
                continue;
            }
            if (!started) {
                next = (Math.floorDiv(ti, periodUs) + 1) * periodUs;
                started = true;
            }
            if (ti >= next) {
                snapshot.accept(next);
                // past ti: the event is processed next
                next = ti >= next + periodUs ? (Math.floorDiv(ti, periodUs) + 1) * periodUs : next + periodUs;
            }
            i = d.addRun(t, xs, ys, ps, i, end, next);
            outside += d.runOutside;
        }
        nextUs = next;
        return outside;
    }
}
