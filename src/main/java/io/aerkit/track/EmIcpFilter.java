package io.aerkit.track;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.GyroIntegrator;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.BoolParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * The {@code emicp} filter: Li et al.'s line-segment-template EM-ICP feature tracker with IMU
 * correction (2019) as a pipeline stage. On each APS frame it finds features
 * ({@link FeatureDetector}: Harris corners, the Canny edge points of a 29×29 patch as the
 * template) until {@code maxFeatures} are tracked (on later frames only when {@code replace});
 * between frames the events move them ({@link EmIcpTracker}: spatio-temporal windows, EM-ICP for
 * the patch's flow) and, with {@code useImu}, the gyroscope turns each template around its feature
 * ({@link GyroIntegrator}, through the calibration's K, IMU-to-camera rotation and time shift).
 * An analyser: it passes every event unchanged and publishes the same {@link TrackUpdates} as
 * {@code icp}, every {@code publishUs} of event time. Events outside the sensor are counted as
 * "outside_sensor"; lost features by reason in {@link #lostCounts()}.
 */
public final class EmIcpFilter extends FrameTrackerFilter implements EmIcpTracker.RotationSource {
    private final IntParam patchSize = params.intParam("patchSizePx", 29, 5, 101, "px",
            "Side of the square patch around each corner; its Canny edge points are the template").takesEffectAtReset();
    private final DetectionParameters detection = new DetectionParameters(params);
    private final DoubleParam sigma = params.doubleParam("sigmaPx", 1, 0.1, 20, "px",
            "σ of the Gaussian kernel of the E-step (template points beyond 2.5σ get no weight)");
    private final DoubleParam gate = params.doubleParam("gatePx", 4, 0.1, 50, "px",
            "An event beyond the kernel's reach takes its nearest template point within this distance; farther, it is an outlier");
    private final DoubleParam windowPx = params.doubleParam("windowPx", 2, 0.2, 50, "px",
            "A window closes when the feature has moved this far at its current flow (the events' lifetime)");
    private final IntParam minWindowEvents = params.intParam("minWindowEvents", 30, 3, 1_000_000, "",
            "Fewest events in a window (the first window of a feature has as many as its template points)");
    private final IntParam maxWindowEvents = params.intParam("maxWindowEvents", 600, 10, 1_000_000, "",
            "A window closes at this many events whatever the motion").takesEffectAtReset();
    private final IntParam maxIterations = params.intParam("maxIterations", 10, 1, 1000, "", "EM iterations per window at most");
    private final DoubleParam tolerance = params.doubleParam("tolerancePx", 0.05, 1e-6, 10, "px",
            "EM stops when an iteration changes the window's displacement by less than this");
    private final DoubleParam minInliers = params.doubleParam("minInlierFraction", 0.3, 0, 1, "",
            "A feature with fewer of a window's events within the kernel's reach of its template is lost (diverged)");
    private final LongParam starveUs = params.longParam("starveUs", 1_000_000, 1, 3_600_000_000L, "µs",
            "A feature without an event in its patch for this long is lost (starved)");
    private final BoolParam useImu = params.boolParam("useImu", true,
            "Turn each template around its feature by the gyro-integrated rotation (false: flow only, as without an IMU)");
    private final LongParam publishUs = params.longParam("publishUs", 1000, 1, 60_000_000, "µs",
            "Event time between two published results (each holds the updates of its period)");

    private EmIcpTracker tracker;
    private final EmIcpTracker.Settings settings = new EmIcpTracker.Settings();
    private final EmIcpTracker.Sink sink = new EmIcpTracker.Sink() {
        @Override
        public void update(EmIcpTracker.Feature f, long tUs) { updates.add(f, tUs); }

        @Override
        public void lost(EmIcpTracker.Feature f, long tUs, String reason) { lost.add("lost_" + reason, 1); }
    };
    private GyroIntegrator gyro;
    private long imuSamples;

    public EmIcpFilter() {
        super("emicp", "Line-template EM-ICP feature tracker with IMU correction (Li 2019): features from DAVIS frames; passes events");
    }

    @Override
    public boolean wantsImu() { return true; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        tracker = null;
        reset();
    }

    @Override
    public void reset() {
        if (!isInitialized()) return;
        SensorGeometry g = geometry();
        if (tracker == null || tracker.patchSize() != patchSize.get() || tracker.capacity() != maxWindowEvents.get()) {
            tracker = new EmIcpTracker(g.width(), g.height(), patchSize.get(), maxWindowEvents.get(), settings);
            tracker.camera(calibration().orElse(null));
        }
        CameraCalibration c = calibration().orElse(null);
        gyro = new GyroIntegrator(c == null ? null : c.imuToCamera().orElse(null), c == null ? 0 : c.timeshiftCamImuUs());
        imuSamples = 0;
        applyParameters();
        tracker.clear();
        clearTrackState();
    }

    /** The tracker (features and their state), for tests and tools. */
    public EmIcpTracker tracker() { return tracker; }

    /** IMU samples received since the last reset. */
    public long imuSamples() { return imuSamples; }

    @Override
    protected void applyParameters() {
        settings.sigmaPx = sigma.get();
        settings.gatePx = gate.get();
        settings.windowPx = windowPx.get();
        settings.minWindowEvents = minWindowEvents.get();
        settings.maxWindowEvents = maxWindowEvents.get();
        settings.maxIterations = maxIterations.get();
        settings.tolerancePx = tolerance.get();
        settings.minInlierFraction = minInliers.get();
        settings.starveUs = starveUs.get();
    }

    @Override
    public boolean orientation(long tUs, double[] q) {
        if (!useImu.get() || !gyro.hasData()) return false;
        gyro.orientationAt(tUs, q);
        return true;
    }

    @Override protected long publishPeriodUs() { return publishUs.get(); }
    @Override protected boolean tracking() { return !tracker.features().isEmpty(); }
    @Override protected void event(long t, int x, int y) { tracker.event(t, x, y, this, sink); }
    @Override protected void publishUpdates() { updates.publish(results, tracker.features(), tracker.patchSize()); }
    @Override protected void dropStarved(long t) { tracker.dropStarved(t, sink); }

    @Override
    public void acceptImu(ImuPacket imu, int index) {
        if (gyro == null) return;
        gyro.add(imu.t(index), imu.gx(index), imu.gy(index), imu.gz(index));
        imuSamples++;
    }

    @Override
    public void acceptFrame(Frame frame) {
        if (tracker == null) return;
        framesSeen++;
        long t = frame.timestampUs();
        if (t >= nextPublishUs) tick(t);
        applyParameters();
        for (FeatureDetector.Candidate c : detection.detect(frame, tracker.patchSize(), tracker.features(), framesSeen)) {
            tracker.add(nextId++, c.x(), c.y(), c.xs(), c.ys(), c.size(), t, this, sink);
        }
    }

    @Override
    public void finish() {
        if (tracker != null) tracker.flush(this, sink);
        super.finish();
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.i32(tracker.patchSize()).i32(tracker.capacity());
        tracker.save(out);
        updates.save(out);
        out.doubles(gyro.state()).i64(imuSamples);
        out.i32(nextId).i64(nextPublishUs).i64(framesSeen);
        out.dropCounts(lost);
        out.dropCounts(drops);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        int p = in.i32();
        int cap = in.i32();
        if (p != tracker.patchSize() || cap != tracker.capacity()) {
            throw new IllegalStateException("state of emicp: saved with patchSizePx " + p + " and maxWindowEvents " + cap
                    + ", this instance has " + tracker.patchSize() + " and " + tracker.capacity());
        }
        applyParameters();   // the kernel tables are rebuilt for this instance's sigmaPx
        tracker.restore(in);
        updates.restore(in);
        gyro.restore(in.doubleArray());
        imuSamples = in.i64();
        nextId = in.i32();
        nextPublishUs = in.i64();
        framesSeen = in.i64();
        in.dropCounts(lost);
        in.dropCounts(drops);
        in.end();
    }
}
