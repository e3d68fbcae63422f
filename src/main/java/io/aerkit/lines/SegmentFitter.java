package io.aerkit.lines;

/**
 * Fits a line segment to a support region's moments, in one of two ways.
 *
 * <p><b>Plain</b> (the paper): the major axis of the moment ellipse over all member pixels:
 * orientation ½·atan2(2µ11, µ20 − µ02), length √(12·λmax), width √(12·λmin), endpoints at the
 * centroid ± length/2. Because the members span the buffer's whole time window, this is where the
 * edge was on average over that window.
 *
 * <p><b>Compensated</b> (aerkit): in a frame (s along the line, d across it, through the
 * centroid) the members of an edge under rigid motion satisfy, to first order in time,
 * {@code d = a + b·s + c·τ + e·τ·s} (τ: the member's event time; c is the normal velocity, e the
 * angular velocity). The four coefficients are a least-squares fit computed from the region's
 * time-weighted moments alone, and the segment is that line evaluated at the requested time:
 * {@code d = (a + c·τe) + (b + e·τe)·s}. Translation and rotation lags are both removed; the fit is
 * repeated in the frame of its own result so the line's slope in the frame is small. The width
 * is the spread of the residuals around the moving-line model, so a smeared fast edge is one line
 * of small width, while two parallel edges in one region are still wide and get split. With too
 * little spread in time (a static, flickering edge) the time terms are dropped and the fit is the
 * plain least-squares line.
 *
 * <p>Results go into the fitter's fields (no allocation); {@link #residual} evaluates the last
 * fitted model at a member pixel, for the width split.
 */
public final class SegmentFitter {
    /** Endpoints in pixel coordinates (pixel centres at +0.5). */
    public double x1, y1, x2, y2;
    /** Width and length of the fitted segment, px. */
    public double widthPx, lengthPx;

    private final MomentEllipse ellipse = new MomentEllipse();
    private final double[] m0 = new double[6];
    private final double[] c1 = new double[6];
    private final double[] t1 = new double[6];
    private final double[] t2 = new double[6];
    private final double[] c2 = new double[6];
    final double[] a = new double[16];
    final double[] rhs = new double[4];
    final double[] beta = new double[4];
    private final double[] chol = new double[16];
    private final double[] tmp = new double[4];
    /** The reciprocals of the factor's diagonal (a division each, then multiplies). */
    private final double[] invDiag = new double[4];
    // the last model, in the region's local coordinates, for residual()
    private boolean plainModel;
    private double fcx, fcy, fux, fuy, fmt, fsigma;
    private long fTRef;
    private int fox, foy;

    /**
     * An upper bound on the width either fit can give r: √(12·λmax) of its pixels' spatial
     * covariance. The compensated width is the residual of a least-squares model that includes a
     * constant across the line, so it is at most the pixels' variance across any line, which is
     * at most λmax; the plain width is √(12·λmin). Cheap (the exact integer moments), so regions
     * that cannot be too wide need no fit for the width check. Leaves the last fit as it was.
     */
    public double widthBoundPx(SupportRegion r) {
        return r.count < 2 ? 0 : ellipse.set(r).lengthPx();
    }

    /** Plain moment fit (the paper's). Returns false for regions of fewer than 2 pixels. */
    public boolean fitPlain(SupportRegion r) {
        if (r.count < 2) return false;
        MomentEllipse e = ellipse.set(r);
        double mx = e.mx, my = e.my;
        double theta = e.angleRad();
        lengthPx = e.lengthPx();
        widthPx = e.widthPx();
        double ux = StrictMath.cos(theta), uy = StrictMath.sin(theta);
        double px = r.ox + mx + 0.5, py = r.oy + my + 0.5;
        x1 = px - ux * lengthPx / 2;
        y1 = py - uy * lengthPx / 2;
        x2 = px + ux * lengthPx / 2;
        y2 = py + uy * lengthPx / 2;
        plainModel = true;
        fcx = mx; fcy = my; fux = ux; fuy = uy;
        fox = r.ox; foy = r.oy;
        return true;
    }

