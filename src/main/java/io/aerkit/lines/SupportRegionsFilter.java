package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.surface.EventRingBuffer;
import io.aerkit.pipeline.Parameter.LongParam;

import java.util.Arrays;

/**
 * The {@code support-regions} filter: ELiSeD's clustering on its own. The last {@code bufferSize}
 * events ({@link EventRingBuffer}) are grouped into 8-connected support regions of similar
 * level-line orientation ({@link ElisedDetector}: timestamp-surface Sobel, {@link LevelLineMap},
 * {@link SupportRegion}s with incremental moments, width split and merges at each snapshot), and
 * every {@code snapshotUs} of event time each region of at least {@code minSupport} pixels is
 * published as its moment ellipse ({@link RegionSnapshot}: centroid, orientation of the major
 * axis, length √(12·λmax) and width √(12·λmin) from the exact spatial moments, support). No
 * segment fit and no lag compensation: the ellipse is the region's pixels as they are in the
 * buffer. An analyser: every event passes; events outside the sensor are not analysed and are
 * counted as "outside_sensor".
 */
public final class SupportRegionsFilter extends AbstractEventFilter {
    private static final ElisedConfig DEFAULTS = ElisedConfig.supportRegions();
    private final DetectorParameters common = new DetectorParameters(params, DEFAULTS);
    private final LongParam snapshotUs = params.longParam("snapshotUs", DEFAULTS.snapshotUs, 1, 60_000_000, "µs",
            "Event time between two published snapshots of the regions");

    private ElisedDetector detector;
    private final SnapshotFeeder feeder = new SnapshotFeeder();
    private final MomentEllipse ellipse = new MomentEllipse();
    /** Cached, so that feeding a packet allocates no lambda. */
    private final java.util.function.LongConsumer snapshotSink = this::snapshot;

    public SupportRegionsFilter() {
        super("support-regions", "ELiSeD support regions (level-line clusters of buffered events) as moment ellipses; passes events");
        results.declare(RegionSnapshot.KIND);
    }

    /** The rotating bar: edges of every orientation, so the conformance suite compares real results. */
    @Override
    public String exampleScene() { return "rotating-bar"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        detector = null;
        reset();
    }

    @Override
    public void reset() {
        if (!isInitialized()) return;
        if (detector == null || detector.bufferSize() != common.bufferSizeFor(geometry())) {
            detector = new ElisedDetector(geometry().width(), geometry().height(), common.bufferSizeFor(geometry()));
        }
        detector.clear();
        feeder.reset();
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
        if (detector == null) throw new IllegalStateException("support-regions was not initialised with a sensor geometry");
        int n = in.size();
        if (n == 0) return in;
        ElisedDetector d = detector;
        common.applyTo(d);
        // the width split measures the plain (buffer) width: these are the buffer's regions
        d.setCompensated(DEFAULTS.compensated);
        long period = snapshotUs.get();
        int outside = feeder.feed(in, period, d, snapshotSink);
        if (outside > 0) drops.add("outside_sensor", outside);
        return in;
    }

    /** Splits and merges (as ELiSeD does at its snapshots), then publishes the regions' ellipses by id. */
    private void snapshot(long tUs) {
        ElisedDetector d = detector;
        d.snapshot(tUs, null);
        if (!results.hasListeners(RegionSnapshot.KIND)) return;
        SupportPool pool = d.regions();
        int min = common.minSupport.get();
        int k = 0;
        SupportRegion[] live = new SupportRegion[pool.activeCount()];
        for (int i = 0; i < pool.activeCount(); i++) {
            SupportRegion r = pool.active(i);
            if (r.size() >= min) live[k++] = r;
        }
        live = Arrays.copyOf(live, k);
        Arrays.sort(live, (a, b) -> Long.compare(a.id(), b.id()));
        long[] ids = new long[k];
        double[] geom = new double[5 * k];
        int[] support = new int[k];
        for (int i = 0; i < k; i++) {
            SupportRegion r = live[i];
            ids[i] = r.id();
            support[i] = r.size();
            MomentEllipse e = ellipse.set(r);
            double angle = Math.toDegrees(e.angleRad());
            geom[5 * i] = r.centroidX();
            geom[5 * i + 1] = r.centroidY();
            geom[5 * i + 2] = angle < 0 ? angle + 180 : angle;
            geom[5 * i + 3] = e.lengthPx();
            geom[5 * i + 4] = e.widthPx();
        }
        results.publish(RegionSnapshot.KIND, new RegionSnapshot(tUs, ids, geom, support));
    }
}
