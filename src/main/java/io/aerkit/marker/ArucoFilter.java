package io.aerkit.marker;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.ArrayList;
import java.util.List;

/**
 * The {@code aruco} filter: square binary markers decoded from events alone ({@link ArucoDecoder},
 * Sarmadi et al. 2021). An analyser: it passes every event unchanged. The stream is cut into packets
 * of {@code packetUs} of event time ({@code [k·packetUs, (k+1)·packetUs)}); every packet from the
 * first event's on gets a row of packets.csv ({@link MarkerPackets}), its detections rows of
 * markers.csv ({@link MarkerDetections}), and, with a camera calibration and {@code markerLengthM},
 * their poses ({@link MarkerPoses}). The last, partial packet is decoded at {@link #finish}, its end
 * the stream's last event time.
 * Events outside the sensor are passed but not analysed, counted as "outside_sensor".
 */
public final class ArucoFilter extends AbstractEventFilter {
    private final MarkerParameters common = new MarkerParameters(params);
    private final LongParam packetUs = params.longParam("packetUs", 10_000, 100, 10_000_000, "µs", "event time of one packet");
    private final DoubleParam minSegmentPx = params.doubleParam("minSegmentPx", 10, 1, 10_000, "px",
            "LSD segments shorter than this are dropped");
    private final IntParam minNeighbours = params.intParam("minNeighbours", 2, 0, 8, "",
            "refinement: a pixel of the timestamp image stays when this many 3×3 neighbours fired with its polarity");
    private final DoubleParam maxSpeed = params.doubleParam("maxSpeedPxPerS", 2000, 1, 100_000, "px/s",
            "fastest marker motion searched by the age correction");
    private final DoubleParam maxFitCost = params.doubleParam("maxFitCost", 0.05, 0, 10, "",
            "largest mean squared misfit of the cell boundaries' responses to a binary marker (relative to the edge response)");
    private ArucoDecoder decoder;
    private final EventPacket buffer = new EventPacket(1 << 14);
    private boolean started;
    private long packetStart;
    private final List<MarkerDetections.Marker> found = new ArrayList<>();
    private String configKey = "";
    private ArucoDecoder.Config config;

    public ArucoFilter() {
        super("aruco", "Square binary markers (ArUco, AprilTag) decoded from events alone (Sarmadi 2021); passes events");
        MarkerParameters.declare(results);
    }

    /** A marker passing the sensor, so the conformance suite compares real results. */
    @Override
    public String exampleScene() { return "marker"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        decoder = new ArucoDecoder(g.width(), g.height());
        reset();
    }

    @Override
    public void reset() {
        buffer.clear();
        started = false;
        packetStart = 0;
    }

    private ArucoDecoder.Config config() {
        String key = common.dictionary.get() + "|" + common.maxBitErrors.get() + "|" + common.borderRate.get() + "|" + minSegmentPx.get() + "|"
                + minNeighbours.get() + "|" + maxSpeed.get() + "|" + maxFitCost.get();
        if (!key.equals(configKey)) {
            config = new ArucoDecoder.Config(common.dictionaries(), common.maxBitErrors.get(), common.borderRate.get(),
                    minSegmentPx.get(), minNeighbours.get(), maxSpeed.get(), maxFitCost.get());
            configKey = key;
        }
        return config;
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        if (decoder == null) throw new IllegalStateException("aruco was not initialised with a sensor geometry");
        int n = in.size();
        if (n == 0) return in;
        long period = packetUs.get();
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        int w = geometry().width();
        int h = geometry().height();
        int outside = 0;
        for (int j = in.offset(), end = in.offset() + n; j < end; j++) {
            long tj = t[j];
            if (!started) {
                started = true;
                packetStart = Math.floorDiv(tj, period) * period;
            }
            while (tj >= packetStart + period) {
                long next = packetStart + period;
                emit(packetStart, next);
                // across a gap: every empty packet gets its row too
                packetStart = next;
            }
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            buffer.add(tj, x, y, ps[j] != 0);
        }
        if (outside > 0) drops.add("outside_sensor", outside);
        return in;
    }

    @Override
    public void finish() {
        if (started && !buffer.isEmpty()) {
            // the last packet is cut at the stream's last event (so no result lies after the input)
            long end = buffer.lastTimestamp();
            emit(packetStart, end);
            packetStart = end;
        }
    }

    private void emit(long t0, long t1) {
        found.clear();
        int n = buffer.size();
        decoder.decode(buffer.timestamps(), buffer.xs(), buffer.ys(), buffer.polarities(), buffer.offset(), buffer.offset() + n,
                t0, t1, config(), found);
        buffer.clear();
        common.publish(results, calibration(), t0, t1, n, decoder.lastCandidates(), found, drops);
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        int n = buffer.size();
        out.bool(started).i64(packetStart).i32(n);
        out.longs(buffer.timestamps(), buffer.offset(), n).shorts(buffer.xs(), buffer.offset(), n)
                .shorts(buffer.ys(), buffer.offset(), n).bytes(buffer.polarities(), buffer.offset(), n);
        out.dropCounts(drops);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        started = in.bool();
        packetStart = in.i64();
        int n = in.i32();
        if (n < 0) throw new IllegalStateException("state of aruco: negative buffer size " + n);
        long[] t = new long[n];
        short[] x = new short[n];
        short[] y = new short[n];
        byte[] p = new byte[n];
        in.longs(t);
        in.shorts(x);
        in.shorts(y);
        in.bytes(p);
        buffer.clear();
        for (int i = 0; i < n; i++) buffer.add(t[i], x[i], y[i], p[i] != 0);
        in.dropCounts(drops);
    }

}