    /**
     * Lag-compensated fit evaluated at {@code tEvalUs} (clamped to at most 3 standard deviations of
     * the members' times past their mean, so a stalled region is not extrapolated far). Returns
     * false for regions of fewer than 3 pixels.
     */
    public boolean fitCompensated(SupportRegion r, long tEvalUs) {
        if (r.count < 3) return false;
        // one division, then multiplies (a division costs several multiplies, and a fit is made
        // for every region that changed, at every snapshot)
        double inv = 1 / (double) r.m00;
        m0[0] = 1; m0[1] = r.m10 * inv; m0[2] = r.m01 * inv; m0[3] = r.m20 * inv; m0[4] = r.m11 * inv; m0[5] = r.m02 * inv;
        r.timeMoments(t1, t2);
        double mt = t1[0] * inv;
        for (int k = 0; k < 6; k++) {
            double e1 = t1[k] * inv, e2 = t2[k] * inv;
            c1[k] = e1 - mt * m0[k];
            c2[k] = e2 - 2 * mt * e1 + mt * mt * m0[k];
        }
        double varT = c2[0];
        boolean timed = varT >= 1.0;
        double sigma = timed ? Math.sqrt(varT) : 1;
        double invSigma = 1 / sigma, invVarT = timed ? 1 / varT : 0;
        double te = timed ? Math.min(3.0, (tEvalUs - r.tRefUs - mt) * invSigma) : 0;
        double cx = m0[1], cy = m0[2];
        // the line direction without trigonometry (a fit is made for every changed region at
        // every snapshot, and sin, cos and atan were most of its time): the half angle of the
        // mean doubled-angle vector, then turned by atan(b) as a rotation by (1, b)/√(1 + b²)
        double len2 = Math.sqrt(r.cos2Sum * r.cos2Sum + r.sin2Sum * r.sin2Sum);
        double ux = 1, uy = 0, nx, ny, aNow = 0, bNow = 0, res = 0;
        if (len2 > 0) {
            double c = r.cos2Sum / len2;
            ux = Math.sqrt(Math.max(0, (1 + c) / 2));
            uy = Math.copySign(Math.sqrt(Math.max(0, (1 - c) / 2)), r.sin2Sum);
        }
        final double[] m = m0, u1 = c1, u2 = c2;
        for (int iter = 0; iter < 3; iter++) {
            nx = -uy; ny = ux;
            double s0 = -(ux * cx + uy * cy), d0 = -(nx * cx + ny * cy);
            // the quadratic forms E[(a·[1,x,y])(b·[1,x,y])] through the moment matrices times the
            // line's two vectors s = (s0, ux, uy) and d = (d0, nx, ny), each product once: the
            // forms with a = (1, 0, 0) are those products' first rows, the same operations in the
            // same order as q's (so the same bits); the others are a·(M·b)
            double ms0 = s0 * m[0] + ux * m[1] + uy * m[2], ms1 = s0 * m[1] + ux * m[3] + uy * m[4], ms2 = s0 * m[2] + ux * m[4] + uy * m[5];
            double md0 = d0 * m[0] + nx * m[1] + ny * m[2], md1 = d0 * m[1] + nx * m[3] + ny * m[4], md2 = d0 * m[2] + nx * m[4] + ny * m[5];
            double aS = ms0;
            double aSS = s0 * ms0 + ux * ms1 + uy * ms2;
            A(0, 0, 1); A(0, 1, aS); A(1, 1, aSS);
            rhs[0] = md0;
            rhs[1] = s0 * md0 + ux * md1 + uy * md2;
            int k = 2;
            if (timed) {
                double cs0 = s0 * u1[0] + ux * u1[1] + uy * u1[2], cs1 = s0 * u1[1] + ux * u1[3] + uy * u1[4], cs2 = s0 * u1[2] + ux * u1[4] + uy * u1[5];
                double cd0 = d0 * u1[0] + nx * u1[1] + ny * u1[2], cd1 = d0 * u1[1] + nx * u1[3] + ny * u1[4], cd2 = d0 * u1[2] + nx * u1[4] + ny * u1[5];
                double es0 = s0 * u2[0] + ux * u2[1] + uy * u2[2], es1 = s0 * u2[1] + ux * u2[3] + uy * u2[4], es2 = s0 * u2[2] + ux * u2[4] + uy * u2[5];
                A(0, 2, 0);
                double a03 = cs0 * invSigma;
                A(0, 3, a03);
                A(1, 2, a03);
                A(1, 3, (s0 * cs0 + ux * cs1 + uy * cs2) * invSigma);
                A(2, 2, 1);
                A(2, 3, es0 * invVarT);
                A(3, 3, (s0 * es0 + ux * es1 + uy * es2) * invVarT);
                rhs[2] = cd0 * invSigma;
                rhs[3] = (s0 * cd0 + ux * cd1 + uy * cd2) * invSigma;
                k = solve4Unit() ? 4 : solve(3) ? 3 : 2;
            }
            if (k == 2 && !solve(2)) return false;
            for (int j = k; j < 4; j++) beta[j] = 0;
            aNow = beta[0] + beta[2] * te;
            bNow = beta[1] + beta[3] * te;
            if (iter < 2) {
                double norm = 1 / Math.sqrt(1 + bNow * bNow), sx = ux, sy = uy;
                ux = (sx - sy * bNow) * norm;
                uy = (sy + sx * bNow) * norm;
            } else {
                // the residual of the last model only (the earlier ones are not read)
                res = d0 * md0 + nx * md1 + ny * md2;
                for (int j = 0; j < k; j++) res -= beta[j] * rhs[j];
            }
        }
        nx = -uy; ny = ux;
        // extent along the line from the pixel-weighted moments (uniform along the edge)
        double meanS = 0, varS;
        if (r.w00 > 0) {
            double wx = r.w10 / r.w00 - cx, wy = r.w01 / r.w00 - cy;
            double wxx = r.w20 / r.w00 - 2 * cx * r.w10 / r.w00 + cx * cx;
            double wxy = r.w11 / r.w00 - cx * r.w01 / r.w00 - cy * r.w10 / r.w00 + cx * cy;
            double wyy = r.w02 / r.w00 - 2 * cy * r.w01 / r.w00 + cy * cy;
            meanS = ux * wx + uy * wy;
            varS = ux * ux * wxx + 2 * ux * uy * wxy + uy * uy * wyy - meanS * meanS;
        } else {
            varS = q(m0, -(ux * cx + uy * cy), ux, uy, -(ux * cx + uy * cy), ux, uy);
        }
        lengthPx = Math.sqrt(12 * Math.max(0, varS));
        widthPx = Math.sqrt(12 * Math.max(0, res));
        double sa = meanS - lengthPx / 2, sb = meanS + lengthPx / 2;
        double bx = r.ox + cx + 0.5, by = r.oy + cy + 0.5;
        x1 = bx + ux * sa + nx * (aNow + bNow * sa);
        y1 = by + uy * sa + ny * (aNow + bNow * sa);
        x2 = bx + ux * sb + nx * (aNow + bNow * sb);
        y2 = by + uy * sb + ny * (aNow + bNow * sb);
        plainModel = false;
        fcx = cx; fcy = cy; fux = ux; fuy = uy; fmt = mt; fsigma = timed ? sigma : 0;
        fTRef = r.tRefUs; fox = r.ox; foy = r.oy;
        return true;
    }

