package io.aerkit.lines;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * A snapshot of the local orientation field from the {@code orientation} filter: for each pixel
 * that had an event with an angle in the snapshot period, the time of its latest such event and
 * its level-line orientation (degrees in [0, 180), 0 horizontal, 90 vertical, image
 * coordinates). Written as rows of {@code orientations.csv}: {@code t_us,x,y,angle_deg}, where
 * t_us is the event's time (the snapshot's own time is the end of its period). Draws one short
 * tick per pixel along the level line, coloured by orientation. Immutable once published.
 */
public final class OrientationField implements Result {
    /** The result kind: file orientations.csv, one row per pixel per snapshot. */
    public static final ResultKind<OrientationField> KIND = new ResultKind<>("orientations", "orientations.csv",
            "t_us,x,y,angle_deg", OrientationField.class, OrientationField::appendRows);

    /** Half-length of a drawn tick, px. */
    private static final double TICK_PX = 1.5;

    private final long timeUs;
    private final long[] eventUs;
    private final short[] xs;
    private final short[] ys;
    private final float[] angleDeg;

    /** Takes ownership of the arrays (one entry per pixel). */
    OrientationField(long timeUs, long[] eventUs, short[] xs, short[] ys, float[] angleDeg) {
        this.timeUs = timeUs;
        this.eventUs = eventUs;
        this.xs = xs;
        this.ys = ys;
        this.angleDeg = angleDeg;
    }

    /** End of the snapshot period (event time, µs). */
    @Override public long timeUs() { return timeUs; }
    public int size() { return xs.length; }
    public long eventUs(int i) { return eventUs[i]; }
    public int x(int i) { return xs[i]; }
    public int y(int i) { return ys[i]; }
    public double angleDeg(int i) { return angleDeg[i]; }

    @Override
    public void draw(OverlayCanvas canvas) {
        for (int i = 0; i < xs.length; i++) {
            double a = Math.toRadians(angleDeg[i]);
            double dx = TICK_PX * Math.cos(a), dy = TICK_PX * Math.sin(a);
            double cx = xs[i] + 0.5, cy = ys[i] + 0.5;
            // hue by orientation (mod 180°), so parallel edges share a colour
            int rgb = java.awt.Color.HSBtoRGB(angleDeg[i] / 180f, 0.85f, 1f) & 0xFFFFFF;
            canvas.line(cx - dx, cy - dy, cx + dx, cy + dy, rgb);
        }
    }

    /** Appends one CSV row per pixel (angle with two decimals). */
    public static void appendRows(OrientationField f, StringBuilder out) {
        for (int i = 0; i < f.xs.length; i++) {
            out.append(f.eventUs[i]).append(',').append(f.xs[i]).append(',').append(f.ys[i]).append(',');
            long centi = Math.round(f.angleDeg[i] * 100.0);
            if (centi >= 18000) centi -= 18000;
            out.append(centi / 100).append('.');
            long frac = centi % 100;
            if (frac < 10) out.append('0');
            out.append(frac).append('\n');
        }
    }
}
