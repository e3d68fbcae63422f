package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.surface.TimestampSurface;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.LongParam;

import java.util.Arrays;
import java.util.List;

/**
 * The {@code orientation} filter: ELiSeD's first stage on its own. Every event stamps its
 * polarity's {@link TimestampSurface}; the Sobel gradient of that surface at the event (3×3 or
 * 5×5, neighbours younger than {@code maxAgeUs}) gives the local edge's level-line orientation ω,
 * in degrees in [0, 180) in image coordinates (0° horizontal, 90° vertical; angles grow from +x
 * towards +y, i.e. clockwise as displayed). Orientation-selective: an event passes when ω lies
 * within {@code centerDeg ± toleranceDeg} (modulo 180°); an event without an angle (no recent
 * neighbour of its polarity, or a flat neighbourhood) passes or not by {@code undefined}.
 *
 * <p>The band test is a dot product of doubled-angle unit vectors, as in {@link LevelLineMap}
 * (|ω − c| ≤ ρ mod 180° ⇔ cos 2ω·cos 2c + sin 2ω·sin 2c ≥ cos 2ρ), so no trigonometry runs per
 * event. Every {@code snapshotUs} of event time (at its multiples; the snapshot at T covers the
 * events in the period before T) it publishes an {@link OrientationField}: the latest event with
 * an angle of each pixel that had one in that period, whether it passed the band or not (the
 * field, not the selection), so a snapshot is bounded by the sensor's pixel count. Events outside
 * the sensor are dropped and counted as "outside_sensor". No allocation per event.
 */
public final class OrientationFilter extends AbstractEventFilter {
    private final DoubleParam centerDeg = params.doubleParam("centerDeg", 0, 0, 180, "°",
            "Centre of the pass band of level-line orientations (0 horizontal, 90 vertical)");
    private final DoubleParam toleranceDeg = params.doubleParam("toleranceDeg", 22.5, 0, 90, "°",
            "Half-width of the pass band (90: every event with an angle passes)");
    private final ChoiceParam undefined = params.choiceParam("undefined", "drop", List.of("drop", "pass"),
            "What happens to events without an orientation (no recent neighbour of their polarity)");
    /** The Sobel settings are ELiSeD's first stage's: their defaults are ElisedConfig's. */
    private static final ElisedConfig DEFAULTS = new ElisedConfig();
    private final ChoiceParam sobelSize = params.choiceParam("sobelSize", Integer.toString(DEFAULTS.sobelSize), List.of("3", "5"),
            "Sobel kernel on the timestamp surface: 3 (ELiSeD paper) or 5 (jAER), normalised by the taps used");
    private final LongParam maxAgeUs = params.longParam("maxAgeUs", DEFAULTS.maxAgeUs, 1, 60_000_000, "µs",
            "Neighbours older than this are ignored in the gradient");
    private final LongParam snapshotUs = params.longParam("snapshotUs", 10_000, 1, 60_000_000, "µs",
            "Event time between two snapshots of the orientation field");

    private TimestampSurface surface;
    /** Per pixel: cos 2ω, sin 2ω of its latest event with an angle. */
    private float[] orient;
    /** Per pixel: time of that event. */
    private long[] timeUs;
    /** Per pixel: the end of the snapshot period in which it was last listed (Long.MIN_VALUE: never). */
    private long[] listedIn;
    /** Pixels with an angle in the current period, in order of first appearance. */
    private int[] listed;
    private int listedCount;
    private long period;
    private long nextSnapshotUs;
    private boolean started;

    public OrientationFilter() {
        super("orientation", "Level-line orientation of each event (timestamp-surface Sobel); passes a band of orientations");
        results.declare(OrientationField.KIND);
    }

    /** The rotating bar: edges of every orientation, so the conformance suite compares real results. */
    @Override
    public String exampleScene() { return "rotating-bar"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        surface = new TimestampSurface(g.width(), g.height());
        int n = g.width() * g.height();
        orient = new float[2 * n];
        timeUs = new long[n];
        listedIn = new long[n];
        listed = new int[n];
        reset();
    }

    @Override
    public void reset() {
        if (surface == null) return;
        surface.clear();
        Arrays.fill(listedIn, Long.MIN_VALUE);
        listedCount = 0;
        started = false;
    }

    /**
     * The surfaces, each pixel's latest orientation and time, the pixels listed in the current
     * period, the snapshot clock and the drop counts.
     */
    @Override
    public void saveState(StateWriter out) {
        if (surface == null) throw new IllegalStateException("orientation was not initialised with a sensor geometry");
        out.tag("orientation 1");
        surface.saveState(out);
        out.floats(orient).longs(timeUs).longs(listedIn).ints(listed, 0, listedCount);
        out.i64(period).i64(nextSnapshotUs).bool(started);
        out.dropCounts(drops);
    }