    /**
     * Signed distance of a member pixel (sensor coordinates, event time) from the last fitted
     * model: from the major axis for the plain fit, from the moving line at the pixel's own time
     * for the compensated fit.
     */
    public double residual(int x, int y, long tUs) {
        double lx = x - fox - fcx, ly = y - foy - fcy;
        double s = fux * lx + fuy * ly;
        double d = -fuy * lx + fux * ly;
        if (plainModel) return d;
        double tt = fsigma > 0 ? (tUs - fTRef - fmt) / fsigma : 0;
        return d - (beta[0] + beta[1] * s + beta[2] * tt + beta[3] * tt * s);
    }

    /** E[(a·[1,x,y])(b·[1,x,y])] from the monomial means {1, x, y, xx, xy, yy}. */
    private static double q(double[] m, double a0, double a1, double a2, double b0, double b1, double b2) {
        return a0 * b0 * m[0] + (a0 * b1 + a1 * b0) * m[1] + (a0 * b2 + a2 * b0) * m[2]
                + a1 * b1 * m[3] + (a1 * b2 + a2 * b1) * m[4] + a2 * b2 * m[5];
    }

    private void A(int i, int j, double v) {
        a[i * 4 + j] = v;
        a[j * 4 + i] = v;
    }

    /**
     * {@link #solve}(4) unrolled, with the factor in locals: the same operations in the same
     * order (so the same result to the last bit), without the loops' control and the factor's
     * array (three solves per fit, a fit per changed region and snapshot). Leaves the factor
     * array alone: nothing reads it after a solve.
     */
    boolean solve4() {
        double s = a[0];
        if (!(s > 1e-9 * Math.max(1e-12, a[0]))) return false;
        return solve4From(1 / Math.sqrt(s));
    }

