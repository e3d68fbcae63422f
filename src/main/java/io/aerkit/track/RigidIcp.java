package io.aerkit.track;

import io.aerkit.surface.NearestPointMap;

/**
 * Registration of a set of data points (event positions in the image) to a {@link PointModel} by
 * ICP over Euclidean motions of the image plane (rotation + translation): each data point is taken
 * into the model's frame by the inverse of the current pose and matched to its nearest model point
 * (a {@link NearestPointMap} look-up); pairs farther apart than the gate are outliers; the pose is
 * re-estimated by Gauss-Newton on the distances of the data points to the model points' tangent
 * lines (point-to-line, with an optional weight on the distance along the line), damped so that a
 * direction no pair constrains (along a lone straight edge) stays put; until it moves by less than
 * the tolerance. Point-to-line rather than the paper's point-to-point: events and edge points lie
 * on pixel grids, and point-to-point matching locks the pose to grid configurations, which shows as
 * jitter of a few tenths of a pixel and degree. Reused by every tracker that registers events to a
 * point model.
 *
 * <p>A pose (θ, x, y) places the model: model point m appears at {@code R(θ)·(m − ref) + (x, y)},
 * so (x, y) is where the model's reference point is and θ its rotation since the frame it came
 * from. Not thread-safe; allocation-free.
 */
public final class RigidIcp {
    private double theta;
    private double x;
    private double y;
    private int inliers;
    private double meanErrorPx;
    private int iterations;

    /**
     * Registers the first {@code n} points (dx, dy) to {@code model}, from the pose (θ0, x0, y0).
     *
     * @param gatePx           pairs farther apart are outliers
     * @param tangentialWeight weight of the distance along the model's edge (0: point-to-line)
     * @param maxIterations    at most this many re-estimations
     * @param tolPx            stops when no model point moves by more than this
     * @param minInliers       fewer inliers than this: no estimate (returns false)
     * @return true when the pose was estimated; then {@link #theta()}, {@link #x()}, {@link #y()}
     */
    public boolean register(float[] dx, float[] dy, int n, PointModel model, double theta0, double x0, double y0,
                            double gatePx, double tangentialWeight, int maxIterations, double tolPx, int minInliers) {
        NearestPointMap map = model.map();
        double[] mxs = model.xs();
        double[] mys = model.ys();
        double[] nxs = model.nxs();
        double[] nys = model.nys();
        double rx = model.refX();
        double ry = model.refY();
        double radius = Math.max(1, model.radius());
        double gate2 = gatePx * gatePx;
        double wt2 = tangentialWeight * tangentialWeight;
        double th = theta0;
        double tx = x0;
        double ty = y0;
        boolean any = false;
        inliers = 0;
        meanErrorPx = 0;
        iterations = 0;
        for (int it = 0; it < maxIterations; it++) {
            double c = Math.cos(th);
            double s = Math.sin(th);
            double h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0, g0 = 0, g1 = 0, g2 = 0;
            double err = 0;
            int m = 0;
            for (int i = 0; i < n; i++) {
                double px = dx[i];
                double py = dy[i];
                double ux = px - tx;
                double uy = py - ty;
                // into the model frame: R(-θ)·(p - t) + ref
                double qx = c * ux + s * uy + rx;
                double qy = -s * ux + c * uy + ry;
                int j = map.nearest(qx, qy);
                if (j < 0) continue;
                double ex = mxs[j] - qx;
                double ey = mys[j] - qy;
                double d2 = ex * ex + ey * ey;
                if (d2 > gate2) continue;
                // predicted image point of the model point, relative to t, and the rotated normal
                double ax = mxs[j] - rx;
                double ay = mys[j] - ry;
                double vx = c * ax - s * ay;
                double vy = s * ax + c * ay;
                double nx = c * nxs[j] - s * nys[j];
                double ny = s * nxs[j] + c * nys[j];
                double rxp = tx + vx - px;
                double ryp = ty + vy - py;
                if (nx == 0 && ny == 0) { // no normal: point-to-point, both axes
                    h00 += vx * vx + vy * vy; h01 += -vy; h02 += vx; h11 += 1; h22 += 1;
                    g0 += -vy * rxp + vx * ryp; g1 += rxp; g2 += ryp;
                } else {
                    double e = nx * rxp + ny * ryp;
                    double a0 = -nx * vy + ny * vx;
                    h00 += a0 * a0; h01 += a0 * nx; h02 += a0 * ny; h11 += nx * nx; h12 += nx * ny; h22 += ny * ny;
                    g0 += a0 * e; g1 += nx * e; g2 += ny * e;
                    if (wt2 > 0) {
                        double tnx = -ny;
                        double tny = nx;
                        double et = tnx * rxp + tny * ryp;
                        double b0 = -tnx * vy + tny * vx;
                        h00 += wt2 * b0 * b0; h01 += wt2 * b0 * tnx; h02 += wt2 * b0 * tny;
                        h11 += wt2 * tnx * tnx; h12 += wt2 * tnx * tny; h22 += wt2 * tny * tny;
                        g0 += wt2 * b0 * et; g1 += wt2 * tnx * et; g2 += wt2 * tny * et;
                    }
                }
                err += d2;
                m++;
            }
            if (m < minInliers) break;
            // damping: a small multiple of the mean curvature, the rotation scaled by the model's radius
            double lambda = 1e-3 * (h11 + h22) / 2 + 1e-9;
            h00 += lambda * radius * radius;
            h11 += lambda;
            h22 += lambda;
            // solve H·δ = -g (symmetric 3x3, Cramer)
            double c00 = h11 * h22 - h12 * h12;
            double c01 = h02 * h12 - h01 * h22;
            double c02 = h01 * h12 - h02 * h11;
            double det = h00 * c00 + h01 * c01 + h02 * c02;
            if (!(Math.abs(det) > 1e-300)) break;
            double c11 = h00 * h22 - h02 * h02;
            double c12 = h01 * h02 - h00 * h12;
            double c22 = h00 * h11 - h01 * h01;
            double d0 = -(c00 * g0 + c01 * g1 + c02 * g2) / det;
            double d1 = -(c01 * g0 + c11 * g1 + c12 * g2) / det;
            double d2 = -(c02 * g0 + c12 * g1 + c22 * g2) / det;
            th += d0;
            tx += d1;
            ty += d2;
            any = true;
            inliers = m;
            meanErrorPx = Math.sqrt(err / m);
            iterations = it + 1;
            if (Math.sqrt(d1 * d1 + d2 * d2) + Math.abs(d0) * radius < tolPx) break;
        }
        if (!any) return false;
        theta = th;
        x = tx;
        y = ty;
        return true;
    }

    public double theta() { return theta; }
    public double x() { return x; }
    public double y() { return y; }
    /** Pairs within the gate at the last estimate. */
    public int inliers() { return inliers; }
    /** Root mean square distance of those pairs to their model points before the last estimate, px. */
    public double meanErrorPx() { return meanErrorPx; }
    public int iterations() { return iterations; }
}
