package io.aerkit.pipeline;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.function.Consumer;

/**
 * Runs filters in order: each filter's output is the next one's input. Disabled filters pass
 * their input through. Counts events in and out and the time spent in each filter.
 *
 * <p>{@link #process(Batch, Consumer)} interleaves frames and IMU samples with the events in time
 * order: the events before a frame's timestamp go through the whole chain, then the frame goes to
 * the filters that want frames, then the rest of the events.
 *
 * <p>{@link #saveState}/{@link #restoreState} checkpoint the whole chain between packets (a
 * distributed job's checkpoint, the viewer's seek): per stage its label, filter name, enabled
 * flag, counters, the filter's {@link EventFilter#dropped()} counts and the filter's own state.
 *
 * <p>Threading: one thread runs the chain; {@link Stage#setEnabled} may be called from any thread;
 * adding, removing or moving stages must happen on the running thread or between runs.
 */
public final class FilterChain {
    /** One filter in a chain, with its label (unique in the chain) and counters. */
    public static final class Stage {
        private final EventFilter filter;
        private final String label;
        private volatile boolean enabled = true;
        private long eventsIn;
        private long eventsOut;
        private long nanos;

        Stage(EventFilter filter, String label) {
            this.filter = filter;
            this.label = label;
        }

        public EventFilter filter() { return filter; }
        /** The filter's name, suffixed "-2", "-3" ... when the chain holds the same filter again. */
        public String label() { return label; }
        public boolean enabled() { return enabled; }
        public void setEnabled(boolean e) { enabled = e; }
        public long eventsIn() { return eventsIn; }
        public long eventsOut() { return eventsOut; }
        public long nanos() { return nanos; }

        void clearCounters() { eventsIn = 0; eventsOut = 0; nanos = 0; }
    }

    private final List<Stage> stages = new ArrayList<>();
    private SensorGeometry geometry;
    private CameraCalibration calibration;

    public FilterChain() { }

    public FilterChain(List<? extends EventFilter> filters) {
        for (EventFilter f : filters) add(f);
    }

    public synchronized Stage add(EventFilter f) {
        String label = f.name();
        int n = 1;
        while (hasLabel(label)) label = f.name() + "-" + (++n);
        Stage s = new Stage(f, label);
        // initialised first: a filter that cannot start (e.g. needs a calibration there is none of) is not added
        if (geometry != null) f.initialize(geometry, calibration);
        stages.add(s);
        return s;
    }

    private boolean hasLabel(String label) {
        for (Stage s : stages) if (s.label.equals(label)) return true;
        return false;
    }

    public synchronized void remove(int index) { stages.remove(index); }

    /** Moves the stage at {@code from} to position {@code to}. */
    public synchronized void move(int from, int to) { stages.add(to, stages.remove(from)); }

    public synchronized List<Stage> stages() { return Collections.unmodifiableList(new ArrayList<>(stages)); }

    public synchronized int size() { return stages.size(); }

    public SensorGeometry geometry() { return geometry; }

    /** The calibration the chain was initialised with, or null. */
    public CameraCalibration calibration() { return calibration; }

    /** Initialises every filter for a sensor without a camera calibration (and clears counters). */
    public synchronized void initialize(SensorGeometry g) { initialize(g, null); }

    /**
     * Initialises every filter for a sensor and the camera's calibration (null: none), and clears
     * the counters. A calibration made for another image size is an {@link IllegalArgumentException}.
     */
    public synchronized void initialize(SensorGeometry g, CameraCalibration c) {
        if (c != null) c.checkFits(g);
        geometry = g;
        calibration = c;
        for (Stage s : stages) {
            s.filter.initialize(g, c);
            s.clearCounters();
        }
    }

    /** Resets every filter and the counters. */
    public synchronized void reset() {
        for (Stage s : stages) {
            s.filter.reset();
            s.clearCounters();
        }
    }

    /** Tells every filter the stream ended. */
    public synchronized void finish() {
        for (Stage s : stages) s.filter.finish();
    }

    /** Runs one packet of events through the chain and returns the last stage's output. */
    public synchronized EventPacket process(EventPacket in) {
        EventPacket p = in;
        for (Stage s : stages) {
            if (!s.enabled) continue;
            s.eventsIn += p.size();
            long t0 = System.nanoTime();
            p = s.filter.filterPacket(p);
            s.nanos += System.nanoTime() - t0;
            s.eventsOut += p.size();
        }
        return p;
    }