    /**
     * {@link #solve4} for a system whose first diagonal entry is exactly 1 (the timed fit's: its
     * first unknown is the mean offset, normalised): √1 = 1, so the first reciprocal is 1 and the
     * same bits follow without the first square root and division (a serial chain of four of each
     * per solve, three solves per fit). Falls back to solve4 when the entry is not 1.
     */
    boolean solve4Unit() {
        return a[0] == 1 ? solve4From(1) : solve4();
    }

    /** {@link #solve4} after the factor's first diagonal entry, given as its reciprocal {@code i00}. */
    private boolean solve4From(double i00) {
        final double[] A = a;
        double s, l10, l11, l20, l21, l22, l30, l31, l32, l33;
        // the factor's diagonal kept as reciprocals: 4 divisions instead of 14
        double i11, i22, i33;
        l10 = A[4] * i00;
        s = A[5]; s -= l10 * l10;
        if (!(s > 1e-9 * Math.max(1e-12, A[5]))) return false;
        l11 = Math.sqrt(s); i11 = 1 / l11;
        l20 = A[8] * i00;
        s = A[9]; s -= l20 * l10; l21 = s * i11;
        s = A[10]; s -= l20 * l20; s -= l21 * l21;
        if (!(s > 1e-9 * Math.max(1e-12, A[10]))) return false;
        l22 = Math.sqrt(s); i22 = 1 / l22;
        l30 = A[12] * i00;
        s = A[13]; s -= l30 * l10; l31 = s * i11;
        s = A[14]; s -= l30 * l20; s -= l31 * l21; l32 = s * i22;
        s = A[15]; s -= l30 * l30; s -= l31 * l31; s -= l32 * l32;
        if (!(s > 1e-9 * Math.max(1e-12, A[15]))) return false;
        l33 = Math.sqrt(s); i33 = 1 / l33;
        final double[] r = rhs;
        double t0 = r[0] * i00;
        s = r[1]; s -= l10 * t0; double t1 = s * i11;
        s = r[2]; s -= l20 * t0; s -= l21 * t1; double t2 = s * i22;
        s = r[3]; s -= l30 * t0; s -= l31 * t1; s -= l32 * t2; double t3 = s * i33;
        final double[] b = beta;
        double b3 = t3 * i33;
        s = t2; s -= l32 * b3; double b2 = s * i22;
        s = t1; s -= l21 * b2; s -= l31 * b3; double b1 = s * i11;
        s = t0; s -= l10 * b1; s -= l20 * b2; s -= l30 * b3; double b0 = s * i00;
        b[0] = b0; b[1] = b1; b[2] = b2; b[3] = b3;
        return true;
    }

    /**
     * Solves the leading k×k block of the symmetric system by Cholesky into {@link #beta};
     * false when it is not safely positive definite. Hand-written: 4×4 at most, no allocation;
     * the factor's diagonal is inverted once and multiplied by.
     */
    boolean solve(int k) {
        double[] L = chol, inv = invDiag;
        for (int i = 0; i < k; i++) {
            for (int j = 0; j <= i; j++) {
                double s = a[i * 4 + j];
                for (int m = 0; m < j; m++) s -= L[i * 4 + m] * L[j * 4 + m];
                if (i == j) {
                    if (!(s > 1e-9 * Math.max(1e-12, a[i * 4 + i]))) return false;
                    L[i * 4 + i] = Math.sqrt(s);
                    inv[i] = 1 / L[i * 4 + i];
                } else {
                    L[i * 4 + j] = s * inv[j];
                }
            }
        }
        for (int i = 0; i < k; i++) {
            double s = rhs[i];
            for (int m = 0; m < i; m++) s -= L[i * 4 + m] * tmp[m];
            tmp[i] = s * inv[i];
        }
        for (int i = k - 1; i >= 0; i--) {
            double s = tmp[i];
            for (int m = i + 1; m < k; m++) s -= L[m * 4 + i] * beta[m];
            beta[i] = s * inv[i];
        }
        return true;
    }
}
