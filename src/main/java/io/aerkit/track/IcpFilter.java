package io.aerkit.track;

import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.List;

/**
 * The {@code icp} filter: Tedaldi et al.'s frame-seeded ICP feature tracker (2016) as a pipeline
 * stage. On each APS frame it finds features ({@link FeatureDetector}: Harris corners, Canny edges,
 * square patches) until {@code maxFeatures} are tracked (on later frames only when
 * {@code replace}); between frames the events move them ({@link IcpTracker}). An analyser: it
 * passes every event unchanged and publishes, every {@code publishUs} of event time, the updates of
 * that period ({@link TrackUpdates}: tracks.txt and tracks_pose.csv), stamped with the time of the
 * latest of them. Events outside the sensor are
 * counted as "outside_sensor"; lost features are counted by reason ("lost_left_view",
 * "lost_diverged", "lost_starved") in {@link #lostCounts()}.
 *
 * <p>Given seeds ({@link #setSeeds}), it tracks those instead of its own detections: each seed
 * starts on the first frame at or after its time less {@link #SEED_TOLERANCE_US}, with that frame's
 * edges around the seed's position as its model and the seed's id.
 */
public final class IcpFilter extends FrameTrackerFilter {
    /** A seed may start on a frame up to this much before its time. */
    public static final long SEED_TOLERANCE_US = 1000;

    /** A feature position to start from (as the CVPR 2023 benchmark gives them). */
    public record Seed(int id, long tUs, double x, double y) { }

    private final IntParam patchSize = params.intParam("patchSizePx", 25, 5, 101, "px",
            "Side of the square patch around each corner; its Canny edge pixels are the model").takesEffectAtReset();
    private final DetectionParameters detection = new DetectionParameters(params);
    private final DoubleParam gate = params.doubleParam("gatePx", 2, 0.1, 50, "px", "Event-to-model matches farther apart are outliers");
    private final DoubleParam registerFraction = params.doubleParam("registerFraction", 1, 0.01, 10, "",
            "Re-register a feature after this fraction of its model size of new events (the paper: 0.5)");
    private final DoubleParam tangentialWeight = params.doubleParam("tangentialWeight", 0.3, 0, 1, "",
            "Weight of an event's distance along the model edge in the registration (0: point-to-line; 1: point-to-point; 0.3 keeps a corner from sliding along an edge that fires alone)");
    private final IntParam maxIterations = params.intParam("maxIterations", 2, 1, 100, "",
            "ICP iterations per registration at most (each starts from the last pose, so few suffice)");
    private final DoubleParam minInliers = params.doubleParam("minInlierFraction", 0.3, 0, 1, "",
            "A feature with fewer of its data points within the gate after a registration is lost (diverged)");
    private final LongParam starveUs = params.longParam("starveUs", 1_000_000, 1, 3_600_000_000L, "µs",
            "A feature without an event in its patch for this long is lost (starved)");
    private final LongParam publishUs = params.longParam("publishUs", 1000, 1, 60_000_000, "µs",
            "Event time between two published results (each holds the updates of its period)");

    private IcpTracker tracker;
    private final IcpTracker.Settings settings = new IcpTracker.Settings();
    private final IcpTracker.Sink sink = new IcpTracker.Sink() {
        @Override
        public void update(IcpTracker.Feature f, long tUs) { updates.add(f, tUs); }

        @Override
        public void lost(IcpTracker.Feature f, long tUs, String reason) { lost.add("lost_" + reason, 1); }
    };
    private List<Seed> seeds = List.of();
    private boolean[] seedUsed = new boolean[0];

    public IcpFilter() {
        super("icp", "Frame-seeded ICP feature tracker (Tedaldi 2016): features from DAVIS frames, moved by events; passes events");
    }

    @Override
    protected void onInitialize(SensorGeometry g) {
        tracker = null;
        reset();
    }

    @Override
    public void reset() {
        if (!isInitialized()) return;
        SensorGeometry g = geometry();
        if (tracker == null || tracker.patchSize() != patchSize.get()) tracker = new IcpTracker(g.width(), g.height(), patchSize.get(), settings);
        tracker.clear();
        clearTrackState();
        seedUsed = new boolean[seeds.size()];
    }

