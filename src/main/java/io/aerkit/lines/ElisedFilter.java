package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.LongParam;

import java.util.List;

/**
 * The {@code elised} filter: ELiSeD line segments ({@link ElisedDetector}) as a pipeline stage.
 * An analyser: it passes every event through unchanged and publishes a {@link SegmentSnapshot}
 * of all current segments every {@code snapshotUs} of event time (at multiples of snapshotUs,
 * covering the events before that time; one snapshot only across a gap with no events). Events
 * outside the sensor are not analysed and are counted as "outside_sensor" (but still passed).
 *
 * <p>Parameters take effect at the next packet; {@code bufferSize} (structural) at the next
 * {@link #reset}, which allocates the new buffer.
 */
public final class ElisedFilter extends AbstractEventFilter {
    private static final ElisedConfig DEFAULTS = new ElisedConfig();
    private final DetectorParameters common = new DetectorParameters(params, DEFAULTS);
    private final LongParam snapshotUs = params.longParam("snapshotUs", DEFAULTS.snapshotUs, 1, 60_000_000, "µs",
            "Event time between two snapshots of the current segments");
    private final ChoiceParam fit = params.choiceParam("fit", DEFAULTS.compensated ? "compensated" : "plain", List.of("compensated", "plain"),
            "compensated: the edge at the snapshot time (moving-line fit); plain: the paper's moment fit over the buffer");

    private final DoubleParam mergeDistancePx = params.doubleParam("mergeDistancePx", DEFAULTS.mergeDistancePx, 0, 1000, "px",
            "Regions are on one line when within this distance of each other's line (jAER maxDistance)");
    private final DoubleParam mergeGapPx = params.doubleParam("mergeGapPx", DEFAULTS.mergeGapPx, 0, 10_000, "px",
            "Collinear regions with at most this gap along the line are merged (0: never)");

    private ElisedDetector detector;
    private final SnapshotFeeder feeder = new SnapshotFeeder();
    /** Cached, so that feeding a packet allocates no lambda. */
    private final java.util.function.LongConsumer snapshotSink = this::snapshot;
    private final Collector collector = new Collector();

    public ElisedFilter() {
        super("elised", "ELiSeD event-based line segments (Brändli 2016), lag-compensated; passes events");
        results.declare(SegmentSnapshot.KIND);
    }

    /** The rotating bar: edges of every orientation, so the conformance suite compares real results. */
    @Override
    public String exampleScene() { return "rotating-bar"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        detector = new ElisedDetector(g.width(), g.height(), common.bufferSizeFor(g));
        reset();
    }

    @Override
    public void reset() {
        if (detector == null) return;
        if (detector.bufferSize() != common.bufferSizeFor(geometry())) {
            detector = new ElisedDetector(geometry().width(), geometry().height(), common.bufferSizeFor(geometry()));
        }
        detector.clear();
        feeder.reset();
        collector.last = null;
    }

    /** The detector (for tests and tools that want the regions themselves). */
    public ElisedDetector detector() { return detector; }

    private void applyParameters() {
        common.applyTo(detector);
        detector.setCompensated(fit.get().equals("compensated"));
        detector.setMergeDistancePx(mergeDistancePx.get());
        detector.setMergeGapPx(mergeGapPx.get());
    }

    /** The detector, the snapshot clock and the drop counts (see {@link ElisedDetector#saveState}). */
    @Override
    public void saveState(StateWriter out) {
        FilterState.saveDetector(name(), detector, feeder, drops, out);
    }

    /** Reads what {@link #saveState} wrote; on an IllegalStateException (another sensor, buffer size or filter) the filter is reset. */
    @Override
    public void restoreState(StateReader in) {
        FilterState.restoreDetector(name(), detector, feeder, drops, in, this::reset);
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        if (detector == null) throw new IllegalStateException("elised was not initialised with a sensor geometry");
        int n = in.size();
        if (n == 0) return in;
        applyParameters();
        ElisedDetector d = detector;
        long period = snapshotUs.get();
        int outside = feeder.feed(in, period, d, snapshotSink);
        if (outside > 0) drops.add("outside_sensor", outside);
        return in;
    }

    private void snapshot(long tUs) {
        boolean listening = results.hasListeners(SegmentSnapshot.KIND);
        collector.clear();
        detector.snapshot(tUs, listening ? collector : null);
        if (listening) results.publish(SegmentSnapshot.KIND, collector.build(tUs));
    }

    /** Gathers one snapshot's segments into reused arrays. */
    private static final class Collector implements ElisedDetector.SegmentSink {
        long[] ids = new long[64];
        double[] coords = new double[256];
        int[] support = new int[64];
        long[] birth = new long[64];
        int n;
        /** The detector said this snapshot's segments are the last one's ({@link #repeat}). */
        boolean repeated;

        void clear() {
            n = 0;
            repeated = false;
        }

        @Override
        public boolean canRepeat() { return last != null; }

        @Override
        public void repeat() { repeated = true; }

        @Override
        public void segment(SupportRegion r, double x1, double y1, double x2, double y2) {
            if (n == ids.length) {
                ids = java.util.Arrays.copyOf(ids, 2 * n);
                coords = java.util.Arrays.copyOf(coords, 8 * n);
                support = java.util.Arrays.copyOf(support, 2 * n);
                birth = java.util.Arrays.copyOf(birth, 2 * n);
            }
            ids[n] = r.id();
            coords[4 * n] = x1; coords[4 * n + 1] = y1; coords[4 * n + 2] = x2; coords[4 * n + 3] = y2;
            support[n] = r.size();
            birth[n] = r.birthUs();
            n++;
        }

        /** The last snapshot built, whose unchanged arrays the next one shares. */
        SegmentSnapshot last;

        SegmentSnapshot build(long tUs) {
            return last = repeated ? last.at(tUs) : SegmentSnapshot.sharing(last, tUs, n, ids, coords, support, birth);
        }
    }
}
