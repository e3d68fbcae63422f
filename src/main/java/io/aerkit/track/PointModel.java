package io.aerkit.track;

import io.aerkit.surface.NearestPointMap;

/**
 * A feature's model point set: edge points of its patch on the frame it was found on (sensor
 * pixels, pixel centres at integers, sub-pixel), each with its unit edge normal, the reference
 * point (the corner) and a {@link NearestPointMap} over the points' bounding box widened by a
 * margin, so that every nearest-neighbour look-up of the registration is a table read. Immutable.
 */
public final class PointModel {
    /** Cells per pixel of the nearest-point map (1: the model points are a pixel apart along their edges). */
    public static final int MAP_SCALE = 1;
    private final double refX;
    private final double refY;
    private final double[] xs;
    private final double[] ys;
    private final double[] nx;
    private final double[] ny;
    private final int margin;
    private final NearestPointMap map;
    private final double radius;

    /**
     * The model of the first {@code n} points with their normals (nx, ny: unit vectors, or 0, 0 when
     * unknown); {@code marginPx} cells around them are mapped (the outlier gate and more).
     */
    public PointModel(double refX, double refY, double[] xs, double[] ys, double[] nx, double[] ny, int n, int marginPx) {
        if (n <= 0) throw new IllegalArgumentException("a model needs points");
        this.refX = refX;
        this.refY = refY;
        this.xs = java.util.Arrays.copyOf(xs, n);
        this.ys = java.util.Arrays.copyOf(ys, n);
        this.nx = java.util.Arrays.copyOf(nx, n);
        this.ny = java.util.Arrays.copyOf(ny, n);
        this.margin = marginPx;
        int minX = Integer.MAX_VALUE;
        int minY = Integer.MAX_VALUE;
        int maxX = Integer.MIN_VALUE;
        int maxY = Integer.MIN_VALUE;
        double r = 0;
        for (int i = 0; i < n; i++) {
            int ix = (int) Math.round(xs[i]);
            int iy = (int) Math.round(ys[i]);
            minX = Math.min(minX, ix);
            maxX = Math.max(maxX, ix);
            minY = Math.min(minY, iy);
            maxY = Math.max(maxY, iy);
            r = Math.max(r, Math.hypot(xs[i] - refX, ys[i] - refY));
        }
        radius = r;
        map = new NearestPointMap(minX - marginPx, minY - marginPx, maxX - minX + 1 + 2 * marginPx, maxY - minY + 1 + 2 * marginPx,
                MAP_SCALE, this.xs, this.ys, n);
    }

    public double refX() { return refX; }
    public double refY() { return refY; }
    public int size() { return xs.length; }
    public double x(int i) { return xs[i]; }
    public double y(int i) { return ys[i]; }
    public double normalX(int i) { return nx[i]; }
    public double normalY(int i) { return ny[i]; }
    public int margin() { return margin; }
    public NearestPointMap map() { return map; }
    /** Largest distance of a model point from the reference point, px. */
    public double radius() { return radius; }

    double[] xs() { return xs; }
    double[] ys() { return ys; }
    double[] nxs() { return nx; }
    double[] nys() { return ny; }
}
