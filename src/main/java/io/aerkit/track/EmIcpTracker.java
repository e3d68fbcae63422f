package io.aerkit.track;

import io.aerkit.camera.GyroIntegrator;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.surface.NearestPointMap;
import io.aerkit.surface.RadiusNeighbourTable;

import java.util.ArrayList;
import java.util.List;

/**
 * The event-driven part of Li et al.'s line-template tracker (2019): each feature has a template,
 * the edge points of its patch on the frame it was found on, kept relative to the feature; the
 * events inside the patch fill a spatio-temporal window that closes once the feature has moved
 * about {@code windowPx} at its current flow (so the window follows the events' lifetime); then
 * EM-ICP estimates the patch's optical flow v over the window:
 * <ul>
 * <li>E-step: event k, warped back to the window's start ({@code x_k − v·t̄_k}, t̄_k its time since
 *     the start), is softly assigned to the template points p_j within 2.5 σ by the Gaussian kernel
 *     {@code exp(−d²/2σ²)}, normalised over j; an event with no template point in reach takes its
 *     nearest template point with all the weight (the limit of the normalised kernel far from the
 *     template, which widens EM's basin beyond the kernel's reach), within {@code gatePx}; farther
 *     events are outliers;</li>
 * <li>M-step, closed form: {@code v = Σ_kj r_kj t̄_k (x_k − p_j) / Σ_kj r_kj t̄_k²};</li>
 * <li>until v changes the window's displacement by less than {@code tolerancePx}, at most
 *     {@code maxIterations} times.</li>
 * </ul>
 * The feature and its template then move by v·Δt. With a gyroscope ({@link #closeWith}'s rotation),
 * the template is also re-positioned around the feature by the camera's rotation over the window,
 * {@code p_rel(t1) = Nor(K R K⁻¹ p(t0)) − Nor(K R K⁻¹ f(t0))} ({@link RotationWarp}), and within the
 * window an event at fraction s of it is compared with the template turned by s of that rotation
 * (linearised), so that a fast roll does not smear the window.
 *
 * <p>Events are taken only in the inner part of the patch, {@code 2.5σ} in from its border: an event
 * near the border would see only the template points on one side of it and be pulled outwards.
 * Nearest-template look-ups read a {@link RadiusNeighbourTable} over the template (rebuilt when the
 * IMU turns it), never scan it. A feature is lost when its point leaves the sensor ("left_view"),
 * when fewer than {@code minInlierFraction} of a window's events have a template point in reach
 * ("diverged"), or after {@code starveUs} without an event ("starved").
 *
 * <p>Knows nothing of frames, files or the pipeline: features come in through {@link #add}, updates
 * go out through a {@link Sink}. Not thread-safe.
 */
public final class EmIcpTracker {
    /** Receives every update and loss, in event order. */
    public interface Sink {
        /** Feature f has a new position at tUs (also called once when it is added). */
        void update(Feature f, long tUs);

        default void lost(Feature f, long tUs, String reason) { }
    }

    /** Gives the camera's orientation now, when known. */
    public interface RotationSource {
        /**
         * The camera's orientation at {@code tUs} (a unit quaternion w, x, y, z into q, relative to
         * any fixed frame), or false when there is none (no gyroscope, or it is switched off). Asked
         * only for the time of the event being processed.
         */
        boolean orientation(long tUs, double[] q);
    }

    /** Settings read on every event; change them between packets. */
    public static final class Settings {
        public double sigmaPx = 1;
        public double gatePx = 4;
        public double windowPx = 2;
        public int minWindowEvents = 30;
        public int maxWindowEvents = 600;
        public int maxIterations = 10;
        public double tolerancePx = 0.05;
        public double minInlierFraction = 0.3;
        public long starveUs = 1_000_000;
        public int trailSpacingUs = 2000;
    }

    /** Kernel reach in σ: weights beyond exp(−2.5²/2) ≈ 0.04 are taken as 0. */
    static final double REACH_SIGMAS = 2.5;
    /** Cells per pixel of the neighbour table. */
    private static final int TABLE_SCALE = 2;
    private static final int LUT = 1024;

