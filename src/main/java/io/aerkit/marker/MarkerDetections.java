package io.aerkit.marker;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

import java.util.List;

/**
 * The markers decoded in one packet: rows of {@code markers.csv},
 * {@code t_us,id,dictionary,x1,y1,x2,y2,x3,y3,x4,y4}. {@code t_us} is the packet's end (the key
 * that joins it to packets.csv); the corners, in pixels (pixel centres at integer coordinates, as
 * OpenCV's), clockwise from the marker's own top-left, describe the marker at the packet's middle.
 * A packet without detections publishes nothing here (its packets.csv row says 0).
 */
public record MarkerDetections(long timeUs, List<Marker> markers) implements Result {
    /** The result kind: markers.csv, one row per detection per packet. */
    public static final ResultKind<MarkerDetections> KIND = new ResultKind<>("markers", "markers.csv",
            "t_us,id,dictionary,x1,y1,x2,y2,x3,y3,x4,y4", MarkerDetections.class, MarkerDetections::appendRows);

    /**
     * One decoded marker.
     *
     * @param corners x1, y1 … x4, y4 (top-left, top-right, bottom-right, bottom-left of the marker)
     */
    public record Marker(String dictionary, int id, double[] corners) {
        public double centreX() { return 0.25 * (corners[0] + corners[2] + corners[4] + corners[6]); }
        public double centreY() { return 0.25 * (corners[1] + corners[3] + corners[5] + corners[7]); }
    }

    public MarkerDetections {
        markers = List.copyOf(markers);
    }

    @Override
    public void draw(OverlayCanvas canvas) {
        for (Marker m : markers) {
            double[] c = m.corners();
            // the canvas puts pixel centres at +0.5, the corners at integers
            double[] xs = {c[0] + 0.5, c[2] + 0.5, c[4] + 0.5, c[6] + 0.5};
            double[] ys = {c[1] + 0.5, c[3] + 0.5, c[5] + 0.5, c[7] + 0.5};
            int rgb = OverlayCanvas.colorForId(m.id());
            canvas.polygon(xs, ys, rgb);
            canvas.circle(xs[0], ys[0], 1.5, rgb);
            canvas.text(m.centreX() + 0.5, m.centreY() + 0.5, Integer.toString(m.id()), rgb);
        }
    }

    /** Appends one CSV row per marker. */
    public static void appendRows(MarkerDetections d, StringBuilder out) {
        for (Marker m : d.markers) {
            out.append(d.timeUs).append(',').append(m.id()).append(',').append(m.dictionary());
            for (double v : m.corners()) {
                out.append(',');
                ResultKind.appendFixed3(v, out);
            }
            out.append('\n');
        }
    }
}
