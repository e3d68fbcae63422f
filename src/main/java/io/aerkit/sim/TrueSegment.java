package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;

/**
 * One true edge of a scene at one instant, as a segment in pixel coordinates (pixel centres at
 * integers, x right, y down). {@code id} identifies the physical edge across time (e.g. for the
 * rotating bar 0 and 1 are the long sides, 2 and 3 the ends).
 *
 * @param id stable edge identifier within the scene
 */
public record TrueSegment(int id, double x0, double y0, double x1, double y1) {
    public double length() { return Math.hypot(x1 - x0, y1 - y0); }

    public double midX() { return 0.5 * (x0 + x1); }
    public double midY() { return 0.5 * (y0 + y1); }

    /** Undirected orientation in degrees, in [0, 180). */
    public double orientationDeg() {
        double a = Math.toDegrees(Math.atan2(y1 - y0, x1 - x0));
        a %= 180;
        if (a < 0) a += 180;
        return a >= 180 ? a - 180 : a;
    }

    /** Perpendicular distance of (x, y) to the infinite line through the segment (px). */
    public double distanceToLine(double x, double y) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double len = Math.hypot(dx, dy);
        if (len == 0) return Math.hypot(x - x0, y - y0);
        return Math.abs((x - x0) * dy - (y - y0) * dx) / len;
    }

    /** Distance of (x, y) to the nearest point of the segment (px). */
    public double distanceToSegment(double x, double y) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double l2 = dx * dx + dy * dy;
        double u = l2 == 0 ? 0 : ((x - x0) * dx + (y - y0) * dy) / l2;
        u = Math.max(0, Math.min(1, u));
        return Math.hypot(x - (x0 + u * dx), y - (y0 + u * dy));
    }

    /**
     * The part of the segment inside the sensor's area [−½, width−½] × [−½, height−½], or null when
     * none of it is.
     */
    public TrueSegment clippedTo(SensorGeometry g) {
        double lo = 0;
        double hi = 1;
        double dx = x1 - x0;
        double dy = y1 - y0;
        double[] p = {-dx, dx, -dy, dy};
        double[] q = {x0 + 0.5, g.width() - 0.5 - x0, y0 + 0.5, g.height() - 0.5 - y0};
        for (int k = 0; k < 4; k++) {
            if (p[k] == 0) {
                if (q[k] < 0) return null;
            } else {
                double r = q[k] / p[k];
                if (p[k] < 0) lo = Math.max(lo, r); else hi = Math.min(hi, r);
            }
        }
        if (lo > hi) return null;
        return new TrueSegment(id, x0 + lo * dx, y0 + lo * dy, x0 + hi * dx, y0 + hi * dy);
    }
}
