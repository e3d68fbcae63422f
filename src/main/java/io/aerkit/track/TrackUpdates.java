package io.aerkit.track;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

import java.util.Arrays;

/**
 * The feature updates of one period of event time, and the features alive at its end with their
 * trails (for drawing). Written as {@code tracks.txt} in the format of uzh-rpg's
 * rpg_feature_tracking_analysis: one line {@code id t x y} per update (t in seconds, positions in
 * sensor pixels with pixel centres at integers, space-separated); and, through {@link #poses()}, as
 * {@code tracks_pose.csv} ({@code id,t_us,x,y,theta_rad}, θ the rotation since the feature's frame).
 * Any feature tracker publishes these, so the viewer, renders and batch replay need nothing per
 * tracker. Immutable once published.
 */
public final class TrackUpdates implements Result {
    /** tracks.txt: {@code id t x y} per update. */
    public static final ResultKind<TrackUpdates> KIND = new ResultKind<>("tracks", "tracks.txt",
            "# id t x y (t in seconds; pixels, centres at integers)", TrackUpdates.class, TrackUpdates::appendRows);
    /** tracks_pose.csv: {@code id,t_us,x,y,theta_rad} per update. */
    public static final ResultKind<Poses> POSE_KIND = new ResultKind<>("tracks_pose", "tracks_pose.csv",
            "id,t_us,x,y,theta_rad", Poses.class, Poses::appendRows);

    private final long timeUs;
    private final int n;
    private final int[] ids;
    private final long[] t;
    private final double[] xyTheta;
    private final int features;
    private final int[] featureIds;
    private final double[] featureXyTheta;
    private final int half;
    private final int[] trailStart;
    private final float[] trails;
    private final Poses poses = new Poses();

    /**
     * Copies {@code n} updates (ids, t, xyTheta: x, y, θ per update) and {@code features} current
     * features (featureIds, featureXyTheta) with their trails ({@code trailStart[k]..trailStart[k+1]}
     * points of {@code trails}, x and y each).
     */
    public TrackUpdates(long timeUs, int n, int[] ids, long[] t, double[] xyTheta, int features, int[] featureIds,
                        double[] featureXyTheta, int patchSize, int[] trailStart, float[] trails) {
        this.timeUs = timeUs;
        this.n = n;
        this.ids = Arrays.copyOf(ids, n);
        this.t = Arrays.copyOf(t, n);
        this.xyTheta = Arrays.copyOf(xyTheta, 3 * n);
        this.features = features;
        this.featureIds = Arrays.copyOf(featureIds, features);
        this.featureXyTheta = Arrays.copyOf(featureXyTheta, 3 * features);
        this.half = patchSize / 2;
        this.trailStart = Arrays.copyOf(trailStart, features + 1);
        this.trails = Arrays.copyOf(trails, 2 * this.trailStart[features]);
    }

    @Override public long timeUs() { return timeUs; }
    public int size() { return n; }
    public int id(int i) { return ids[i]; }
    public long tUs(int i) { return t[i]; }
    public double x(int i) { return xyTheta[3 * i]; }
    public double y(int i) { return xyTheta[3 * i + 1]; }
    public double theta(int i) { return xyTheta[3 * i + 2]; }
    /** Features alive at {@link #timeUs()}. */
    public int features() { return features; }

    /** The same updates as the tracks_pose.csv kind. */
    public Poses poses() { return poses; }

    /** Each feature: its patch (the rotated square), its trail and its id; pixel centres drawn at +0.5. */
    @Override
    public void draw(OverlayCanvas c) {
        double[] xs = new double[4];
        double[] ys = new double[4];
        for (int k = 0; k < features; k++) {
            int rgb = OverlayCanvas.colorForId(featureIds[k]);
            double x = featureXyTheta[3 * k] + 0.5;
            double y = featureXyTheta[3 * k + 1] + 0.5;
            double th = featureXyTheta[3 * k + 2];
            double co = Math.cos(th);
            double si = Math.sin(th);
            double h = half + 0.5;
            double[] ux = {-h, h, h, -h};
            double[] uy = {-h, -h, h, h};
            for (int i = 0; i < 4; i++) {
                xs[i] = x + co * ux[i] - si * uy[i];
                ys[i] = y + si * ux[i] + co * uy[i];
            }
            c.polygon(xs, ys, rgb);
            for (int i = trailStart[k] + 1; i < trailStart[k + 1]; i++) {
                c.line(trails[2 * i - 2] + 0.5, trails[2 * i - 1] + 0.5, trails[2 * i] + 0.5, trails[2 * i + 1] + 0.5, rgb);
            }
            c.circle(x, y, 1.5, rgb);
            c.text(x + h + 1, y - h, Integer.toString(featureIds[k]), rgb);
        }
    }

    /** tracks.txt rows. */
    public static void appendRows(TrackUpdates u, StringBuilder out) {
        for (int i = 0; i < u.n; i++) {
            out.append(u.ids[i]).append(' ');
            appendSeconds(u.t[i], out);
            out.append(' ');
            ResultKind.appendFixed(u.xyTheta[3 * i], 4, out);
            out.append(' ');
            ResultKind.appendFixed(u.xyTheta[3 * i + 1], 4, out);
            out.append('\n');
        }
    }

    /** t_us as seconds with six decimals (exact). */
    static void appendSeconds(long tUs, StringBuilder out) {
        if (tUs < 0) {
            out.append('-');
            tUs = -tUs;
        }
        out.append(tUs / 1_000_000).append('.');
        String frac = Long.toString(tUs % 1_000_000);
        for (int k = frac.length(); k < 6; k++) out.append('0');
        out.append(frac);
    }

    /** The updates as tracks_pose.csv rows; draws nothing (the tracks kind draws the features). */
    public final class Poses implements Result {
        @Override public long timeUs() { return timeUs; }
        @Override public void draw(OverlayCanvas canvas) { }
        public TrackUpdates updates() { return TrackUpdates.this; }

        static void appendRows(Poses p, StringBuilder out) {
            TrackUpdates u = p.updates();
            for (int i = 0; i < u.n; i++) {
                out.append(u.ids[i]).append(',').append(u.t[i]).append(',');
                ResultKind.appendFixed(u.xyTheta[3 * i], 4, out);
                out.append(',');
                ResultKind.appendFixed(u.xyTheta[3 * i + 1], 4, out);
                out.append(',');
                ResultKind.appendFixed(u.xyTheta[3 * i + 2], 6, out);
                out.append('\n');
            }
        }
    }
}
