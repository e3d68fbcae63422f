package io.aerkit.testplugin;

import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * A plug-in that lives only on the test class path (registered in
 * src/test/resources/META-INF/services), to show that ServiceLoader finds filters outside aerkit's
 * own jar. Passes every n-th event and reports a count result every n events; it also takes IMU
 * samples and frames and reports a count every n samples and at every frame, so the conformance
 * suite's interleaving, time-span and state checks see a filter that consumes both. Events outside the sensor are dropped and
 * counted as "outside_sensor", and are not counted as seen.
 */
public final class EveryOtherEventFilter extends AbstractEventFilter {
    /** A running count of events seen. */
    public record Count(long timeUs, long seen) implements Result {
        @Override
        public void draw(OverlayCanvas c) { c.text(2, 10, "seen " + seen, 0xFFFFFF); }
    }

    /** A running count of IMU samples seen. */
    public record ImuCount(long timeUs, long seen) implements Result {
        @Override
        public void draw(OverlayCanvas c) { c.text(2, 20, "imu " + seen, 0xFFFFFF); }
    }

    /** A running count of frames seen. */
    public record FrameCount(long timeUs, long seen) implements Result {
        @Override
        public void draw(OverlayCanvas c) { c.text(2, 30, "frames " + seen, 0xFFFFFF); }
    }

    public static final ResultKind<Count> COUNTS = new ResultKind<>("counts", "counts.csv", "t_us,seen", Count.class,
            (r, sb) -> sb.append(r.timeUs()).append(',').append(r.seen()).append('\n'));
    public static final ResultKind<ImuCount> IMU_COUNTS = new ResultKind<>("imu-counts", "imu_counts.csv", "t_us,seen",
            ImuCount.class, (r, sb) -> sb.append(r.timeUs()).append(',').append(r.seen()).append('\n'));

    public static final ResultKind<FrameCount> FRAME_COUNTS = new ResultKind<>("frame-counts", "frame_counts.csv", "t_us,seen",
            FrameCount.class, (r, sb) -> sb.append(r.timeUs()).append(',').append(r.seen()).append('\n'));

    private final IntParam every = params.intParam("every", 2, 1, 1000, "", "Pass one event in this many");
    private long seen;
    private long imuSeen;
    private long framesSeen;

    public EveryOtherEventFilter() {
        super("every-other", "Test plug-in: passes one event in n and counts them");
        results.declare(COUNTS);
        results.declare(IMU_COUNTS);
        results.declare(FRAME_COUNTS);
    }

    @Override
    protected void onInitialize(SensorGeometry g) { reset(); }

    @Override
    public void reset() {
        seen = 0;
        imuSeen = 0;
        framesSeen = 0;
    }

    @Override
    public boolean wantsFrames() { return true; }

    @Override
    public void acceptFrame(Frame frame) {
        framesSeen++;
        results.publish(FRAME_COUNTS, new FrameCount(frame.timestampUs(), framesSeen));
    }

    @Override
    public boolean wantsImu() { return true; }

    @Override
    public void acceptImu(ImuPacket imu, int index) {
        imuSeen++;
        if (imuSeen % every.get() == 0) results.publish(IMU_COUNTS, new ImuCount(imu.t(index), imuSeen));
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.i64(seen).i64(imuSeen).i64(framesSeen);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        seen = in.i64();
        imuSeen = in.i64();
        framesSeen = in.i64();
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        EventPacket out = output(in.size());
        int n = every.get();
        int w = geometry().width();
        int h = geometry().height();
        for (int i = 0; i < in.size(); i++) {
            if (in.x(i) >= w || in.y(i) >= h || in.x(i) < 0 || in.y(i) < 0) {
                drops.increment("outside_sensor");
                continue;
            }
            seen++;
            if (seen % n == 0) {
                out.addFrom(in, i);
                results.publish(COUNTS, new Count(in.t(i), seen));
            }
        }
        return out;
    }
}
