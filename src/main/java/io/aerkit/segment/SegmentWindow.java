package io.aerkit.segment;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * One segmentation window: a row {@code window,t_start_us,t_end_us,events,clusters,seconds} of
 * {@code windows.csv}; {@code seconds} is the window's length in stream time (the time it took to
 * compute is measured by {@code aerkit bench}, so that the results stay a function of the input).
 */
public record SegmentWindow(long window, long tStartUs, long tEndUs, int events, int clusters) implements Result {
    public static final ResultKind<SegmentWindow> KIND = new ResultKind<>("windows", "windows.csv",
            "window,t_start_us,t_end_us,events,clusters,seconds", SegmentWindow.class, SegmentWindow::appendRows);

    @Override public long timeUs() { return tEndUs; }

    @Override public void draw(OverlayCanvas canvas) { }

    static void appendRows(SegmentWindow w, StringBuilder out) {
        out.append(w.window).append(',').append(w.tStartUs).append(',').append(w.tEndUs).append(',').append(w.events)
                .append(',').append(w.clusters).append(',');
        ResultKind.appendFixed(Math.max(0, w.tEndUs - w.tStartUs) * 1e-6, 6, out);
        out.append('\n');
    }
}
