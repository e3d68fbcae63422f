package io.aerkit.lines;

/**
 * The moment ellipse of a support region's pixels, from its exact spatial moments: centroid
 * (local coordinates), covariance, and the major and minor axes (√(12·λ): the length of a
 * uniform segment with that variance). Shared by the plain fit, the width check's bound and the
 * {@code support-regions} output. Reused: {@link #set} overwrites it; no allocation.
 */
final class MomentEllipse {
    /** Centroid in the region's local coordinates. */
    double mx, my;
    /** Covariance of the pixel positions. */
    double cxx, cxy, cyy;
    /** Half the trace, and the half-distance between the eigenvalues: λ = half ± root. */
    double half, root;

    /** Sets the ellipse of r's pixels (r must have at least one pixel). */
    MomentEllipse set(SupportRegion r) {
        double n = r.m00;
        mx = r.m10 / n;
        my = r.m01 / n;
        cxx = r.m20 / n - mx * mx;
        cxy = r.m11 / n - mx * my;
        cyy = r.m02 / n - my * my;
        half = 0.5 * (cxx + cyy);
        root = Math.sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
        return this;
    }

    /** Orientation of the major axis, radians in (−π/2, π/2]. */
    double angleRad() { return 0.5 * StrictMath.atan2(2 * cxy, cxx - cyy); }

    /** √(12·λmax), px. */
    double lengthPx() { return Math.sqrt(12 * Math.max(0, half + root)); }

    /** √(12·λmin), px. */
    double widthPx() { return Math.sqrt(12 * Math.max(0, half - root)); }
}
