package io.aerkit.lines;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * The support regions at one event time as moment ellipses (from {@code support-regions}): id,
 * centroid (sensor pixels, pixel centres at +0.5), orientation of the major axis (degrees in
 * [0, 180), image coordinates), length √(12·λmax) and width √(12·λmin) in px (a uniform bar of
 * length L and width W has exactly those), and the number of pixels. Rows of {@code regions.csv}:
 * {@code t_us,id,cx,cy,angle_deg,length_px,width_px,support}. Draws each region as its ellipse,
 * coloured by id. Immutable once published.
 */
public final class RegionSnapshot implements Result {
    /** The result kind: file regions.csv, one row per region per snapshot. */
    public static final ResultKind<RegionSnapshot> KIND = new ResultKind<>("regions", "regions.csv",
            "t_us,id,cx,cy,angle_deg,length_px,width_px,support", RegionSnapshot.class, RegionSnapshot::appendRows);

    private static final int SIDES = 24;

    private final long timeUs;
    private final long[] ids;
    /** Per region: cx, cy, angle_deg, length_px, width_px. */
    private final double[] geom;
    private final int[] support;

    /** Takes ownership of the arrays. */
    RegionSnapshot(long timeUs, long[] ids, double[] geom, int[] support) {
        this.timeUs = timeUs;
        this.ids = ids;
        this.geom = geom;
        this.support = support;
    }

    @Override public long timeUs() { return timeUs; }
    public int size() { return ids.length; }
    public long id(int i) { return ids[i]; }
    public double cx(int i) { return geom[5 * i]; }
    public double cy(int i) { return geom[5 * i + 1]; }
    public double angleDeg(int i) { return geom[5 * i + 2]; }
    public double lengthPx(int i) { return geom[5 * i + 3]; }
    public double widthPx(int i) { return geom[5 * i + 4]; }
    public int support(int i) { return support[i]; }

    @Override
    public void draw(OverlayCanvas canvas) {
        double[] px = new double[SIDES], py = new double[SIDES];
        for (int i = 0; i < ids.length; i++) {
            double a = Math.toRadians(angleDeg(i)), ca = Math.cos(a), sa = Math.sin(a);
            double ra = 0.5 * lengthPx(i), rb = Math.max(0.5, 0.5 * widthPx(i));
            for (int k = 0; k < SIDES; k++) {
                double u = 2 * Math.PI * k / SIDES, du = ra * Math.cos(u), dv = rb * Math.sin(u);
                px[k] = cx(i) + du * ca - dv * sa;
                py[k] = cy(i) + du * sa + dv * ca;
            }
            canvas.polygon(px, py, OverlayCanvas.colorForId(ids[i]));
        }
    }

    /** Appends one CSV row per region (three decimals). */
    public static void appendRows(RegionSnapshot s, StringBuilder out) {
        for (int i = 0; i < s.ids.length; i++) {
            out.append(s.timeUs).append(',').append(s.ids[i]);
            for (int k = 0; k < 5; k++) {
                out.append(',');
                SegmentSnapshot.appendFixed3(s.geom[5 * i + k], out);
            }
            out.append(',').append(s.support[i]).append('\n');
        }
    }
}