    /** One tracked feature. */
    public static final class Feature implements TrackedFeature {
        final int id;
        final int half;
        final double[] rx;
        final double[] ry;
        RadiusNeighbourTable table;
        NearestPointMap nearest;
        /** The template turned since {@link #nearest} was built; the half side it was built with. */
        boolean nearestStale = true;
        int nearestHalf;
        double tableSigma;
        double x;
        double y;
        double theta;
        double vx;
        double vy;
        boolean hasFlow;
        long t0;
        /** The camera's orientation at t0, when known (q0[0] NaN: not known). */
        final double[] q0 = {Double.NaN, 0, 0, 0};
        int count;
        final int[] ex;
        final int[] ey;
        final long[] et;
        long bornUs;
        long lastEventUs;
        int inliers;
        final Trail trail = new Trail();
        double minX, minY, maxX, maxY;

        Feature(int id, int patchSize, double x, double y, double[] rx, double[] ry, int capacity, long tUs) {
            this.id = id;
            this.half = patchSize / 2;
            this.x = x;
            this.y = y;
            this.rx = rx;
            this.ry = ry;
            this.ex = new int[capacity];
            this.ey = new int[capacity];
            this.et = new long[capacity];
            this.t0 = tUs;
            this.bornUs = tUs;
            this.lastEventUs = tUs;
        }

        @Override public int id() { return id; }
        @Override public double x() { return x; }
        @Override public double y() { return y; }
        @Override public double theta() { return theta; }
        @Override public int trail(float[] xy) { return trail.copy(xy); }
        public int templateSize() { return rx.length; }
        /** Template point i relative to the feature, px. */
        public double templateX(int i) { return rx[i]; }
        public double templateY(int i) { return ry[i]; }
        /** Flow of the last window, px/s. */
        public double flowX() { return vx * 1e6; }
        public double flowY() { return vy * 1e6; }
        public long bornUs() { return bornUs; }
        public int inliers() { return inliers; }
    }

    private final int width;
    private final int height;
    private final int patchSize;
    private final int capacity;
    private final Settings settings;
    private final List<Feature> features = new ArrayList<>();
    private final PatchGrid grid;
    private final float[] lut = new float[LUT + 1];
    private double lutSigma = Double.NaN;
    private final double[] r9 = new double[9];
    private final double[] q1 = new double[4];
    private final double[] p0 = new double[2];
    private final double[] p1 = new double[2];
    private long windows;
    private long iterations;

    public EmIcpTracker(int width, int height, int patchSize, int capacity, Settings settings) {
        this.width = width;
        this.height = height;
        this.patchSize = patchSize;
        this.capacity = capacity;
        this.settings = settings;
        this.grid = new PatchGrid(width, height);
    }

    public int patchSize() { return patchSize; }
    public int capacity() { return capacity; }
    public List<Feature> features() { return features; }
    /** Windows closed and EM iterations run since the last {@link #clear}. */
    public long windows() { return windows; }
    public long iterations() { return iterations; }

    public void clear() {
        features.clear();
        windows = 0;
        iterations = 0;
        rebuildGrid();
    }

    /** The feature's patch box (for the cell grid): its square widened by the window's travel. */
    private void box(Feature f) {
        double r = f.half + settings.windowPx + 1.5;
        f.minX = f.x - r;
        f.maxX = f.x + r;
        f.minY = f.y - r;
        f.maxY = f.y + r;
    }

    private void rebuildGrid() {
        grid.reset(features.size());
        for (int k = 0; k < features.size(); k++) {
            Feature f = features.get(k);
            grid.set(k, f.minX, f.minY, f.maxX, f.maxY);
        }
    }

    /**
     * Adds a feature at (x, y), found at {@code tUs}, with its template points (xs, ys: sensor
     * pixels); the sink hears its first position.
     */
    public Feature add(int id, double x, double y, double[] xs, double[] ys, int n, long tUs, RotationSource rot, Sink sink) {
        double[] rx = new double[n];
        double[] ry = new double[n];
        for (int i = 0; i < n; i++) {
            rx[i] = xs[i] - x;
            ry[i] = ys[i] - y;
        }
        Feature f = new Feature(id, patchSize, x, y, rx, ry, capacity, tUs);
        if (rot != null && rot.orientation(tUs, q1)) System.arraycopy(q1, 0, f.q0, 0, 4);
        buildTable(f);
        box(f);
        features.add(f);
        rebuildGrid();
        f.trail.add(tUs, x, y, settings.trailSpacingUs);
        sink.update(f, tUs);
        return f;
    }

