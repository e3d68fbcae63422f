package io.aerkit.lines;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

import java.util.Arrays;

/**
 * All current line segments at one event time: id, endpoints in sensor pixels (sub-pixel; pixel
 * centres at +0.5), number of support pixels and birth time. Written as rows of
 * {@code segments.csv}: {@code t_us,id,x1,y1,x2,y2,support}. Immutable once published.
 */
public final class SegmentSnapshot implements Result {
    /** The result kind: file segments.csv, one row per segment per snapshot. */
    public static final ResultKind<SegmentSnapshot> KIND = new ResultKind<>("segments", "segments.csv",
            "t_us,id,x1,y1,x2,y2,support", SegmentSnapshot.class, SegmentSnapshot::appendRows);

    private final long timeUs;
    private final int count;
    private final long[] ids;
    private final double[] coords;
    private final int[] support;
    private final long[] birthUs;

    /** Copies the first {@code count} segments (coords holds x1, y1, x2, y2 per segment). */
    public SegmentSnapshot(long timeUs, int count, long[] ids, double[] coords, int[] support, long[] birthUs) {
        this.timeUs = timeUs;
        this.count = count;
        this.ids = Arrays.copyOf(ids, count);
        this.coords = Arrays.copyOf(coords, 4 * count);
        this.support = Arrays.copyOf(support, count);
        this.birthUs = Arrays.copyOf(birthUs, count);
    }

    /** Takes the arrays as they are ({@code owned}: only to tell this from the copying constructor). */
    private SegmentSnapshot(long timeUs, int count, long[] ids, double[] coords, int[] support, long[] birthUs, boolean owned) {
        this.timeUs = timeUs;
        this.count = count;
        this.ids = ids;
        this.coords = coords;
        this.support = support;
        this.birthUs = birthUs;
    }

    /**
     * As the constructor, but each of the four arrays whose first segments equal {@code prev}'s
     * (to the bit) is shared with prev rather than copied: a snapshot while the segments do not
     * change allocates only itself. Both are immutable, so sharing is safe. prev may be null.
     */
    static SegmentSnapshot sharing(SegmentSnapshot prev, long timeUs, int count, long[] ids, double[] coords, int[] support, long[] birthUs) {
        if (prev == null || prev.count != count) return new SegmentSnapshot(timeUs, count, ids, coords, support, birthUs);
        return new SegmentSnapshot(timeUs, count,
                Arrays.equals(prev.ids, 0, count, ids, 0, count) ? prev.ids : Arrays.copyOf(ids, count),
                Arrays.equals(prev.coords, 0, 4 * count, coords, 0, 4 * count) ? prev.coords : Arrays.copyOf(coords, 4 * count),
                Arrays.equals(prev.support, 0, count, support, 0, count) ? prev.support : Arrays.copyOf(support, count),
                Arrays.equals(prev.birthUs, 0, count, birthUs, 0, count) ? prev.birthUs : Arrays.copyOf(birthUs, count), true);
    }

    /** The same segments at another time (every array shared). */
    SegmentSnapshot at(long tUs) { return new SegmentSnapshot(tUs, count, ids, coords, support, birthUs, true); }

    @Override public long timeUs() { return timeUs; }
    public int size() { return count; }
    public long id(int i) { return ids[i]; }
    public double x1(int i) { return coords[4 * i]; }
    public double y1(int i) { return coords[4 * i + 1]; }
    public double x2(int i) { return coords[4 * i + 2]; }
    public double y2(int i) { return coords[4 * i + 3]; }
    public int support(int i) { return support[i]; }
    public long birthUs(int i) { return birthUs[i]; }
    public double lengthPx(int i) { return Math.hypot(x2(i) - x1(i), y2(i) - y1(i)); }

    @Override
    public void draw(OverlayCanvas canvas) {
        for (int i = 0; i < count; i++) {
            canvas.line(x1(i), y1(i), x2(i), y2(i), OverlayCanvas.colorForId(ids[i]));
        }
    }

    /** Appends one CSV row per segment. */
    public static void appendRows(SegmentSnapshot s, StringBuilder out) {
        for (int i = 0; i < s.count; i++) {
            out.append(s.timeUs).append(',').append(s.ids[i]);
            for (int k = 0; k < 4; k++) {
                out.append(',');
                appendFixed3(s.coords[4 * i + k], out);
            }
            out.append(',').append(s.support[i]).append('\n');
        }
    }

    /** Three decimals, see {@link ResultKind#appendFixed3}. */
    static void appendFixed3(double v, StringBuilder out) { ResultKind.appendFixed3(v, out); }
}
