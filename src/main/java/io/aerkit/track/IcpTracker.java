package io.aerkit.track;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.ArrayList;
import java.util.List;

/**
 * The event-driven part of Tedaldi et al.'s tracker (2016): features, each a {@link PointModel}
 * from a frame and a data point set fed by the events inside its patch, registered by
 * {@link RigidIcp}. An event enters the data set (a FIFO as large as the model set, the newest
 * replacing the oldest) of every feature whose patch (the model's square, at the feature's current
 * pose) it falls in; after every {@code registerFraction × model size} new events of a feature its
 * data set is registered to its model from the current pose. A feature is lost when its reference
 * point leaves the sensor ("left_view"), when fewer than {@code minInlierFraction} of its data points
 * lie within the gate after a registration ("diverged"), or when no event entered its patch for
 * {@code starveUs} ("starved", checked by {@link #dropStarved}).
 *
 * <p>Knows nothing of frames, files or the pipeline: features come in through {@link #add}, updates
 * go out through a {@link Sink}. Not thread-safe.
 */
public final class IcpTracker {
    /** Receives every pose update and every loss, in event order. */
    public interface Sink {
        /** Feature {@code f} has a new pose at {@code tUs} (also called once when it is added). */
        void update(Feature f, long tUs);

        /** Feature {@code f} was lost at {@code tUs} for {@code reason} (left_view, diverged, starved). */
        default void lost(Feature f, long tUs, String reason) { }
    }

    /** Settings read on every event; change them between packets. */
    public static final class Settings {
        public double gatePx = 2;
        public double tangentialWeight = 0.3;
        public double registerFraction = 1;
        public int maxIterations = 2;
        public double tolerancePx = 0.01;
        public double minInlierFraction = 0.3;
        public long starveUs = 1_000_000;
        public int trailSpacingUs = 2000;
    }

    /** One tracked feature. */
    public static final class Feature implements TrackedFeature {
        final int id;
        final PointModel model;
        final int half;
        final float[] dx;
        final float[] dy;
        int count;
        int head;
        int sinceRegistration;
        double theta;
        double x;
        double y;
        double cos = 1;
        double sin = 0;
        long bornUs;
        long lastEventUs;
        long lastUpdateUs;
        int inliers;
        double meanErrorPx;
        // bounding box of the patch at the current pose (for a cheap first test)
        double minX, minY, maxX, maxY;
        final Trail trail = new Trail();

        Feature(int id, PointModel model, int patchSize, long tUs) {
            this.id = id;
            this.model = model;
            this.half = patchSize / 2;
            this.dx = new float[model.size()];
            this.dy = new float[model.size()];
            this.x = model.refX();
            this.y = model.refY();
            this.bornUs = tUs;
            this.lastEventUs = tUs;
            this.lastUpdateUs = tUs;
            pose(0, x, y);
        }

        void pose(double th, double px, double py) {
            theta = th;
            x = px;
            y = py;
            cos = Math.cos(th);
            sin = Math.sin(th);
            double r = half * (Math.abs(cos) + Math.abs(sin)) + 0.5;
            minX = px - r; maxX = px + r; minY = py - r; maxY = py + r;
        }

        @Override public int id() { return id; }
        public PointModel model() { return model; }
        /** Reference point (the corner) now, px (pixel centres at integers). */
        @Override public double x() { return x; }
        @Override public double y() { return y; }
        /** Rotation since the frame the model came from, rad (positive from +x towards +y). */
        @Override public double theta() { return theta; }
        public long bornUs() { return bornUs; }
        public int inliers() { return inliers; }
        public double meanErrorPx() { return meanErrorPx; }
        @Override public int trail(float[] xy) { return trail.copy(xy); }
    }

    private final int width;
    private final int height;
    private final int patchSize;
    private final Settings settings;
    private final List<Feature> features = new ArrayList<>();
    private final RigidIcp icp = new RigidIcp();
    /** Which features' patches may hold a pixel (their bounding boxes' cells). */
    private final PatchGrid grid;

    public IcpTracker(int width, int height, int patchSize, Settings settings) {
        this.width = width;
        this.height = height;
        this.patchSize = patchSize;
        this.settings = settings;
        this.grid = new PatchGrid(width, height);
    }

    /** Rebuilds the cell grid for the current features (after a feature was added or removed). */
    private void rebuildGrid() {
        grid.reset(features.size());
        for (int k = 0; k < features.size(); k++) mark(features.get(k), k);
    }

    private void mark(Feature f, int k) { grid.set(k, f.minX, f.minY, f.maxX, f.maxY); }

    public int patchSize() { return patchSize; }
    public List<Feature> features() { return features; }

    /** Adds a feature whose model came from a frame at {@code tUs}; the sink hears its first position. */
    public Feature add(int id, PointModel model, long tUs, Sink sink) {
        Feature f = new Feature(id, model, patchSize, tUs);
        features.add(f);
        rebuildGrid();
        f.trail.add(tUs, f.x, f.y, settings.trailSpacingUs);
        sink.update(f, tUs);
        return f;
    }

    public void clear() {
        features.clear();
        rebuildGrid();
    }