    private void buildTable(Feature f) {
        double reach = REACH_SIGMAS * settings.sigmaPx;
        double side = patchSize + 2 * reach + 4;
        if (f.table == null || f.tableSigma != settings.sigmaPx) {
            f.table = new RadiusNeighbourTable(-side / 2, -side / 2, side, side, TABLE_SCALE, reach);
            f.tableSigma = settings.sigmaPx;
        }
        f.table.build(f.rx, f.ry, f.rx.length);
        f.nearestStale = true; // rebuilt when a window first needs it: most windows under a turning template never do
    }

    private NearestPointMap nearest(Feature f) {
        int m = (int) Math.ceil((patchSize + 2 * REACH_SIGMAS * settings.sigmaPx + 4) / 2);
        if (f.nearest == null || f.nearestHalf != m) {
            f.nearest = new NearestPointMap(-m, -m, 2 * m + 1, 2 * m + 1, TABLE_SCALE, f.rx, f.ry, f.rx.length);
            f.nearestHalf = m;
        } else if (f.nearestStale) {
            f.nearest.rebuild(f.rx, f.ry, f.rx.length); // in place: the map's arrays are kept
        }
        f.nearestStale = false;
        return f.nearest;
    }

    private void buildLut() {
        if (lutSigma == settings.sigmaPx) return;
        lutSigma = settings.sigmaPx;
        double reach2 = REACH_SIGMAS * REACH_SIGMAS;
        for (int i = 0; i <= LUT; i++) {
            double d2 = reach2 * i / LUT; // in σ²
            lut[i] = (float) Math.exp(-d2 / 2);
        }
    }

    /** One event (inside the sensor) at {@code tUs}. */
    public void event(long tUs, int x, int y, RotationSource rot, Sink sink) {
        boolean lost = false;
        long[] bits = grid.bits();
        int base = grid.base(x, y);
        int words = grid.words();
        for (int w = 0; w < words; w++) {
            long b = bits[base + w];
            while (b != 0) {
                int k = (w << 6) + Long.numberOfTrailingZeros(b);
                b &= b - 1;
                Feature f = features.get(k);
                if (f.count < 0 || x < f.minX || x > f.maxX || y < f.minY || y > f.maxY) continue;
                lost |= accept(f, k, tUs, x, y, rot, sink);
            }
        }
        if (lost) removeLost();
    }

    /** Feature f (index k) may take the event; closes its window when due; true when f got lost. */
    private boolean accept(Feature f, int k, long tUs, int x, int y, RotationSource rot, Sink sink) {
        double dt = tUs - f.t0;
        double lim = f.half + 0.5 - REACH_SIGMAS * settings.sigmaPx;
        if (Math.abs(x - (f.x + f.vx * dt)) > lim || Math.abs(y - (f.y + f.vy * dt)) > lim) return false;
        int c = f.count;
        f.ex[c] = x;
        f.ey[c] = y;
        f.et[c] = tUs;
        f.count = ++c;
        f.lastEventUs = tUs;
        boolean due;
        if (c >= f.ex.length || c >= settings.maxWindowEvents) {
            due = true;
        } else if (c < Math.max(settings.minWindowEvents, f.hasFlow ? 0 : f.rx.length)) {
            due = false;
        } else {
            due = f.hasFlow && Math.hypot(f.vx, f.vy) * dt >= settings.windowPx;
            if (!f.hasFlow) due = true; // the first window: as many events as template points
        }
        if (!due) return false;
        grid.clear(k);
        boolean lost = close(f, tUs, rot, sink);
        if (!lost) grid.set(k, f.minX, f.minY, f.maxX, f.maxY);
        return lost;
    }