    /** Tracks these instead of detecting features (empty: detect); takes effect at once, clears nothing. */
    public void setSeeds(List<Seed> s) {
        seeds = List.copyOf(s);
        seedUsed = new boolean[seeds.size()];
    }

    /**
     * The ids of the seeds no frame has reached yet (each starts on the first frame at or after its
     * time less {@link #SEED_TOLERANCE_US}); after the recording, those whose time lies after its
     * last frame. Seeds reached whose patch held no edges are counted as lost, {@code seed_without_edges}.
     */
    public List<Integer> seedsNotReached() {
        List<Integer> ids = new java.util.ArrayList<>();
        for (int k = 0; k < seeds.size(); k++) if (!seedUsed[k]) ids.add(seeds.get(k).id());
        return ids;
    }

    /** The tracker (features and their state), for tests and tools. */
    public IcpTracker tracker() { return tracker; }

    @Override
    protected void applyParameters() {
        settings.gatePx = gate.get();
        settings.tangentialWeight = tangentialWeight.get();
        settings.registerFraction = registerFraction.get();
        settings.maxIterations = maxIterations.get();
        settings.minInlierFraction = minInliers.get();
        settings.starveUs = starveUs.get();
    }

    private FeatureDetector.Settings detection() { return detection.settings(tracker.patchSize()); }

    @Override protected long publishPeriodUs() { return publishUs.get(); }
    @Override protected boolean tracking() { return !tracker.features().isEmpty(); }
    @Override protected void event(long t, int x, int y) { tracker.event(t, x, y, sink); }
    @Override protected void publishUpdates() { updates.publish(results, tracker.features(), tracker.patchSize()); }
    @Override protected void dropStarved(long t) { tracker.dropStarved(t, sink); }

    @Override
    public void acceptFrame(Frame frame) {
        if (tracker == null) return;
        framesSeen++;
        long t = frame.timestampUs();
        if (t >= nextPublishUs) tick(t);
        applyParameters();
        if (!seeds.isEmpty()) {
            startSeeds(frame);
            return;
        }
        for (FeatureDetector.Candidate c : detection.detect(frame, tracker.patchSize(), tracker.features(), framesSeen)) {
            tracker.add(nextId++, model(c), t, sink);
        }
    }

    private PointModel model(FeatureDetector.Candidate c) {
        return new PointModel(c.x(), c.y(), c.xs(), c.ys(), c.nx(), c.ny(), c.size(), (int) Math.ceil(gate.get()) + 2);
    }

    private void startSeeds(Frame frame) {
        long t = frame.timestampUs();
        FeatureDetector.Settings s = detection();
        for (int k = 0; k < seeds.size(); k++) {
            Seed sd = seeds.get(k);
            if (seedUsed[k] || sd.tUs() - SEED_TOLERANCE_US > t) continue;
            seedUsed[k] = true;
            FeatureDetector.Candidate c = FeatureDetector.at(frame, s, sd.x(), sd.y());
            if (c == null) {
                lost.add("seed_without_edges", 1);
                continue;
            }
            tracker.add(sd.id(), model(c), t, sink);
        }
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.i32(tracker.patchSize());
        tracker.save(out);
        updates.save(out);
        out.i32(nextId).i64(nextPublishUs).i64(framesSeen);
        boolean[] used = seedUsed;
        byte[] u = new byte[used.length];
        for (int k = 0; k < u.length; k++) u[k] = (byte) (used[k] ? 1 : 0);
        out.bytes(u);
        out.dropCounts(lost);
        out.dropCounts(drops);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        int p = in.i32();
        if (p != tracker.patchSize()) {
            throw new IllegalStateException("state of icp: saved with patchSizePx " + p + ", this instance has " + tracker.patchSize());
        }
        tracker.restore(in);
        updates.restore(in);
        nextId = in.i32();
        nextPublishUs = in.i64();
        framesSeen = in.i64();
        byte[] u = in.byteArray();
        seedUsed = new boolean[seeds.size()];
        for (int k = 0; k < Math.min(u.length, seedUsed.length); k++) seedUsed[k] = u[k] != 0;
        in.dropCounts(lost);
        in.dropCounts(drops);
        in.end();
    }
}
