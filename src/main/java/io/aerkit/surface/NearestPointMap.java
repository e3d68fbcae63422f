package io.aerkit.surface;

/**
 * The nearest of a set of integer points for every cell of a rectangle: an exact Euclidean distance
 * transform with the index of the nearest point (Felzenszwalb and Huttenlocher's lower envelope of
 * parabolas, one pass down the columns and one along the rows, O(cells)), so that a look-up never
 * scans the point set. Shared by the trackers that match events to a model (ICP, EM-ICP) and by
 * anything else that needs nearest-point queries over a small window.
 *
 * <p>Written here rather than taken from OpenCV: {@code distanceTransformWithLabels} labels
 * connected components or pixels, not indices into our point list, and would need a Mat round trip
 * per feature; the transform itself is forty lines.
 */
public final class NearestPointMap {
    private static final int NONE = -1;
    private final int x0;
    private final int y0;
    private final int w;
    private final int h;
    private final int scale;
    private double[] px;
    private double[] py;
    private final int[] nearest;
    // scratch of the transform, kept for rebuild
    private final int[] seed;
    private final int[] colSeed;
    private final int[] colDist;
    private final int[] v;
    private final double[] z;

    /**
     * The map over cells {@code [x0, x0+w) × [y0, y0+h)} of the first {@code n} points (xs, ys),
     * each seeded at its nearest cell (a later point in the same cell replaces an earlier one);
     * points outside the rectangle are ignored. Needs at least one point inside.
     */
    public NearestPointMap(int x0, int y0, int w, int h, double[] xs, double[] ys, int n) {
        this(x0, y0, w, h, 1, xs, ys, n);
    }

    /**
     * The map over {@code [x0, x0+w) × [y0, y0+h)} px in cells of 1/{@code scale} px (so
     * {@code w·scale × h·scale} cells, the cell at index (i, j) centred on
     * (x0 + i/scale, y0 + j/scale)), for {@link #nearestFast}, whose single look-up is then as fine.
     */
    public NearestPointMap(int x0, int y0, int w, int h, int scale, double[] xs, double[] ys, int n) {
        if (w <= 0 || h <= 0 || scale <= 0) throw new IllegalArgumentException("map size " + w + "x" + h + " at scale " + scale);
        this.x0 = x0 * scale;
        this.y0 = y0 * scale;
        this.scale = scale;
        w *= scale;
        h *= scale;
        this.w = w;
        this.h = h;
        px = new double[n];
        py = new double[n];
        seed = new int[w * h];
        nearest = new int[w * h];
        colSeed = new int[w * h];
        colDist = new int[w * h];
        v = new int[w];
        z = new double[w + 1];
        rebuild(xs, ys, n);
    }

    /**
     * The same map (rectangle and scale) over a new point set, in place: no allocation unless the
     * set is larger than any before. The result equals a new map of those points
     * ({@code NearestPointMapTest}). Needs at least one point inside; on that error the map is
     * left as before.
     */
    public void rebuild(double[] xs, double[] ys, int n) {
        java.util.Arrays.fill(seed, NONE);
        int inside = 0;
        for (int i = 0; i < n; i++) {
            int cx = (int) Math.round(xs[i] * scale) - this.x0;
            int cy = (int) Math.round(ys[i] * scale) - this.y0;
            if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
            if (seed[cy * w + cx] == NONE) inside++;
            seed[cy * w + cx] = i;
        }
        if (inside == 0) throw new IllegalArgumentException("no point inside the map");
        if (px.length < n) {
            px = new double[n];
            py = new double[n];
        }
        System.arraycopy(xs, 0, px, 0, n);
        System.arraycopy(ys, 0, py, 0, n);
        // pass 1: along each column, the nearest seed row (distance in rows, 'big' when none)
        int big = w + h + 1;
        for (int x = 0; x < w; x++) {
            int last = NONE;
            int lastY = -big;
            for (int y = 0; y < h; y++) {
                int s = seed[y * w + x];
                if (s != NONE) { last = s; lastY = y; }
                colSeed[y * w + x] = last;
                colDist[y * w + x] = last == NONE ? big : y - lastY;
            }
            last = NONE;
            lastY = 2 * big;
            for (int y = h - 1; y >= 0; y--) {
                int s = seed[y * w + x];
                if (s != NONE) { last = s; lastY = y; }
                if (last != NONE && lastY - y < colDist[y * w + x]) {
                    colDist[y * w + x] = lastY - y;
                    colSeed[y * w + x] = last;
                }
            }
        }
        // pass 2: along each row, the lower envelope of the parabolas (x - q)^2 + colDist(q)^2
        for (int y = 0; y < h; y++) {
            int row = y * w;
            int k = 0;
            v[0] = 0;
            z[0] = Double.NEGATIVE_INFINITY;
            z[1] = Double.POSITIVE_INFINITY;
            for (int q = 1; q < w; q++) {
                double fq = sq(colDist[row + q]) + (double) q * q;
                double s = (fq - sq(colDist[row + v[k]]) - (double) v[k] * v[k]) / (2.0 * (q - v[k]));
                while (s <= z[k]) { // z[0] is -inf: stops at k = 0
                    k--;
                    s = (fq - sq(colDist[row + v[k]]) - (double) v[k] * v[k]) / (2.0 * (q - v[k]));
                }
                k++;
                v[k] = q;
                z[k] = s;
                z[k + 1] = Double.POSITIVE_INFINITY;
            }
            k = 0;
            for (int x = 0; x < w; x++) {
                while (z[k + 1] < x) k++;
                nearest[row + x] = colSeed[row + v[k]];
            }
        }
    }

    private static double sq(int d) { return (double) d * d; }

    /** floor for coordinates well inside the int range, without Math.floor's call where it is not an intrinsic. */
    private static int floor(double v) {
        int i = (int) v;
        return v < i ? i - 1 : i;
    }

    /** Index of the point nearest to cell (x, y) (in cells: px × scale), or −1 outside the map. */
    public int nearestToCell(int x, int y) {
        int cx = x - x0;
        int cy = y - y0;
        if (cx < 0 || cy < 0 || cx >= w || cy >= h) return NONE;
        return nearest[cy * w + cx];
    }

    /**
     * Index of the point nearest to (x, y) (sub-pixel), taken among the nearest points of the four
     * cells around it, or −1 when none of them is in the map. Exact for integer points and queries;
     * otherwise it can miss the true nearest point only where two points are almost equally near.
     */
    public int nearest(double x, double y) {
        int fx = floor(x * scale);
        int fy = floor(y * scale);
        int best = NONE;
        double bestD = Double.POSITIVE_INFINITY;
        for (int dy = 0; dy <= 1; dy++) {
            for (int dx = 0; dx <= 1; dx++) {
                int i = nearestToCell(fx + dx, fy + dy);
                if (i == NONE || i == best) continue;
                double ex = px[i] - x;
                double ey = py[i] - y;
                double d = ex * ex + ey * ey;
                if (d < bestD) { bestD = d; best = i; }
            }
        }
        return best;
    }

    /**
     * Index of the point nearest to the centre of the cell holding (x, y) (one table read), or −1
     * outside the map: off the exact nearest point by at most half a cell's diagonal in distance.
     */
    public int nearestFast(double x, double y) {
        int cx = floor(x * scale + 0.5) - x0;
        int cy = floor(y * scale + 0.5) - y0;
        if (cx < 0 || cy < 0 || cx >= w || cy >= h) return NONE;
        return nearest[cy * w + cx];
    }

    public double pointX(int i) { return px[i]; }
    public double pointY(int i) { return py[i]; }
}