    /**
     * Runs a batch: events through the chain, frames and IMU samples to the filters that want them,
     * in time order. {@code sink} (may be null) receives each output packet (valid only during the call).
     */
    public synchronized void process(Batch batch, Consumer<EventPacket> sink) {
        EventPacket events = batch.events();
        List<Frame> frames = batch.frames();
        ImuPacket imu = batch.imu();
        boolean framesWanted = false;
        boolean imuWanted = false;
        for (Stage s : stages) {
            framesWanted |= s.enabled && s.filter.wantsFrames();
            imuWanted |= s.enabled && s.filter.wantsImu();
        }
        int fi = framesWanted ? 0 : frames.size();
        int ii = imuWanted ? 0 : imu.size();
        int pos = 0;
        int n = events.size();
        while (fi < frames.size() || ii < imu.size()) {
            long tf = fi < frames.size() ? frames.get(fi).timestampUs() : Long.MAX_VALUE;
            long ti = ii < imu.size() ? imu.t(ii) : Long.MAX_VALUE;
            long next = Math.min(tf, ti);
            int cut = Math.max(pos, events.lowerBound(next));
            if (cut > pos) {
                emit(process(events.slice(pos, cut)), sink);
                pos = cut;
            }
            if (tf <= ti) {
                Frame f = frames.get(fi++);
                for (Stage s : stages) if (s.enabled && s.filter.wantsFrames()) s.filter.acceptFrame(f);
            } else {
                for (Stage s : stages) if (s.enabled && s.filter.wantsImu()) s.filter.acceptImu(imu, ii);
                ii++;
            }
        }
        if (pos < n || n == 0) emit(process(pos == 0 ? events : events.slice(pos, n)), sink);
    }

    /**
     * Writes the chain's state: the stages in order, each with its label, filter name, enabled flag,
     * counters, drop counts and its filter's {@link EventFilter#saveState} (as a length-prefixed block,
     * so a filter that reads back more or less than it wrote is caught at its own stage). Call
     * between packets.
     */
    public synchronized void saveState(StateWriter out) {
        out.tag("chain/1").i32(stages.size());
        for (Stage s : stages) {
            out.string(s.label).string(s.filter.name()).bool(s.enabled);
            out.i64(s.eventsIn).i64(s.eventsOut).i64(s.nanos);
            out.dropCounts(s.filter.dropped());
            StateWriter f = new StateWriter();
            s.filter.saveState(f);
            out.bytes(f.toByteArray());
        }
    }

    /**
     * Restores what {@link #saveState} wrote into this chain, which must hold the same stages (labels
     * and filters, in order), initialised for the same sensor and with the same parameter values.
     * Throws {@link IllegalStateException} naming the stage when the chain or a filter's state does
     * not fit; the stages before it are then already restored, so re-initialise or reset the chain
     * before using it again.
     */
    public synchronized void restoreState(StateReader in) {
        in.expectTag("chain/1");
        int n = in.i32();
        if (n != stages.size()) {
            throw new IllegalStateException("chain state holds " + n + " stages, this chain " + stages.size());
        }
        for (int i = 0; i < n; i++) {
            Stage s = stages.get(i);
            String label = in.string();
            String name = in.string();
            if (!label.equals(s.label) || !name.equals(s.filter.name())) {
                throw new IllegalStateException("chain state: stage " + (i + 1) + " is " + label + " (" + name
                        + "), this chain has " + s.label + " (" + s.filter.name() + ")");
            }
            boolean enabled = in.bool();
            long eventsIn = in.i64();
            long eventsOut = in.i64();
            long nanos = in.i64();
            io.aerkit.event.DropCounts saved = new io.aerkit.event.DropCounts();
            in.dropCounts(saved);
            StateReader f = new StateReader(in.byteArray(), "stage " + label);
            s.filter.restoreState(f);
            f.end();
            io.aerkit.event.DropCounts drops = s.filter.dropped();
            drops.clear();
            drops.addAll(saved);
            if (!s.filter.dropped().asMap().equals(saved.asMap())) {
                throw new IllegalStateException("chain state: stage " + label + " keeps no drop counts to restore " + saved);
            }
            s.enabled = enabled;
            s.eventsIn = eventsIn;
            s.eventsOut = eventsOut;
            s.nanos = nanos;
        }
        in.end();
    }

    private static void emit(EventPacket p, Consumer<EventPacket> sink) {
        if (sink != null) sink.accept(p);
    }
}
