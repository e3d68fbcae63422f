package io.aerkit.track;

import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.AbstractEventFilter;

/**
 * What the frame-seeded trackers' filters ({@code icp}, {@code emicp}) share: they want and need
 * APS frames, pass every event unchanged, hand each event inside the sensor to their tracker
 * while it has features (the others counted as "outside_sensor"), and every publish period of
 * event time publish their features' updates and drop starved features. The publication
 * schedule, the id counter, the frame count and the lost-feature counts live here; each
 * subclass saves and restores them with its tracker's state.
 */
abstract class FrameTrackerFilter extends AbstractEventFilter {
    protected final TrackBuffer updates = new TrackBuffer();
    protected final DropCounts lost = new DropCounts();
    protected int nextId;
    protected long nextPublishUs = Long.MIN_VALUE;
    protected long framesSeen;

    protected FrameTrackerFilter(String name, String description) {
        super(name, description);
        results.declare(TrackUpdates.KIND);
        results.declare(TrackUpdates.POSE_KIND);
    }

    /** The spinning star: corners on the first frame, fast motion. */
    @Override
    public String exampleScene() { return "rotating-star"; }

    @Override
    public boolean wantsFrames() { return true; }

    @Override
    public boolean needsFrames() { return true; }

    /** Lost features by reason. */
    public DropCounts lostCounts() { return lost; }

    /** The publication period in µs of event time (the filter's {@code publishUs}). */
    protected abstract long publishPeriodUs();

    /** Copies the parameters' current values into the tracker's settings. */
    protected abstract void applyParameters();

    /** True while the tracker has features to feed. */
    protected abstract boolean tracking();

    /** One event inside the sensor, to the tracker. */
    protected abstract void event(long t, int x, int y);

    /** Publishes the updates gathered since the last publication. */
    protected abstract void publishUpdates();

    /** Drops the features that had no event for too long before {@code t}. */
    protected abstract void dropStarved(long t);

    /** Forgets the schedule, ids, frame count, updates and counts (part of {@link #reset}). */
    protected final void clearTrackState() {
        updates.clear();
        lost.clear();
        drops.clear();
        nextId = 0;
        nextPublishUs = Long.MIN_VALUE;
        framesSeen = 0;
    }

    @Override
    public final EventPacket filterPacket(EventPacket in) {
        if (!isInitialized()) throw new IllegalStateException(name() + " was not initialised with a sensor geometry");
        int n = in.size();
        if (n == 0) return in;
        applyParameters();
        int w = geometry().width();
        int h = geometry().height();
        int outside = 0;
        for (int i = 0; i < n; i++) {
            long t = in.t(i);
            if (t >= nextPublishUs) tick(t);
            int x = in.x(i) & 0xFFFF;
            int y = in.y(i) & 0xFFFF;
            if (x >= w || y >= h) {
                outside++;
                continue;
            }
            if (tracking()) event(t, x, y);
        }
        if (outside > 0) drops.add("outside_sensor", outside);
        return in;
    }

    /** Event time reached {@code t}: publish the periods before it, drop starved features. */
    protected final void tick(long t) {
        long period = publishPeriodUs();
        if (nextPublishUs != Long.MIN_VALUE) {
            publishUpdates();
            dropStarved(t);
        }
        nextPublishUs = Math.floorDiv(t, period) * period + period;
    }

    @Override
    public void finish() {
        if (isInitialized() && updates.size() > 0) publishUpdates();
    }
}
