package io.aerkit.sim;

import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The rasteriser against brute-force polygon clipping (Sutherland–Hodgman) pixel by pixel. */
class CoverageRasterTest {
    private static final int W = 24;
    private static final int H = 17;

    @Test
    void randomPolygonsMatchClippedAreas() {
        SplittableRandom r = new SplittableRandom(7);
        CoverageRaster raster = new CoverageRaster(W, H);
        for (int trial = 0; trial < 200; trial++) {
            int n = 3 + r.nextInt(6);
            // star-shaped around a centre that may lie off the image: simple, possibly non-convex
            double cx = -4 + r.nextDouble() * (W + 8);
            double cy = -4 + r.nextDouble() * (H + 8);
            double[] xs = new double[n];
            double[] ys = new double[n];
            double a0 = r.nextDouble() * 6.28;
            for (int k = 0; k < n; k++) {
                double a = a0 + 2 * Math.PI * k / n + (r.nextDouble() - 0.5) * 0.5;
                double rad = 0.3 + r.nextDouble() * 12;
                xs[k] = cx + rad * Math.cos(a);
                ys[k] = cy + rad * Math.sin(a);
            }
            if (r.nextBoolean()) reverse(xs, ys);
            float[] img = new float[W * H];
            raster.fillPolygon(xs, ys, n, 0.7);
            raster.addTo(img);
            for (int y = 0; y < H; y++) {
                for (int x = 0; x < W; x++) {
                    double expect = 0.7 * clippedArea(xs, ys, x - 0.5, y - 0.5, x + 0.5, y + 0.5);
                    assertEquals(expect, img[y * W + x], 2e-5, "trial " + trial + " pixel " + x + "," + y);
                }
            }
        }
    }

    @Test
    void nestedSignedPolygonsGiveExactAverages() {
        CoverageRaster raster = new CoverageRaster(W, H);
        float[] img = new float[W * H];
        java.util.Arrays.fill(img, 0.3f);
        raster.fillRect(2.2, 3.1, 20.7, 14.4, 0.7);
        raster.fillRect(6.25, 5.5, 9.75, 8.125, -0.9);
        raster.addTo(img);
        assertEquals(0.3 + 0.7 * 0.3 * 0.4, img[3 * W + 2], 1e-6);   // pixel (2,3): [1.5,2.5]x[2.5,3.5]
        assertEquals(0.3 + 0.7 - 0.9 * 0.25 * 1.0, img[6 * W + 6], 1e-6);
        assertEquals(1.0, img[10 * W + 15], 1e-6);
        assertEquals(0.3, img[0], 1e-6);
    }

    private static void reverse(double[] xs, double[] ys) {
        for (int i = 0, j = xs.length - 1; i < j; i++, j--) {
            double t = xs[i]; xs[i] = xs[j]; xs[j] = t;
            t = ys[i]; ys[i] = ys[j]; ys[j] = t;
        }
    }

    /** Area of the polygon clipped to an axis-aligned box (Sutherland–Hodgman, then shoelace). */
    static double clippedArea(double[] xs, double[] ys, double x0, double y0, double x1, double y1) {
        double[][] poly = new double[xs.length][];
        for (int i = 0; i < xs.length; i++) poly[i] = new double[]{xs[i], ys[i]};
        poly = clip(poly, 0, x0, true);
        poly = clip(poly, 0, x1, false);
        poly = clip(poly, 1, y0, true);
        poly = clip(poly, 1, y1, false);
        double a = 0;
        for (int i = 0; i < poly.length; i++) {
            double[] p = poly[i];
            double[] q = poly[(i + 1) % poly.length];
            a += p[0] * q[1] - q[0] * p[1];
        }
        return Math.abs(a) / 2;
    }

    private static double[][] clip(double[][] poly, int axis, double v, boolean keepAbove) {
        java.util.List<double[]> out = new java.util.ArrayList<>();
        for (int i = 0; i < poly.length; i++) {
            double[] p = poly[i];
            double[] q = poly[(i + 1) % poly.length];
            boolean pin = keepAbove ? p[axis] >= v : p[axis] <= v;
            boolean qin = keepAbove ? q[axis] >= v : q[axis] <= v;
            if (pin) out.add(p);
            if (pin != qin) {
                double u = (v - p[axis]) / (q[axis] - p[axis]);
                out.add(new double[]{p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1])});
            }
        }
        return out.toArray(new double[0][]);
    }
}