    /** Runs EM-ICP on f's window, ending at t1; moves f; true when it got lost. */
    boolean close(Feature f, long t1, RotationSource rot, Sink sink) {
        windows++;
        buildLut();
        if (f.tableSigma != settings.sigmaPx) buildTable(f);   // sigmaPx changed since the table was built
        int n = f.count;
        double span = t1 - f.t0;
        // the template's linearised turn over the window, relative to the feature: rel(t1) ≈ J·rel(t0)
        boolean known = rot != null && rot.orientation(t1, q1);
        boolean turn = known && span > 0 && !Double.isNaN(f.q0[0]);
        if (turn) GyroIntegrator.relative(f.q0, q1, r9);
        double j00 = 0, j01 = 0, j10 = 0, j11 = 0; // J − I
        RotationWarp warp = turn ? warp() : null;
        if (turn) {
            warp.prepare(r9);
            double h = 5;
            warp.map(f.x, f.y, p0);
            warp.map(f.x + h, f.y, p1);
            j00 = (p1[0] - p0[0]) / h - 1;
            j10 = (p1[1] - p0[1]) / h;
            warp.map(f.x, f.y + h, p1);
            j01 = (p1[0] - p0[0]) / h;
            j11 = (p1[1] - p0[1]) / h - 1;
        }
        double sigma = settings.sigmaPx;
        double reach2 = REACH_SIGMAS * REACH_SIGMAS * sigma * sigma;
        double gate2 = settings.gatePx * settings.gatePx;
        NearestPointMap near = null;
        double lutScale = LUT / reach2;
        double vx = f.vx;
        double vy = f.vy;
        RadiusNeighbourTable tab = f.table;
        int[] idx = tab.indices();
        double[] rx = f.rx;
        double[] ry = f.ry;
        int inl = 0;
        double inv = span > 0 ? 1 / span : 0;
        for (int it = 0; it < settings.maxIterations; it++) {
            iterations++;
            double numX = 0, numY = 0, den = 0;
            inl = 0;
            for (int e = 0; e < n; e++) {
                double tb = f.et[e] - f.t0;
                double ux = f.ex[e] - f.x;
                double uy = f.ey[e] - f.y;
                double qx = ux - vx * tb;
                double qy = uy - vy * tb;
                double s = tb * inv;
                if (turn) { // into the template's frame at the window's start: (I + s(J − I))⁻¹ ≈ I − s(J − I)
                    double ax = qx - s * (j00 * qx + j01 * qy);
                    double ay = qy - s * (j10 * qx + j11 * qy);
                    qx = ax;
                    qy = ay;
                }
                int cell = tab.cell(qx, qy);
                double sw = 0, sx = 0, sy = 0;
                for (int m = cell < 0 ? 0 : tab.first(cell), end = cell < 0 ? 0 : tab.first(cell + 1); m < end; m++) {
                    int j = idx[m];
                    double dx = rx[j] - qx;
                    double dy = ry[j] - qy;
                    double d2 = dx * dx + dy * dy;
                    if (d2 >= reach2) continue;
                    double wgt = lut[(int) (d2 * lutScale)];
                    sw += wgt;
                    sx += wgt * rx[j];
                    sy += wgt * ry[j];
                }
                if (sw == 0) { // beyond the kernel's reach: the nearest template point, within the gate
                    if (near == null) near = nearest(f);
                    int j = near.nearest(qx, qy);
                    if (j < 0) continue;
                    double dx = rx[j] - qx;
                    double dy = ry[j] - qy;
                    if (dx * dx + dy * dy > gate2) continue;
                    sw = 1;
                    sx = rx[j];
                    sy = ry[j];
                }
                inl++;
                double px = sx / sw; // the soft template point, in the template's frame
                double py = sy / sw;
                if (turn) {
                    double bx = px + s * (j00 * px + j01 * py);
                    double by = py + s * (j10 * px + j11 * py);
                    px = bx;
                    py = by;
                }
                numX += tb * (ux - px);
                numY += tb * (uy - py);
                den += tb * tb;
            }
            if (den <= 0) break;
            double nx = numX / den;
            double ny = numY / den;
            double change = Math.hypot(nx - vx, ny - vy) * span;
            vx = nx;
            vy = ny;
            if (change < settings.tolerancePx) break;
        }
        f.inliers = inl;
        if (n == 0 || inl < Math.max(3, settings.minInlierFraction * n)) {
            lose(f, t1, sink, "diverged");
            return true;
        }
        f.vx = vx;
        f.vy = vy;
        f.hasFlow = true;
        double nx = f.x + vx * span;
        double ny = f.y + vy * span;
        if (turn) reposition(f, warp, nx, ny);
        f.x = nx;
        f.y = ny;
        f.t0 = t1;
        if (known) System.arraycopy(q1, 0, f.q0, 0, 4);
        else f.q0[0] = Double.NaN;
        f.count = 0;
        box(f);
        f.trail.add(t1, f.x, f.y, settings.trailSpacingUs);
        sink.update(f, t1); // also the update that takes it out of view: its track reaches the border
        if (f.x < -0.5 || f.y < -0.5 || f.x > width - 0.5 || f.y > height - 0.5) {
            lose(f, t1, sink, "left_view");
            return true;
        }
        return false;
    }

