package io.aerkit.sim;

import java.util.SplittableRandom;

/**
 * A random texture of small polygons (triangles, rotated rectangles, pentagons) with random
 * intensity offsets, one per cell of a jittered grid. Each polygon stays inside the disk of radius
 * 0.45·cell around its cell's centre, so no two overlap and the signed sum drawn by
 * {@link CoverageRaster} is the exact pixel average of the piecewise-constant texture: corners and
 * straight edges everywhere, as trackers need. Drawn moved rigidly, optionally wrapped on a torus.
 */
final class Texture {
    private final int count;
    private final int[] start;
    private final double[] px;
    private final double[] py;
    private final double[] cxs;
    private final double[] cys;
    private final double[] weight;
    private final double radius;
    private final double[] wx = new double[8];
    private final double[] wy = new double[8];

    /**
     * Polygons over the model-frame rectangle [x0, x0 + cols·cell) × [y0, y0 + rows·cell), each
     * with an intensity offset uniform in [−amplitude, amplitude].
     */
    Texture(double x0, double y0, int cols, int rows, double cell, double amplitude, SplittableRandom rng) {
        count = cols * rows;
        start = new int[count + 1];
        px = new double[count * 5];
        py = new double[count * 5];
        cxs = new double[count];
        cys = new double[count];
        weight = new double[count];
        radius = 0.45 * cell;
        int v = 0;
        for (int k = 0; k < count; k++) {
            int r = k / cols;
            int c = k % cols;
            double r0 = radius * (0.55 + 0.45 * rng.nextDouble());
            double jitter = radius - r0;
            double ccx = x0 + (c + 0.5) * cell + (rng.nextDouble() * 2 - 1) * jitter * Math.sqrt(0.5);
            double ccy = y0 + (r + 0.5) * cell + (rng.nextDouble() * 2 - 1) * jitter * Math.sqrt(0.5);
            cxs[k] = ccx;
            cys[k] = ccy;
            weight[k] = (rng.nextDouble() * 2 - 1) * amplitude;
            start[k] = v;
            int kind = rng.nextInt(3);
            double a0 = rng.nextDouble() * 2 * Math.PI;
            if (kind == 1) {
                // a rotated rectangle of random aspect inscribed in the disk
                double h = Math.atan(0.3 + 0.7 * rng.nextDouble());
                double[] angles = {h, Math.PI - h, Math.PI + h, -h};
                for (double a : angles) { px[v] = ccx + r0 * Math.cos(a0 + a); py[v] = ccy + r0 * Math.sin(a0 + a); v++; }
            } else {
                int sides = kind == 0 ? 3 : 5;
                for (int s = 0; s < sides; s++) {
                    double a = a0 + 2 * Math.PI * (s + 0.3 * (rng.nextDouble() - 0.5)) / sides;
                    px[v] = ccx + r0 * Math.cos(a);
                    py[v] = ccy + r0 * Math.sin(a);
                    v++;
                }
            }
        }
        start[count] = v;
    }

    /**
     * Draws every polygon moved by {@code m} (model point q → R·q + t). With {@code periodX/Y > 0}
     * polygon centres are wrapped into [−margin, period − margin) so a translating texture repeats.
     */
    void draw(CoverageRaster raster, RigidMotion m, double periodX, double periodY, double margin, double scale) {
        double c = Math.cos(m.angleRad());
        double s = Math.sin(m.angleRad());
        int w = raster.width();
        int h = raster.height();
        for (int k = 0; k < count; k++) {
            double ccx = c * cxs[k] - s * cys[k] + m.txPx();
            double ccy = s * cxs[k] + c * cys[k] + m.tyPx();
            double shiftX = periodX > 0 ? wrap(ccx + margin, periodX) - margin - ccx : 0;
            double shiftY = periodY > 0 ? wrap(ccy + margin, periodY) - margin - ccy : 0;
            double x = ccx + shiftX;
            double y = ccy + shiftY;
            if (x + radius < -0.5 || y + radius < -0.5 || x - radius > w - 0.5 || y - radius > h - 0.5) continue;
            int n = 0;
            for (int v = start[k]; v < start[k + 1]; v++, n++) {
                wx[n] = c * px[v] - s * py[v] + m.txPx() + shiftX;
                wy[n] = s * px[v] + c * py[v] + m.tyPx() + shiftY;
            }
            raster.fillPolygon(wx, wy, n, weight[k] * scale);
        }
    }

    private static double wrap(double v, double p) {
        double r = v % p;
        return r < 0 ? r + p : r;
    }
}
