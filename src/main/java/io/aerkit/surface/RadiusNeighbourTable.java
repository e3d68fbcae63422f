package io.aerkit.surface;

import java.util.Arrays;

/**
 * For every cell of a rectangle, the indices of the points of a small set that lie within a radius
 * of the cell (of any point of it): a cell table in compressed rows, built in O(points × cells per
 * disc), so that a query lists the few candidates near a position without scanning the set. The
 * soft assignments of EM-ICP weigh every template point within a kernel's reach, not only the
 * nearest, which {@link NearestPointMap} gives; this table is its counterpart for radius queries.
 * Rebuilt in place (arrays reused) when the points move. Not thread-safe.
 */
public final class RadiusNeighbourTable {
    private final double x0;
    private final double y0;
    private final int w;
    private final int h;
    private final double scale;
    private final double reach;
    private final int[] start;
    private int[] indices = new int[256];

    /**
     * A table over {@code [x0, x0 + widthPx) × [y0, y0 + heightPx)} in cells of 1/{@code scale} px,
     * listing for each cell the points within {@code radiusPx} of any position in the cell.
     */
    public RadiusNeighbourTable(double x0, double y0, double widthPx, double heightPx, int scale, double radiusPx) {
        if (!(widthPx > 0) || !(heightPx > 0) || scale <= 0 || !(radiusPx > 0)) {
            throw new IllegalArgumentException("table " + widthPx + "x" + heightPx + " px at scale " + scale + ", radius " + radiusPx);
        }
        this.x0 = x0;
        this.y0 = y0;
        this.scale = scale;
        this.w = (int) Math.ceil(widthPx * scale);
        this.h = (int) Math.ceil(heightPx * scale);
        this.reach = radiusPx + Math.sqrt(0.5) / scale; // the radius plus half a cell's diagonal
        this.start = new int[w * h + 1];
    }

    /** Lists the first {@code n} points (xs, ys) in the cells within reach of each. */
    public void build(double[] xs, double[] ys, int n) {
        Arrays.fill(start, 0);
        for (int pass = 0; pass < 2; pass++) {
            for (int i = 0; i < n; i++) {
                double cx = (xs[i] - x0) * scale - 0.5; // cell coordinates: the cell at index c is centred on c
                double cy = (ys[i] - y0) * scale - 0.5;
                double r = reach * scale;
                int ax = Math.max(0, (int) Math.ceil(cx - r));
                int bx = Math.min(w - 1, (int) Math.floor(cx + r));
                int ay = Math.max(0, (int) Math.ceil(cy - r));
                int by = Math.min(h - 1, (int) Math.floor(cy + r));
                double r2 = r * r;
                for (int y = ay; y <= by; y++) {
                    double dy = y - cy;
                    for (int x = ax; x <= bx; x++) {
                        double dx = x - cx;
                        if (dx * dx + dy * dy > r2) continue;
                        int c = y * w + x;
                        if (pass == 0) start[c + 1]++;
                        else indices[start[c]++] = i;
                    }
                }
            }
            if (pass == 0) {
                for (int c = 0; c < w * h; c++) start[c + 1] += start[c];
                if (indices.length < start[w * h]) indices = new int[Math.max(start[w * h], 2 * indices.length)];
            } else {
                // the fill pass advanced each start to the next cell's; shift back
                for (int c = w * h; c > 0; c--) start[c] = start[c - 1];
                start[0] = 0;
            }
        }
    }

    /** The cell holding (x, y), or −1 outside the table. */
    public int cell(double x, double y) {
        double fx = (x - x0) * scale;
        double fy = (y - y0) * scale;
        if (!(fx >= 0) || !(fy >= 0)) return -1;
        int cx = (int) fx;
        int cy = (int) fy;
        if (cx >= w || cy >= h) return -1;
        return cy * w + cx;
    }

    /** Candidates of cell {@code c} are {@code indices()[first(c) .. first(c + 1))}. */
    public int first(int c) { return start[c]; }

    public int[] indices() { return indices; }
}
