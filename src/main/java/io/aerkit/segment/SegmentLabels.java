package io.aerkit.segment;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * The label of every event of one segmentation window: rows {@code window,t_us,x,y,label} of
 * {@code labels.csv}, label −1 for events left as noise. Drawn as each event's pixel in its
 * cluster's colour ({@link OverlayCanvas#colorForId}; noise grey), so the viewer and the PNG
 * renders colour events by cluster with no code of their own. Immutable once published.
 */
public final class SegmentLabels implements Result {
    public static final ResultKind<SegmentLabels> KIND = new ResultKind<>("labels", "labels.csv",
            "window,t_us,x,y,label", SegmentLabels.class, SegmentLabels::appendRows);
    /** The colour of events left unassigned. */
    public static final int NOISE_RGB = 0x606060;

    private final long window;
    private final long timeUs;
    private final long[] ts;
    private final short[] xs;
    private final short[] ys;
    private final int[] labels;

    /** Takes the arrays (not copied: the filter hands over fresh ones). */
    SegmentLabels(long window, long timeUs, long[] ts, short[] xs, short[] ys, int[] labels) {
        this.window = window;
        this.timeUs = timeUs;
        this.ts = ts;
        this.xs = xs;
        this.ys = ys;
        this.labels = labels;
    }

    @Override public long timeUs() { return timeUs; }
    public long window() { return window; }
    public int size() { return labels.length; }
    public long t(int i) { return ts[i]; }
    public int x(int i) { return xs[i]; }
    public int y(int i) { return ys[i]; }
    public int label(int i) { return labels[i]; }

    @Override
    public void draw(OverlayCanvas canvas) {
        for (int i = 0; i < labels.length; i++) {
            int l = labels[i];
            canvas.pixel(xs[i], ys[i], l < 0 ? NOISE_RGB : OverlayCanvas.colorForId(l));
        }
    }

    static void appendRows(SegmentLabels s, StringBuilder out) {
        for (int i = 0; i < s.labels.length; i++) {
            out.append(s.window).append(',').append(s.ts[i]).append(',').append(s.xs[i]).append(',').append(s.ys[i])
                    .append(',').append(s.labels[i]).append('\n');
        }
    }
}
