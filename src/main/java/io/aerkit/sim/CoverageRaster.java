package io.aerkit.sim;

import java.util.Arrays;

/**
 * Exact area-coverage rasteriser: adds {@code weight × (area of polygon ∩ pixel square)} to every
 * pixel of an image, for any number of polygons, in time proportional to the polygons' perimeter
 * plus their bounding boxes.
 *
 * <p>Coordinates are continuous pixel coordinates with pixel centres at integers: pixel (x, y)
 * covers the square [x−½, x+½] × [y−½, y+½]. Polygons are closed (last vertex joins the first),
 * of either orientation, and must be simple; several disjoint or nested polygons may be drawn
 * with weights of either sign, and since coverage is linear in area the result is the exact
 * pixel average of the piecewise-constant image Σ weight·indicator(polygon). That is why scenes
 * express nesting (a black bar inside a white disk) as signed sums instead of painting.
 *
 * <p>Method (derived here, not taken from a library, since no Java library gives exact coverage):
 * within one pixel row an edge piece of signed height d whose x runs linearly from xa to xb
 * covers, in cell i, d·(H(i+1) − H(i)) of "area to the right", where H(u) = E[max(0, u − X)] for
 * X uniform on [xa, xb]. The coverage of a row is the running sum along x of the second
 * differences H(i+1) − 2H(i) + H(i−1), which are non-zero only in the cells the piece touches. So
 * each piece writes a few cells of an accumulation buffer, and one running sum per row resolves
 * all polygons at once.
 *
 * <p>Not thread-safe; reuse one instance (it allocates only at construction).
 */
public final class CoverageRaster {
    private final int width;
    private final int height;
    private final double[] acc;
    private int minRow;
    private int maxRow;
    private int minCol;

    /** A raster for an image of {@code width × height} pixels. */
    public CoverageRaster(int width, int height) {
        this.width = width;
        this.height = height;
        // one spare column: pieces ending at the right border write their last difference there
        this.acc = new double[(width + 2) * height];
        minRow = height;
        maxRow = -1;
        minCol = width;
    }

    public int width() { return width; }
    public int height() { return height; }

    /**
     * Adds {@code weight} × coverage of the polygon with vertices {@code (xs[k], ys[k])},
     * {@code k < n}.
     */
    public void fillPolygon(double[] xs, double[] ys, int n, double weight) {
        if (n < 3 || weight == 0) return;
        // the accumulation is signed by orientation: make counter-clockwise (in y-down terms) positive
        double area2 = 0;
        for (int k = 0; k < n; k++) {
            int j = k + 1 == n ? 0 : k + 1;
            area2 += xs[k] * ys[j] - xs[j] * ys[k];
        }
        if (area2 > 0) weight = -weight;
        for (int k = 0; k < n; k++) {
            int j = k + 1 == n ? 0 : k + 1;
            // shift by ½ so that pixel x covers [x, x+1) in the edge arithmetic
            edge(xs[k] + 0.5, ys[k] + 0.5, xs[j] + 0.5, ys[j] + 0.5, weight);
        }
    }

    /** Adds {@code weight} × coverage of an axis-aligned rectangle [x0, x1] × [y0, y1]. */
    public void fillRect(double x0, double y0, double x1, double y1, double weight) {
        double[] xs = rectX;
        double[] ys = rectY;
        xs[0] = x0; ys[0] = y0; xs[1] = x1; ys[1] = y0; xs[2] = x1; ys[2] = y1; xs[3] = x0; ys[3] = y1;
        fillPolygon(xs, ys, 4, weight);
    }

    private final double[] rectX = new double[4];
    private final double[] rectY = new double[4];

    private void edge(double x0, double y0, double x1, double y1, double w) {
        if (y0 == y1) return;
        double dir = w;
        if (y0 > y1) {
            double t = x0; x0 = x1; x1 = t;
            t = y0; y0 = y1; y1 = t;
            dir = -w;
        }
        double top = Math.max(y0, 0);
        double bottom = Math.min(y1, height);
        if (top >= bottom) return;
        double dxdy = (x1 - x0) / (y1 - y0);
        int r0 = (int) Math.floor(top);
        int r1 = Math.min(height - 1, (int) Math.ceil(bottom) - 1);
        if (r0 < minRow) minRow = r0;
        if (r1 > maxRow) maxRow = r1;
        for (int r = r0; r <= r1; r++) {
            double ya = Math.max(top, r);
            double yb = Math.min(bottom, r + 1);
            if (yb <= ya) continue;
            double xa = x0 + (ya - y0) * dxdy;
            double xb = x0 + (yb - y0) * dxdy;
            piece(r, Math.min(xa, xb), Math.max(xa, xb), (yb - ya) * dir);
        }
    }

    /** One edge piece in row r: x spans [lo, hi], signed height d. */
    private void piece(int r, double lo, double hi, double d) {
        int base = r * (width + 2);
        if (lo >= width) return;
        int i0 = (int) Math.floor(lo);
        int i1 = (int) Math.ceil(hi);
        if (i1 <= i0 + 1 && i0 >= 0) {
            // the piece stays in one cell (the common case): the second differences reduce to
            // d·(1 − m) in that cell and d·m in the next, m = mean x of the piece within the cell
            double m = 0.5 * (lo + hi) - i0;
            acc[base + i0] += d * (1 - m);
            if (i0 + 1 < width) acc[base + i0 + 1] += d * m;
            if (i0 < minCol) minCol = i0;
            return;
        }
        if (i1 == i0) i1 = i0 + 1;
        double inv2Span = 0.5 / (hi - lo);
        double hPrev = ramp(i0 - 1, lo, hi, inv2Span);
        double hCur = ramp(i0, lo, hi, inv2Span);
        for (int i = i0; i <= i1; i++) {
            double hNext = ramp(i + 1, lo, hi, inv2Span);
            double v = d * (hNext - 2 * hCur + hPrev);
            if (i >= width) {
                break;
            } else if (i < 0) {
                // everything left of the image sums into column 0
                acc[base] += v;
            } else {
                acc[base + i] += v;
                if (i < minCol) minCol = i;
            }
            hPrev = hCur;
            hCur = hNext;
        }
        if (i0 < 0 && minCol > 0) minCol = 0;
    }

    /** H(u) = E[max(0, u − X)], X uniform on [lo, hi]; {@code inv2Span} = 1 / (2(hi − lo)). */
    private static double ramp(double u, double lo, double hi, double inv2Span) {
        if (u <= lo) return 0;
        if (u >= hi) return u - 0.5 * (lo + hi);
        double a = u - lo;
        return a * a * inv2Span;
    }

    /**
     * Adds the accumulated coverage to {@code image} (row-major, {@code width × height}) and
     * clears the accumulator for the next drawing.
     */
    public void addTo(float[] image) {
        int stride = width + 2;
        for (int r = minRow; r <= maxRow; r++) {
            int base = r * stride;
            int out = r * width;
            double sum = 0;
            for (int i = minCol; i < width; i++) {
                sum += acc[base + i];
                acc[base + i] = 0;
                image[out + i] += (float) sum;
            }
            acc[base + width] = 0;
            acc[base + width + 1] = 0;
        }
        minRow = height;
        maxRow = -1;
        minCol = width;
    }

    /** Discards what was drawn since the last {@link #addTo}. */
    public void clear() {
        Arrays.fill(acc, 0);
        minRow = height;
        maxRow = -1;
        minCol = width;
    }
}