    /** One event (inside the sensor) at time {@code tUs}. */
    public void event(long tUs, int ex, int ey, Sink sink) {
        boolean lost = false;
        long[] cells = grid.bits();
        int base = grid.base(ex, ey);
        int words = grid.words();
        for (int w = 0; w < words; w++) {
            long bits = cells[base + w];
            while (bits != 0) {
                int k = (w << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                Feature f = features.get(k);
                if (f.count < 0 || ex < f.minX || ex > f.maxX || ey < f.minY || ey > f.maxY) continue;
                lost |= accept(f, k, tUs, ex, ey, sink);
            }
        }
        if (lost) removeLost();
    }

    /** Feature f (index k) may hold the event: adds it when inside the patch, registers when due; true when f got lost. */
    private boolean accept(Feature f, int k, long tUs, int ex, int ey, Sink sink) {
        double px = ex - f.x;
        double py = ey - f.y;
        double mx = f.cos * px + f.sin * py;
        double my = -f.sin * px + f.cos * py;
        double lim = f.half + 0.5;
        if (mx < -lim || mx > lim || my < -lim || my > lim) return false;
        int cap = f.dx.length;
        f.dx[f.head] = ex;
        f.dy[f.head] = ey;
        f.head = f.head + 1 == cap ? 0 : f.head + 1;
        if (f.count < cap) f.count++;
        f.lastEventUs = tUs;
        int every = Math.max(1, (int) Math.round(settings.registerFraction * cap));
        if (++f.sinceRegistration < every) return false;
        f.sinceRegistration = 0;
        grid.clear(k);
        boolean lost = register(f, tUs, sink);
        if (!lost) mark(f, k);
        return lost;
    }

    /** Registers f; true when it got lost. */
    private boolean register(Feature f, long tUs, Sink sink) {
        int minInliers = Math.max(3, (int) Math.ceil(settings.minInlierFraction * f.count));
        boolean ok = icp.register(f.dx, f.dy, f.count, f.model, f.theta, f.x, f.y, settings.gatePx, settings.tangentialWeight, settings.maxIterations,
                settings.tolerancePx, 3);
        if (!ok || icp.inliers() < minInliers) {
            lose(f, tUs, sink, "diverged");
            return true;
        }
        f.pose(icp.theta(), icp.x(), icp.y());
        f.inliers = icp.inliers();
        f.meanErrorPx = icp.meanErrorPx();
        f.lastUpdateUs = tUs;
        if (f.x < -0.5 || f.y < -0.5 || f.x > width - 0.5 || f.y > height - 0.5) {
            lose(f, tUs, sink, "left_view");
            return true;
        }
        f.trail.add(tUs, f.x, f.y, settings.trailSpacingUs);
        sink.update(f, tUs);
        return false;
    }

    private void lose(Feature f, long tUs, Sink sink, String reason) {
        f.count = -1; // marks it for removal
        sink.lost(f, tUs, reason);
    }

    private void removeLost() {
        features.removeIf(f -> f.count < 0);
        rebuildGrid();
    }

    /** Drops the features no event entered for {@code starveUs} before {@code tUs}. */
    public void dropStarved(long tUs, Sink sink) {
        boolean any = false;
        for (Feature f : features) {
            if (tUs - f.lastEventUs > settings.starveUs) {
                lose(f, tUs, sink, "starved");
                any = true;
            }
        }
        if (any) removeLost();
    }

    /** Writes every feature: model, data set, pose and trail. */
    public void save(StateWriter out) {
        out.i32(features.size());
        for (Feature f : features) {
            PointModel m = f.model;
            out.i32(f.id).f64(m.refX()).f64(m.refY()).i32(m.margin());
            out.doubles(m.xs()).doubles(m.ys()).doubles(m.nxs()).doubles(m.nys());
            out.floats(f.dx).floats(f.dy).i32(f.count).i32(f.head).i32(f.sinceRegistration);
            out.f64(f.theta).f64(f.x).f64(f.y).i64(f.bornUs).i64(f.lastEventUs).i64(f.lastUpdateUs);
            out.i32(f.inliers).f64(f.meanErrorPx);
            f.trail.save(out);
        }
    }

    /** Reads what {@link #save} wrote, replacing every feature. */
    public void restore(StateReader in) {
        features.clear();
        int n = in.i32();
        for (int k = 0; k < n; k++) {
            int id = in.i32();
            double rx = in.f64();
            double ry = in.f64();
            int margin = in.i32();
            double[] xs = in.doubleArray();
            double[] ys = in.doubleArray();
            double[] nx = in.doubleArray();
            double[] ny = in.doubleArray();
            PointModel m = new PointModel(rx, ry, xs, ys, nx, ny, xs.length, margin);
            Feature f = new Feature(id, m, patchSize, 0);
            in.floats(f.dx);
            in.floats(f.dy);
            f.count = in.i32();
            f.head = in.i32();
            f.sinceRegistration = in.i32();
            double th = in.f64();
            double x = in.f64();
            double y = in.f64();
            f.pose(th, x, y);
            f.bornUs = in.i64();
            f.lastEventUs = in.i64();
            f.lastUpdateUs = in.i64();
            f.inliers = in.i32();
            f.meanErrorPx = in.f64();
            f.trail.restore(in);
            features.add(f);
        }
        rebuildGrid();
    }
}