    /** The template around the feature's new position: each point's rotated image less the feature's. */
    private void reposition(Feature f, RotationWarp warp, double nx, double ny) {
        warp.map(f.x, f.y, p0);
        double moved = 0;
        for (int i = 0; i < f.rx.length; i++) {
            warp.map(f.x + f.rx[i], f.y + f.ry[i], p1);
            double ax = p1[0] - p0[0];
            double ay = p1[1] - p0[1];
            moved = Math.max(moved, Math.abs(ax - f.rx[i]) + Math.abs(ay - f.ry[i]));
            f.rx[i] = ax;
            f.ry[i] = ay;
        }
        warp.map(f.x + 10, f.y, p1);
        f.theta += Math.atan2(p1[1] - p0[1], p1[0] - p0[0]);
        if (moved > 1e-4) buildTable(f);
    }

    private RotationWarp warp;

    /** Sets the camera model the template is turned through (null: the default of {@link RotationWarp}). */
    void camera(io.aerkit.camera.CameraCalibration c) { warp = new RotationWarp(c, width, height); }

    private RotationWarp warp() {
        if (warp == null) warp = new RotationWarp(null, width, height);
        return warp;
    }

    private void lose(Feature f, long tUs, Sink sink, String reason) {
        f.count = -1;
        sink.lost(f, tUs, reason);
    }

    private void removeLost() {
        features.removeIf(f -> f.count < 0);
        rebuildGrid();
    }

    /**
     * End of the stream: closes every open window that holds at least {@code minWindowEvents}
     * events at its last event, so that each track ends at its feature's last events rather than
     * at the last full window.
     */
    public void flush(RotationSource rot, Sink sink) {
        boolean lost = false;
        for (Feature f : features) {
            if (f.count >= Math.max(3, settings.minWindowEvents)) lost |= close(f, f.et[f.count - 1], rot, sink);
        }
        if (lost) removeLost();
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

    /** Writes every feature: template, window, position, flow and trail. */
    public void save(StateWriter out) {
        out.i64(windows).i64(iterations);
        out.i32(features.size());
        for (Feature f : features) {
            out.i32(f.id).doubles(f.rx).doubles(f.ry);
            out.f64(f.x).f64(f.y).f64(f.theta).f64(f.vx).f64(f.vy).i32(f.hasFlow ? 1 : 0).i64(f.t0).doubles(f.q0);
            out.ints(f.ex, 0, f.count).ints(f.ey, 0, f.count).longs(f.et, 0, f.count);
            out.i64(f.bornUs).i64(f.lastEventUs).i32(f.inliers);
            f.trail.save(out);
        }
    }

    /** Reads what {@link #save} wrote, replacing every feature. */
    public void restore(StateReader in) {
        features.clear();
        windows = in.i64();
        iterations = in.i64();
        int n = in.i32();
        for (int k = 0; k < n; k++) {
            int id = in.i32();
            double[] rx = in.doubleArray();
            double[] ry = in.doubleArray();
            double x = in.f64();
            double y = in.f64();
            Feature f = new Feature(id, patchSize, x, y, rx, ry, capacity, 0);
            f.theta = in.f64();
            f.vx = in.f64();
            f.vy = in.f64();
            f.hasFlow = in.i32() != 0;
            f.t0 = in.i64();
            in.doubles(f.q0);
            int[] ex = in.intArray();
            int[] ey = in.intArray();
            long[] et = in.longArray();
            f.count = ex.length;
            System.arraycopy(ex, 0, f.ex, 0, f.count);
            System.arraycopy(ey, 0, f.ey, 0, f.count);
            System.arraycopy(et, 0, f.et, 0, f.count);
            f.bornUs = in.i64();
            f.lastEventUs = in.i64();
            f.inliers = in.i32();
            f.trail.restore(in);
            buildTable(f);
            box(f);
            features.add(f);
        }
        rebuildGrid();
    }
}
