package io.aerkit.segment;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * Each cluster's motion model in one window: rows
 * {@code window,t_us,cluster,vx_px_s,vy_px_s,omega_rad_s,scale_per_s,events,cx,cy} of
 * {@code models.csv} (the flow at pixel (x, y) is (vx − ω (y − c_y) + s (x − c_x), vy + ω (x − c_x)
 * + s (y − c_y)) about the sensor's centre (c_x, c_y); ω and s are 0 for the translation model;
 * cx, cy the centroid of the cluster's events). Drawn as each cluster's flow over 0.1 s from its
 * centroid, with its id.
 */
public final class SegmentModels implements Result {
    public static final ResultKind<SegmentModels> KIND = new ResultKind<>("models", "models.csv",
            "window,t_us,cluster,vx_px_s,vy_px_s,omega_rad_s,scale_per_s,events,cx,cy", SegmentModels.class,
            SegmentModels::appendRows);

    private final long window;
    private final long timeUs;
    private final long[] ids;
    private final double[][] models;
    private final int[] events;
    private final double[] centroids;

    SegmentModels(long window, long timeUs, long[] ids, double[][] models, int[] events, double[] centroids) {
        this.window = window;
        this.timeUs = timeUs;
        this.ids = ids;
        this.models = models;
        this.events = events;
        this.centroids = centroids;
    }

    @Override public long timeUs() { return timeUs; }
    public long window() { return window; }
    public int size() { return ids.length; }
    public long id(int i) { return ids[i]; }
    /** vx, vy (px/s), ω (rad/s), s (1/s) of cluster i. */
    public double[] model(int i) { return models[i].clone(); }
    public int events(int i) { return events[i]; }

    @Override
    public void draw(OverlayCanvas canvas) {
        for (int i = 0; i < ids.length; i++) {
            double x = centroids[2 * i] + 0.5;
            double y = centroids[2 * i + 1] + 0.5;
            int rgb = OverlayCanvas.colorForId(ids[i]);
            canvas.line(x, y, x + 0.1 * models[i][0], y + 0.1 * models[i][1], rgb);
            canvas.circle(x, y, 2, rgb);
            canvas.text(x + 3, y - 3, Long.toString(ids[i]), rgb);
        }
    }

    static void appendRows(SegmentModels s, StringBuilder out) {
        for (int i = 0; i < s.ids.length; i++) {
            out.append(s.window).append(',').append(s.timeUs).append(',').append(s.ids[i]);
            for (int k = 0; k < 4; k++) {
                out.append(',');
                ResultKind.appendFixed(s.models[i][k], k < 2 ? 3 : 6, out);
            }
            out.append(',').append(s.events[i]).append(',');
            ResultKind.appendFixed3(s.centroids[2 * i], out);
            out.append(',');
            ResultKind.appendFixed3(s.centroids[2 * i + 1], out);
            out.append('\n');
        }
    }
}