    /** Reads what {@link #saveState} wrote; on an IllegalStateException (another sensor or filter) the filter is reset. */
    @Override
    public void restoreState(StateReader in) {
        if (surface == null) throw new IllegalStateException("orientation was not initialised with a sensor geometry");
        try {
            in.expectTag("orientation 1");
            surface.restoreState(in);
            in.floats(orient);
            in.longs(timeUs);
            in.longs(listedIn);
            int[] l = in.intArray();
            if (l.length > listed.length) throw new IllegalStateException("orientation state lists " + l.length + " pixels of " + listed.length);
            for (int p : l) if (p < 0 || p >= listed.length) throw new IllegalStateException("orientation state lists pixel " + p + " of " + listed.length);
            System.arraycopy(l, 0, listed, 0, l.length);
            listedCount = l.length;
            period = in.i64();
            nextSnapshotUs = in.i64();
            started = in.bool();
            in.dropCounts(drops);
        } catch (RuntimeException e) {
            reset();
            throw e;
        }
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        if (surface == null) throw new IllegalStateException("orientation was not initialised with a sensor geometry");
        int n = in.size();
        if (n == 0) return in;
        double c = Math.toRadians(2 * centerDeg.get());
        float cc = (float) StrictMath.cos(c), cs = (float) StrictMath.sin(c);
        double tol = toleranceDeg.get();
        // ρ = 90° passes every angle; the float dot product of unit vectors can fall just below -1
        float thr = tol >= 90 ? Float.NEGATIVE_INFINITY : (float) StrictMath.cos(Math.toRadians(2 * tol));
        byte passUndefined = undefined.get().equals("pass") ? (byte) 1 : (byte) 0;
        int kernel = Integer.parseInt(sobelSize.get());
        long maxAge = maxAgeUs.get();
        long snap = snapshotUs.get();
        TimestampSurface sf = surface;
        int w = geometry().width(), h = geometry().height();
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        byte[] keep = keepMask(n);
        int outside = 0;
        long next = nextSnapshotUs;
        for (int i = 0, j = in.offset(); i < n; i++, j++) {
            long ti = t[j];
            int x = xs[j] & 0xFFFF, y = ys[j] & 0xFFFF;
            // outside the sensor: dropped and counted, before the snapshot clock (it changes nothing)
            if (x >= w || y >= h) {
                outside++;
                keep[i] = 0;
                continue;
            }
            if (!started) {
                next = (Math.floorDiv(ti, snap) + 1) * snap;
                period = next;
                started = true;
            }
            if (ti >= next) {
                snapshot(next);
                next = ti >= next + snap ? (Math.floorDiv(ti, snap) + 1) * snap : next + snap;
                period = next;
            }
            boolean on = ps[j] != 0;
            sf.update(x, y, on, ti);
            if (sf.gradient(x, y, on, ti, maxAge, kernel) == 0) {
                keep[i] = passUndefined;
                continue;
            }
            double gx = sf.scaledGx(), gy = sf.scaledGy();
            double inv = 1 / (gx * gx + gy * gy);
            float c2 = (float) ((gy * gy - gx * gx) * inv), s2 = (float) (-2 * gx * gy * inv);
            keep[i] = c2 * cc + s2 * cs >= thr ? (byte) 1 : (byte) 0;
            int p = y * w + x;
            orient[2 * p] = c2;
            orient[2 * p + 1] = s2;
            timeUs[p] = ti;
            if (listedIn[p] != period) {
                listedIn[p] = period;
                listed[listedCount++] = p;
            }
        }
        nextSnapshotUs = next;
        if (outside > 0) drops.add("outside_sensor", outside);
        return select(in, keep);
    }

    /** Publishes the pixels listed in the period ending at {@code tUs} (nothing to build without a listener). */
    private void snapshot(long tUs) {
        if (results.hasListeners(OrientationField.KIND)) {
            int w = geometry().width();
            int k = listedCount;
            short[] fx = new short[k], fy = new short[k];
            float[] angle = new float[k];
            long[] ft = new long[k];
            for (int i = 0; i < k; i++) {
                int p = listed[i];
                int y = p / w;
                fx[i] = (short) (p - y * w);
                fy[i] = (short) y;
                double a = Math.toDegrees(0.5 * StrictMath.atan2(orient[2 * p + 1], orient[2 * p]));
                angle[i] = (float) (a < 0 ? a + 180 : a);
                ft[i] = timeUs[p];
            }
            results.publish(OrientationField.KIND, new OrientationField(tUs, ft, fx, fy, angle));
        }
        listedCount = 0;
    }
}
