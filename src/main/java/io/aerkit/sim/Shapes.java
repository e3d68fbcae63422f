package io.aerkit.sim;

/** Small geometry helpers for scenes: rectangles and regular polygons transformed rigidly. */
final class Shapes {
    private Shapes() { }

    /**
     * Writes the corners of the rectangle [−hw, hw] × [−hh, hh] (model frame), moved by {@code m},
     * into xs/ys (4 vertices, in the order (−,−), (+,−), (+,+), (−,+)).
     */
    static void rect(RigidMotion m, double cxModel, double cyModel, double hw, double hh, double[] xs, double[] ys) {
        double c = Math.cos(m.angleRad());
        double s = Math.sin(m.angleRad());
        double[] ux = {-hw, hw, hw, -hw};
        double[] uy = {-hh, -hh, hh, hh};
        for (int k = 0; k < 4; k++) {
            double mx = cxModel + ux[k];
            double my = cyModel + uy[k];
            xs[k] = c * mx - s * my + m.txPx();
            ys[k] = s * mx + c * my + m.tyPx();
        }
    }

    /** A regular n-gon of radius r around (cx, cy) approximating a disk. */
    static void disk(double cx, double cy, double r, int n, double[] xs, double[] ys) {
        for (int k = 0; k < n; k++) {
            double a = 2 * Math.PI * k / n;
            xs[k] = cx + r * Math.cos(a);
            ys[k] = cy + r * Math.sin(a);
        }
    }

    /**
     * The radius of a regular n-gon whose area equals that of the disk of radius r, so that the
     * static disk has the intended mean intensity.
     */
    static double equalAreaRadius(double r, int n) {
        return r * Math.sqrt(2 * Math.PI / (n * Math.sin(2 * Math.PI / n)));
    }
}
