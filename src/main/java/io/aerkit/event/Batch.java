package io.aerkit.event;

import java.util.ArrayList;
import java.util.List;

/**
 * Everything a recording carries over one span of time: polarity events, APS frames, IMU samples
 * and triggers, each sorted by time. Readers fill a caller-owned batch ({@link #clear()} keeps the
 * capacity); the pipeline hands the events to filters and the frames and IMU samples to filters
 * that ask for them, interleaved in time order.
 */
public final class Batch {
    private final EventPacket events;
    private final List<Frame> frames = new ArrayList<>();
    private final ImuPacket imu = new ImuPacket();
    private final TriggerPacket triggers = new TriggerPacket();

    public Batch() { this(new EventPacket(1 << 14)); }

    public Batch(EventPacket events) { this.events = events; }

    public EventPacket events() { return events; }
    public List<Frame> frames() { return frames; }
    public ImuPacket imu() { return imu; }
    public TriggerPacket triggers() { return triggers; }

    public boolean isEmpty() {
        return events.isEmpty() && frames.isEmpty() && imu.isEmpty() && triggers.isEmpty();
    }

    public void clear() {
        events.clear();
        frames.clear();
        imu.clear();
        triggers.clear();
    }

    /** Smallest timestamp in the batch, or Long.MAX_VALUE when empty. */
    public long firstTimestamp() {
        long m = Long.MAX_VALUE;
        if (!events.isEmpty()) m = Math.min(m, events.firstTimestamp());
        if (!frames.isEmpty()) m = Math.min(m, frames.get(0).timestampUs());
        if (!imu.isEmpty()) m = Math.min(m, imu.t(0));
        if (!triggers.isEmpty()) m = Math.min(m, triggers.t(0));
        return m;
    }

    /** Largest timestamp in the batch, or Long.MIN_VALUE when empty. */
    public long lastTimestamp() {
        long m = Long.MIN_VALUE;
        if (!events.isEmpty()) m = Math.max(m, events.lastTimestamp());
        if (!frames.isEmpty()) m = Math.max(m, frames.get(frames.size() - 1).timestampUs());
        if (!imu.isEmpty()) m = Math.max(m, imu.t(imu.size() - 1));
        if (!triggers.isEmpty()) m = Math.max(m, triggers.t(triggers.size() - 1));
        return m;
    }
}
