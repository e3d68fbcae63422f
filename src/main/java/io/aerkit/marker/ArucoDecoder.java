package io.aerkit.marker;

import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.imgproc.Imgproc;
import org.opencv.imgproc.LineSegmentDetector;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The event-only square-marker decoder of Sarmadi et al. 2021 (shared/docs/anchors.md §4), one
 * packet at a time. Knows nothing of the pipeline: give it a packet's events and its time span.
 *
 * <ol>
 * <li>Per polarity, the normalised timestamp image (latest event per pixel, 0..1 over the packet),
 * refined (a pixel stays when at least {@code minNeighbours} of its 3×3 neighbours fired with the same
 * polarity) and smoothed by a masked Gaussian (normalised convolution over the kept pixels).</li>
 * <li>OpenCV's LSD on each image; segments shorter than {@code minSegmentPx} are dropped.</li>
 * <li>Candidates: an ON and an OFF segment, near-parallel, of similar length, their separation about
 * their length. A dark marker on a light ground leaves OFF events on its leading edges and ON on its
 * trailing ones, so the pair gives the motion's direction: from the ON segment to the OFF one.</li>
 * <li>Age correction: the normal speed of the pair's edges by contrast maximisation (the speed that
 * makes the events' projections on the normal sharpest), then the tangential speed the same way, so
 * diagonal motion is compensated too; every event is moved to the packet's middle, and the two outer
 * edges (the rearmost ON ridge, the frontmost OFF ridge) are fitted there, their extent along the
 * edge giving the two other sides.</li>
 * <li>Unwarp: a homography (OpenCV getPerspectiveTransform) maps the quad to the standard square of
 * {@code markerSize + 2} cells.</li>
 * <li>Cell responses: on each cell boundary along the motion (each cell's leading edge), the events
 * of the row, signed by polarity and weighted by a Gaussian of their distance to the boundary.</li>
 * <li>The row recurrence: along a row, starting from the white ground, a cell's value is the previous
 * one's plus the brightness step the boundary's response says (OFF where the marker goes from black
 * to white in the direction of motion, ON from white to black); solved per row as the best binary
 * sequence (a two-state Viterbi, so that one weak response does not flip the rest of the row). Rows
 * along the horizontal cell boundaries are read the same way when the motion has that component.</li>
 * <li>The black border is checked as OpenCV does ({@link MarkerBorder}), then the look-up in four
 * rotations ({@link MarkerDictionary#identify}); the corners are turned so the first is the
 * marker's own top-left, as OpenCV's detector does.</li>
 * </ol>
 *
 * <p>Coordinates: pixel centres at integers (OpenCV's and the generator's truth convention).
 * Not thread-safe; one instance per sensor, reused across packets.
 */
public final class ArucoDecoder {
    /** The decoder's settings (the filter's parameters). */
    public record Config(List<MarkerDictionary> dictionaries, int maxBitErrors, double maxErroneousBorderRate,
                         double minSegmentPx, int minNeighbours, double maxSpeedPxPerS, double maxFitCost) {
        public Config {
            dictionaries = List.copyOf(dictionaries);
            if (dictionaries.isEmpty()) throw new IllegalArgumentException("no dictionary");
        }

        /** The fewest data cells across a side among the dictionaries. */
        public int smallestMarkerSize() {
            int m = Integer.MAX_VALUE;
            for (MarkerDictionary d : dictionaries) m = Math.min(m, d.markerSize());
            return m;
        }
    }

    private static final boolean DEBUG = Boolean.getBoolean("aruco.debug");
    private static final double COS_MAX_ANGLE = Math.cos(Math.toRadians(12));
    /** The smallest cell read, px. */
    private static final double MIN_CELL_PX = 2.5;
    /** Cell-boundary Gaussian, in cells. */
    private static final double SIGMA_CELLS = 0.15;
    /** The smallest typical outer-edge response (Gaussian-weighted events on one row's edge) a read needs. */
    private static final double MIN_EDGE_RESPONSE = 12;
    /** The golden ratio's fractional part: a low-discrepancy sequence of sub-pixel offsets. */
    private static final double GOLDEN = 0.6180339887498949;
    /** About how many of a candidate's events the age correction's speed search scores. */
    private static final int SEARCH_EVENTS = 2048;
    /** Intervals of the age correction's coarse speed grid. */
    private static final int COARSE_STEPS = 12;
    /** Bins of the contrast maximisation, px. */
    private static final double BIN = 0.5;

    private final int w;
    private final int h;
    private final float[] tsOn;
    private final float[] tsOff;
    private final byte[] image;
    private final float[] num;
    private final float[] den;
    private final float[] tmpNum;
    private final float[] tmpDen;
    private int[] touched = new int[4096];
    /** The pixels the refinement kept, of one polarity (sized with {@link #touched}). */
    private int[] keptPx = new int[4096];
    private int touchedCount;
    private Mat mat;
    private LineSegmentDetector lsd;
    private Mat lines;

    // segments of the current packet: x1, y1, x2, y2
    private float[] segOn = new float[0];
    private float[] segOff = new float[0];
    private int nOn;
    private int nOff;

    // one candidate's events in its local frame
    private float[] la = new float[1024];
    private float[] lb = new float[1024];
    private float[] lt = new float[1024];
    private float[] lu = new float[1024];
    private float[] lw = new float[1024];
    private int ln;
    /** Candidate events {@code [0, lnOn)} are ON, {@code [lnOn, ln)} OFF. */
    private int lnOn;
    // the candidate's events compensated to the packet's middle (a, b)
    private float[] ca = new float[1024];
    private float[] cb = new float[1024];
    // the packet's events, ON first: x, y, time from the packet's middle
    private float[] px = new float[0];
    private float[] py = new float[0];
    private float[] pt = new float[0];
    private int pOn;
    private int pN;
    private int[] hist = new int[256];
    // the compact events of one speed search: position − lo, time, polarity offset
    private float[] sq = new float[0];
    private float[] st = new float[0];
    private int[] sp = new int[0];

    private int lastCandidates;
    private double lastCost;
    private double lastAmp;

    public ArucoDecoder(int width, int height) {
        this.w = width;
        this.h = height;
        int n = width * height;
        tsOn = new float[n];
        tsOff = new float[n];
        image = new byte[n];
        num = new float[n];
        den = new float[n];
        tmpNum = new float[n];
        tmpDen = new float[n];
    }

    private void ensureNative() {
        if (lsd != null) return;
        OpenCvNative.load();
        mat = new Mat(h, w, CvType.CV_8UC1);
        lsd = Imgproc.createLineSegmentDetector();
        lines = new Mat();
    }

    /** Candidates (quads read out) of the last {@link #decode} call. */
    public int lastCandidates() { return lastCandidates; }

    /**
     * Decodes the events {@code [from, to)} of the arrays, the packet {@code [t0Us, t1Us)}; appends
     * the markers found (one per dictionary and id) to {@code out}. Events outside the sensor are
     * ignored (the caller counts them).
     */
    public void decode(long[] t, short[] xs, short[] ys, byte[] ps, int from, int to, long t0Us, long t1Us,
                       Config cfg, List<MarkerDetections.Marker> out) {
        lastCandidates = 0;
        if (to - from < 16) return;
        ensureNative();
        double span = Math.max(1, t1Us - t0Us);
        float invSpan = (float) (1 / span);
        double tm = 0.5 * (t0Us + t1Us);
        clearImages();
        // the timestamp images, and the packet's events as floats for the candidates: ON from the
        // front, OFF from the back (so each polarity is one range, read without a test per event)
        int n = to - from;
        if (px.length < n) {
            px = new float[n];
            py = new float[n];
            pt = new float[n];
        }
        int kOn = 0;
        int kOff = n;
        for (int j = from; j < to; j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) continue;
            int i = y * w + x;
            float v = 0.05f + 0.95f * Math.min(1f, Math.max(0f, (t[j] - t0Us) * invSpan));
            boolean on = ps[j] != 0;
            float[] ts = on ? tsOn : tsOff;
            if (tsOn[i] == 0 && tsOff[i] == 0) addTouched(i);
            if (v > ts[i]) ts[i] = v;
            int k = on ? kOn++ : --kOff;
            px[k] = x;
            py[k] = y;
            pt[k] = (float) (t[j] - tm);
        }
        pOn = kOn;
        // close the gap the events outside the sensor left between the two ranges
        int nOffEvents = n - kOff;
        System.arraycopy(px, kOff, px, kOn, nOffEvents);
        System.arraycopy(py, kOff, py, kOn, nOffEvents);
        System.arraycopy(pt, kOff, pt, kOn, nOffEvents);
        pN = kOn + nOffEvents;
        nOn = segments(tsOn, cfg, true);
        nOff = nOn == 0 ? 0 : segments(tsOff, cfg, false); // no ON segment: no pair, no need for LSD on OFF
        if (DEBUG) System.err.printf("packet [%d, %d): %d events, %d ON and %d OFF segments%n", t0Us, t1Us, to - from, nOn, nOff);
        double maxSpeed = cfg.maxSpeedPxPerS() * 1e-6;
        // the plausible pairs, longest first: the outer edges are a marker's longest, so the marker is
        // decoded first and the pairs of its inner cell boundaries are skipped as inside it
        int np = 0;
        long[] order = new long[nOn * nOff];
        for (int a = 0; a < nOn; a++) {
            for (int b = 0; b < nOff; b++) {
                double len = pairAndDecode(a, b, true, span, maxSpeed, cfg, out);
                if (len > 0) order[np++] = ((long) Math.round(len * 1000) << 32) | ((long) a << 16) | b;
            }
        }
        Arrays.sort(order, 0, np);
        for (int k = np - 1; k >= 0; k--) {
            int a = (int) (order[k] >>> 16) & 0xFFFF;
            int b = (int) order[k] & 0xFFFF;
            pairAndDecode(a, b, false, span, maxSpeed, cfg, out);
        }
    }

    private void addTouched(int i) {
        if (touchedCount == touched.length) {
            touched = Arrays.copyOf(touched, 2 * touchedCount);
            keptPx = new int[touched.length];
        }
        touched[touchedCount++] = i;
    }

    private void clearImages() {
        for (int k = 0; k < touchedCount; k++) {
            int i = touched[k];
            tsOn[i] = 0;
            tsOff[i] = 0;
        }
        touchedCount = 0;
    }

    /** The refinement: pixel {@code i} fired and at least {@code minNb} of its 3×3 neighbours fired with the same polarity. */
    private boolean kept(float[] ts, int i, int minNb) {
        int x = i % w;
        int y = i / w;
        int nb = 0;
        for (int dy = -1; dy <= 1; dy++) {
            int yy = y + dy;
            if (yy < 0 || yy >= h) continue;
            for (int dx = -1; dx <= 1; dx++) {
                int xx = x + dx;
                if ((dx | dy) == 0 || xx < 0 || xx >= w) continue;
                if (ts[yy * w + xx] != 0) nb++;
            }
        }
        return nb >= minNb;
    }

    /** Refinement, masked smoothing and LSD on one polarity's timestamp image; returns the segment count. */
    private int segments(float[] ts, Config cfg, boolean on) {
        int minNb = cfg.minNeighbours();
        int x0 = w;
        int y0 = h;
        int x1 = -1;
        int y1 = -1;
        // refinement: keep pixels with enough same-polarity neighbours (num holds T·M, den M)
        int nKept = 0;
        for (int k = 0; k < touchedCount; k++) {
            int i = touched[k];
            if (ts[i] == 0) continue;
            if (!kept(ts, i, minNb)) continue;
            keptPx[nKept++] = i;
            int x = i % w;
            int y = i / w;
            if (x < x0) x0 = x;
            if (x > x1) x1 = x;
            if (y < y0) y0 = y;
            if (y > y1) y1 = y;
        }
        if (x1 < 0) return 0;
        // the region to smooth, with a margin for the kernel and LSD
        int m = 3;
        x0 = Math.max(0, x0 - m);
        y0 = Math.max(0, y0 - m);
        x1 = Math.min(w - 1, x1 + m);
        y1 = Math.min(h - 1, y1 + m);
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                int i = y * w + x;
                num[i] = 0;
                den[i] = 0;
                image[i] = 0;
            }
        }
        for (int k = 0; k < nKept; k++) {
            int i = keptPx[k];
            num[i] = ts[i];
            den[i] = 1;
        }
        // masked Gaussian (σ 1 px, 5 taps), separable: horizontal into tmp, vertical back
        final float g0 = 0.4026f;
        final float g1 = 0.2442f;
        final float g2 = 0.0545f;
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                int i = y * w + x;
                float sn = g0 * num[i];
                float sd = g0 * den[i];
                if (x - 1 >= x0) { sn += g1 * num[i - 1]; sd += g1 * den[i - 1]; }
                if (x + 1 <= x1) { sn += g1 * num[i + 1]; sd += g1 * den[i + 1]; }
                if (x - 2 >= x0) { sn += g2 * num[i - 2]; sd += g2 * den[i - 2]; }
                if (x + 2 <= x1) { sn += g2 * num[i + 2]; sd += g2 * den[i + 2]; }
                tmpNum[i] = sn;
                tmpDen[i] = sd;
            }
        }
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                int i = y * w + x;
                if (den[i] == 0) continue; // masked: only kept pixels get a value
                float sn = g0 * tmpNum[i];
                float sd = g0 * tmpDen[i];
                if (y - 1 >= y0) { sn += g1 * tmpNum[i - w]; sd += g1 * tmpDen[i - w]; }
                if (y + 1 <= y1) { sn += g1 * tmpNum[i + w]; sd += g1 * tmpDen[i + w]; }
                if (y - 2 >= y0) { sn += g2 * tmpNum[i - 2 * w]; sd += g2 * tmpDen[i - 2 * w]; }
                if (y + 2 <= y1) { sn += g2 * tmpNum[i + 2 * w]; sd += g2 * tmpDen[i + 2 * w]; }
                image[i] = (byte) Math.round(255 * sn / sd);
            }
        }
        mat.put(0, 0, image);
        Mat roi = mat.submat(new Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1));
        lsd.detect(roi, lines);
        roi.release();
        int n = lines.rows();
        float[] raw = new float[4 * n];
        if (n > 0) lines.get(0, 0, raw);
        float[] seg = on ? segOn : segOff;
        if (seg.length < 4 * n) seg = new float[4 * n];
        int kept = 0;
        double min = cfg.minSegmentPx();
        for (int k = 0; k < n; k++) {
            float ax = raw[4 * k] + x0;
            float ay = raw[4 * k + 1] + y0;
            float bx = raw[4 * k + 2] + x0;
            float by = raw[4 * k + 3] + y0;
            if (Math.hypot(bx - ax, by - ay) < min) continue;
            seg[4 * kept] = ax;
            seg[4 * kept + 1] = ay;
            seg[4 * kept + 2] = bx;
            seg[4 * kept + 3] = by;
            kept++;
        }
        if (on) segOn = seg; else segOff = seg;
        return kept;
    }

    /** With {@code test}: the pair's total length when it is a plausible candidate, else −1; otherwise decodes it. */
    private double pairAndDecode(int a, int b, boolean test, double span, double maxSpeed, Config cfg,
                                 List<MarkerDetections.Marker> out) {
        double ax1 = segOn[4 * a];
        double ay1 = segOn[4 * a + 1];
        double ax2 = segOn[4 * a + 2];
        double ay2 = segOn[4 * a + 3];
        double bx1 = segOff[4 * b];
        double by1 = segOff[4 * b + 1];
        double bx2 = segOff[4 * b + 2];
        double by2 = segOff[4 * b + 3];
        double la0 = Math.hypot(ax2 - ax1, ay2 - ay1);
        double lb0 = Math.hypot(bx2 - bx1, by2 - by1);
        if (Math.min(la0, lb0) < 0.6 * Math.max(la0, lb0)) return -1;
        double tax = (ax2 - ax1) / la0;
        double tay = (ay2 - ay1) / la0;
        double tbx = (bx2 - bx1) / lb0;
        double tby = (by2 - by1) / lb0;
        double dot = tax * tbx + tay * tby;
        if (Math.abs(dot) < COS_MAX_ANGLE) return -1;
        if (dot < 0) { tbx = -tbx; tby = -tby; }
        double tx = tax + tbx;
        double ty = tay + tby;
        double tl = Math.hypot(tx, ty);
        tx /= tl;
        ty /= tl;
        double nx = -ty;
        double ny = tx;
        double max = 0.5 * (ax1 + ax2);
        double may = 0.5 * (ay1 + ay2);
        double mbx = 0.5 * (bx1 + bx2);
        double mby = 0.5 * (by1 + by2);
        double sep = (mbx - max) * nx + (mby - may) * ny;
        if (sep < 0) { nx = -nx; ny = -ny; sep = -sep; }
        double along = (mbx - max) * tx + (mby - may) * ty;
        double s0 = Math.max(la0, lb0);
        if (sep < 0.5 * s0 || sep > 1.6 * s0 || Math.abs(along) > 0.35 * s0) return -1;
        if (test) return la0 + lb0;
        double cx = 0.5 * (max + mbx);
        double cy = 0.5 * (may + mby);
        for (MarkerDetections.Marker m : out) {
            if (Math.hypot(m.centreX() - cx, m.centreY() - cy) < 0.3 * s0) return 0; // this marker is decoded already
        }
        lastCandidates++;
        decodeCandidate(cx, cy, nx, ny, tx, ty, s0, sep, span, maxSpeed, cfg, out);
        return 0;
    }

    private void decodeCandidate(double cx, double cy, double nx, double ny, double tx, double ty, double s0, double sep,
                                 double span, double maxSpeed, Config cfg, List<MarkerDetections.Marker> out) {
        double halfA = 0.5 * sep + 0.5 * s0 + maxSpeed * span + 4;
        double halfB = 0.8 * s0 + maxSpeed * span + 4;
        // gather the events near the candidate, in its frame (a along the normal, b along the edges)
        ln = 0;
        for (int j = 0; j < pN; j++) {
            if (j == pOn) lnOn = ln;
            double dx = px[j] - cx;
            double dy = py[j] - cy;
            double a = dx * nx + dy * ny;
            if (a < -halfA || a > halfA) continue;
            double b = dx * tx + dy * ty;
            if (b < -halfB || b > halfB) continue;
            if (ln == la.length) grow();
            la[ln] = (float) a;
            lb[ln] = (float) b;
            lt[ln] = pt[j];
            ln++;
        }
        if (pOn == pN) lnOn = ln;
        if (DEBUG) System.err.printf("candidate at (%.1f, %.1f) normal (%.2f, %.2f) side %.1f sep %.1f: %d events%n", cx, cy, nx, ny, s0, sep, ln);
        if (ln < 32) return;
        int nbins = (int) Math.ceil(2 * halfA / BIN) + 1;
        // normal speed: the sharpest projection on the normal, of the events between the edges' ends
        double vn = sharpest(true, 0, maxSpeed, -halfA, nbins, 0.5 * s0, 0, Double.NaN, Double.NaN);
        // the outer edges at the packet's middle: rearmost ON ridge, frontmost OFF ridge
        fillHist(vn, -halfA, nbins, 0.5 * s0, true, hist);
        int on = ridge(hist, nbins, false);
        fillHist(vn, -halfA, nbins, 0.5 * s0, false, hist);
        int off = ridge(hist, nbins, true);
        if (on < 0 || off < 0) return;
        double aOn = -halfA + (on + 0.5) * BIN;
        double aOff = -halfA + (off + 0.5) * BIN;
        if (aOff - aOn < 0.5 * s0) return;
        // the side along the motion already says whether the smallest marker's cells could be read:
        // most candidates (a partly visible marker's inner cells) end here, before the tangential search
        if (aOff - aOn < MIN_CELL_PX * (cfg.smallestMarkerSize() + 2) - 2 * BIN) return;
        // tangential speed, from the events between the two edges
        int nbinsB = (int) Math.ceil(2 * halfB / BIN) + 1;
        double vt = sharpest(false, -maxSpeed, maxSpeed, -halfB, nbinsB, Double.NaN, vn, aOn - 1.5, aOff + 1.5);
        if (ca.length < la.length) {
            ca = new float[la.length];
            cb = new float[la.length];
        }
        for (int k = 0; k < ln; k++) {
            ca[k] = (float) (la[k] - vn * lt[k]);
            cb[k] = (float) (lb[k] - vt * lt[k]);
        }
        // line fits a = α + γ·b of each outer edge, on the compensated events near it
        double[] fOn = fitEdge(aOn, true, 0.5 * s0);
        double[] fOff = fitEdge(aOff, false, 0.5 * s0);
        if (fOn == null || fOff == null) return;
        // extent along the edges: coverage of the edges' events along b
        double[] ext = extent(fOn, fOff, halfB);
        if (ext == null) return;
        if (DEBUG) System.err.printf("vn %.1f vt %.1f ext %.2f %.2f len %.2f on %.2f off %.2f%n", vn * 1e6, vt * 1e6, ext[0], ext[1], ext[1] - ext[0], fOn[0], fOff[0]);
        double bLo = ext[0];
        double bHi = ext[1];
        // a square marker seen from the front or at a moderate slant: sides within a factor 2
        double sideA = 0.5 * ((fOff[0] - fOn[0]) * 2 + (fOff[1] - fOn[1]) * (bLo + bHi));
        double sideB = bHi - bLo;
        if (sideA < 0.5 * sideB || sideB < 0.5 * sideA) return;
        double minSide = Math.min(sideA, sideB);
        double[] qa = {fOn[0] + fOn[1] * bLo, fOff[0] + fOff[1] * bLo, fOff[0] + fOff[1] * bHi, fOn[0] + fOn[1] * bHi};
        double[] qb = {bLo, bLo, bHi, bHi};
        double[] quad = new double[8];
        for (int k = 0; k < 4; k++) {
            quad[2 * k] = cx + qa[k] * nx + qb[k] * tx;
            quad[2 * k + 1] = cy + qa[k] * ny + qb[k] * ty;
        }
        double cross = (quad[2] - quad[0]) * (quad[5] - quad[3]) - (quad[3] - quad[1]) * (quad[4] - quad[2]);
        if (cross < 0) { // make it clockwise on screen (y down), as OpenCV's candidates
            swap(quad, 1, 3);
            swap(qa, 1, 3);
            swap(qb, 1, 3);
        }
        // unwarp: local (a, b) → unit square (u along corner 0→1, w along 0→3)
        Mat src = new Mat(4, 1, CvType.CV_32FC2);
        Mat dst = new Mat(4, 1, CvType.CV_32FC2);
        src.put(0, 0, new float[]{(float) qa[0], (float) qb[0], (float) qa[1], (float) qb[1],
                (float) qa[2], (float) qb[2], (float) qa[3], (float) qb[3]});
        dst.put(0, 0, new float[]{0, 0, 1, 0, 1, 1, 0, 1});
        Mat hm = Imgproc.getPerspectiveTransform(src, dst);
        double[] hh = new double[9];
        hm.get(0, 0, hh);
        src.release();
        dst.release();
        hm.release();
        for (int k = 0; k < ln; k++) {
            double a = ca[k];
            double b = cb[k];
            double z = hh[6] * a + hh[7] * b + hh[8];
            lu[k] = (float) ((hh[0] * a + hh[1] * b + hh[2]) / z);
            lw[k] = (float) ((hh[3] * a + hh[4] * b + hh[5]) / z);
        }
        // the motion in the square's coordinates
        double du = project(hh, vn * 1000, vt * 1000, 0) - project(hh, 0, 0, 0);
        double dw = project(hh, vn * 1000, vt * 1000, 1) - project(hh, 0, 0, 1);
        double dmax = Math.max(Math.abs(du), Math.abs(dw));
        if (dmax == 0) return;
        boolean[] tried = new boolean[9];
        for (MarkerDictionary d : cfg.dictionaries()) {
            int m = d.markerSize();
            if (tried[m]) continue;
            tried[m] = true;
            if (minSide < MIN_CELL_PX * (m + 2)) continue; // cells too small to read
            boolean rowsFirst = Math.abs(du) >= Math.abs(dw);
            for (int pass = 0; pass < 2; pass++) {
                boolean rows = rowsFirst == (pass == 0);
                double comp = rows ? du : dw;
                if (Math.abs(comp) < 0.3 * dmax) continue;
                boolean[] cells = readCells(m + 2, rows, comp > 0, cfg.maxFitCost());
                if (cells == null) continue;
                if (!MarkerBorder.isBlack(cells, m, 1, cfg.maxErroneousBorderRate())) continue;
                boolean[] bits = MarkerBorder.inner(cells, m, 1);
                if (lookUp(bits, m, quad, cfg, out)) return;
            }
        }
    }

    private boolean lookUp(boolean[] bits, int m, double[] quad, Config cfg, List<MarkerDetections.Marker> out) {
        for (MarkerDictionary d : cfg.dictionaries()) {
            if (d.markerSize() != m) continue;
            int r = d.identify(bits, cfg.maxBitErrors());
            if (r < 0) continue;
            int id = MarkerDictionary.idOf(r);
            int rot = MarkerDictionary.rotationOf(r);
            for (MarkerDetections.Marker prev : out) {
                if (prev.id() == id && prev.dictionary().equals(d.name())) return true;
            }
            double[] c = new double[8];
            for (int i = 0; i < 4; i++) {
                int k = (i + 4 - rot) % 4;
                c[2 * i] = quad[2 * k];
                c[2 * i + 1] = quad[2 * k + 1];
            }
            out.add(new MarkerDetections.Marker(d.name(), id, c));
            if (DEBUG) System.err.printf("decoded %s #%d cost %.3f amp %.2f events %d%n", d.name(), id, lastCost, lastAmp, ln);
            return true;
        }
        return false;
    }

    private static double project(double[] hh, double a, double b, int coord) {
        double z = hh[6] * a + hh[7] * b + hh[8];
        return coord == 0 ? (hh[0] * a + hh[1] * b + hh[2]) / z : (hh[3] * a + hh[4] * b + hh[5]) / z;
    }

    private static void swap(double[] q, int i, int j) {
        if (q.length == 8) {
            double x = q[2 * i];
            double y = q[2 * i + 1];
            q[2 * i] = q[2 * j];
            q[2 * i + 1] = q[2 * j + 1];
            q[2 * j] = x;
            q[2 * j + 1] = y;
        } else {
            double v = q[i];
            q[i] = q[j];
            q[j] = v;
        }
    }

    private void grow() {
        int n = 2 * la.length;
        la = Arrays.copyOf(la, n);
        lb = Arrays.copyOf(lb, n);
        lt = Arrays.copyOf(lt, n);
        lu = Arrays.copyOf(lu, n);
        lw = Arrays.copyOf(lw, n);
    }

    /**
     * Fills {@code hi} with the compensated projections on the normal of one polarity's events with
     * |b| &lt; bLimit.
     */
    private void fillHist(double v, double lo, int nbins, double bLimit, boolean on, int[] hi) {
        if (hi.length < nbins) throw new IllegalStateException();
        Arrays.fill(hi, 0, nbins, 0);
        double inv = 1 / BIN;
        for (int k = on ? 0 : lnOn, e = on ? lnOn : ln; k < e; k++) {
            if (Math.abs(lb[k]) >= bLimit) continue;
            double q = la[k] - v * lt[k];
            int i = (int) ((q - lo) * inv);
            if (i >= 0 && i < nbins) hi[i]++;
        }
    }

    /**
     * The speed in [vMin, vMax] (px/µs) whose compensated projections are sharpest (sum of squared
     * bins, both polarities): the selected events are copied once into compact arrays, then a coarse
     * scan and a fine one around its best.
     */
    private double sharpest(boolean normal, double vMin, double vMax, double lo, int nbins, double bLimit,
                            double vnFixed, double aMin, double aMax) {
        int n = 0;
        if (sq.length < ln) {
            sq = new float[la.length];
            st = new float[la.length];
            sp = new int[la.length];
        }
        double foot = -0.5; // the footprint offsets: the golden-ratio sequence, shifted to [-0.5, 0.5)
        // a speed needs far fewer events than the fits: at most about SEARCH_EVENTS of them, evenly
        int every = Math.max(1, ln / SEARCH_EVENTS);
        for (int k = 0; k < ln; k += every) {
            double q;
            if (normal) {
                if (Math.abs(lb[k]) >= bLimit) continue;
                q = la[k];
            } else {
                double a = la[k] - vnFixed * lt[k];
                if (a < aMin || a > aMax) continue;
                q = lb[k];
            }
            // spread over the pixel's footprint (a low-discrepancy offset in [-0.5, 0.5) px): pixel
            // positions are integers, so without it standing still piles each pixel row into one bin
            // and out-scores a slow true motion (measured: v = 0 won on slow noisy vertical passes)
            sq[n] = (float) (q - lo + foot);
            foot += GOLDEN;
            if (foot >= 0.5) foot -= 1;
            st[n] = lt[k];
            sp[n] = k < lnOn ? nbins : 0;
            n++;
        }
        if (hist.length < 2 * nbins) hist = new int[2 * nbins];
        // coarse to fine: a grid of COARSE_STEPS over the range scored with bins of 2·BIN on every
        // second event (one step moves the packet's ends by about such a bin, so the peak is not
        // stepped over), then the step halved three times around the best at BIN on every event: the
        // work of about 14 full scorings, where the former fixed grid (24 steps, then 10 around the
        // best at a fifth of the step) took 34; the final step is an eighth of the grid's (21 px/s
        // for the default 2000 px/s, the former 17)
        double step = (vMax - vMin) / COARSE_STEPS;
        double best = vMin;
        double bestScore = -1;
        for (int s = 0; s <= COARSE_STEPS; s++) {
            double v = vMin + s * step;
            double sc = sharpness(v, nbins, n, 2, 2);
            if (sc > bestScore) { bestScore = sc; best = v; }
        }
        bestScore = sharpness(best, nbins, n, 1, 1);
        for (double d = step / 2; d >= step / 8; d /= 2) {
            double c = best;
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                double v = c + sgn * d;
                if (v < vMin || v > vMax) continue;
                double sc = sharpness(v, nbins, n, 1, 1);
                if (sc > bestScore) { bestScore = sc; best = v; }
            }
        }
        if (!normal && vMin < 0 && vMax > 0) {
            double z = sharpness(0, nbins, n, 1, 1);
            if (bestScore < 1.05 * z) return 0; // no tangential structure
        }
        return best;
    }

    /**
     * Sum of squared bins of the compact events {@code [0, n)} (every {@code stride}-th) moved by speed
     * {@code v}, with bins of {@code scale}·BIN (the two polarities binned apart).
     */
    private double sharpness(double v, int nbins, int n, int scale, int stride) {
        int[] hi = hist;
        Arrays.fill(hi, 0, 2 * nbins, 0);
        float inv = (float) (1 / (BIN * scale));
        float fv = (float) v;
        float[] q = sq;
        float[] tt = st;
        int[] pp = sp;
        int nb = nbins / scale;
        for (int k = 0; k < n; k += stride) {
            int i = (int) ((q[k] - fv * tt[k]) * inv);
            if (i >= 0 && i < nb) hi[pp[k] + i]++;
        }
        double s = 0;
        for (int i = 0, e = 2 * nbins; i < e; i++) s += (double) hi[i] * hi[i];
        return s;
    }

    /**
     * The bin of the rearmost (or, {@code front}, frontmost) ridge at least half the highest one,
     * climbed to its local maximum; −1 when the histogram is empty.
     */
    private static int ridge(int[] hi, int nbins, boolean front) {
        int top = 0;
        for (int i = 0; i < nbins; i++) top = Math.max(top, hi[i]);
        if (top < 4) return -1;
        int i = front ? nbins - 1 : 0;
        int step = front ? -1 : 1;
        while (hi[i] < 0.5 * top) i += step;
        while (i + step >= 0 && i + step < nbins && hi[i + step] >= hi[i]) i += step;
        return i;
    }

    /** Least-squares a = α + γ·b over one polarity's compensated events within 1.2 px of {@code a0}; null when too few. */
    private double[] fitEdge(double a0, boolean on, double bLimit) {
        double sa = 0;
        double sb = 0;
        double sbb = 0;
        double sab = 0;
        int n = 0;
        for (int iter = 0; iter < 2; iter++) {
            double alpha = n == 0 ? a0 : 0;
            double gamma = 0;
            if (n > 0) {
                double det = n * sbb - sb * sb;
                gamma = Math.abs(det) < 1e-9 ? 0 : (n * sab - sa * sb) / det;
                alpha = (sa - gamma * sb) / n;
            }
            sa = 0; sb = 0; sbb = 0; sab = 0; n = 0;
            for (int k = on ? 0 : lnOn, e = on ? lnOn : ln; k < e; k++) {
                double b = cb[k];
                if (Math.abs(b) >= bLimit) continue;
                double a = ca[k];
                if (Math.abs(a - (alpha + gamma * b)) > 1.2) continue;
                sa += a; sb += b; sbb += b * b; sab += a * b; n++;
            }
            if (n < 8) return null;
        }
        double det = n * sbb - sb * sb;
        double gamma = Math.abs(det) < 1e-9 ? 0 : (n * sab - sa * sb) / det;
        if (Math.abs(gamma) > 0.2) return null;
        return new double[]{(sa - gamma * sb) / n, gamma};
    }

    /**
     * The two sides the edges end on: the compensated events of both outer edges binned along b
     * (1 px), each bin counting at most the edges' typical (median) bin; the run's weighted length
     * and centre give [bLo, bHi].
     */
    private double[] extent(double[] fOn, double[] fOff, double halfB) {
        int nb = (int) Math.ceil(2 * halfB) + 1;
        if (hist.length < nb) hist = new int[nb];
        Arrays.fill(hist, 0, nb, 0);
        for (int k = 0; k < ln; k++) {
            double b = cb[k];
            double a = ca[k];
            double[] f = k < lnOn ? fOn : fOff;
            if (Math.abs(a - (f[0] + f[1] * b)) > 1.2) continue;
            int i = (int) Math.floor(b + halfB + 0.5);
            if (i >= 0 && i < nb) hist[i]++;
        }
        int centre = (int) Math.floor(halfB + 0.5);
        int[] sorted = new int[nb];
        int ns = 0;
        for (int i = 0; i < nb; i++) if (hist[i] > 0) sorted[ns++] = hist[i];
        if (ns < 4) return null;
        Arrays.sort(sorted, 0, ns);
        double med = sorted[ns / 2];
        // the run of bins around the centre (or the nearest typical bin when the centre is empty)
        int best = centre;
        if (hist[best] < 0.1 * med) {
            for (int d = 1; d < nb; d++) {
                if (centre - d >= 0 && hist[centre - d] >= med) { best = centre - d; break; }
                if (centre + d < nb && hist[centre + d] >= med) { best = centre + d; break; }
            }
        }
        int lo = best;
        int hi = best;
        while (lo - 1 >= 0 && (hist[lo - 1] > 0.1 * med || (lo - 2 >= 0 && hist[lo - 2] > 0.5 * med))) lo--;
        while (hi + 1 < nb && (hist[hi + 1] > 0.1 * med || (hi + 2 < nb && hist[hi + 2] > 0.5 * med))) hi++;
        // the edges' density per px: the median of 4-px windows inside the run (1-px bins alone can
        // split a pixel row between two bins, the window cannot)
        int nw = 0;
        for (int i = lo; i + 4 <= hi + 1; i++) {
            sorted[nw++] = hist[i] + hist[i + 1] + hist[i + 2] + hist[i + 3];
        }
        if (nw < 4) return null;
        Arrays.sort(sorted, 0, nw);
        double density = sorted[nw / 2] / 4.0;
        double len = 0;
        double mom = 0;
        for (int i = lo; i <= hi; i++) {
            double c = Math.min(hist[i], 2 * density) / density;
            len += c;
            mom += c * (i - halfB);
        }
        double mid = mom / len;
        return new double[]{mid - 0.5 * len, mid + 0.5 * len};
    }

    /**
     * Reads the cells of a square of {@code s} cells (border included) from the boundary responses
     * along rows ({@code rows}: the boundaries between columns) or along columns; null when the
     * responses do not fit a binary marker.
     */
    private boolean[] readCells(int s, boolean rows, boolean positive, double maxCost) {
        double[] resp = new double[s * (s + 1)];
        double inv2s2 = 1 / (2 * SIGMA_CELLS * SIGMA_CELLS);
        for (int k = 0; k < ln; k++) {
            double u = lu[k] * s;
            double v = lw[k] * s;
            double along = rows ? u : v;
            double across = rows ? v : u;
            int line = (int) Math.floor(across);
            if (line < 0 || line >= s) continue;
            double off = across - line - 0.5;
            if (off < -0.35 || off > 0.35) continue;
            int c = (int) Math.round(along);
            if (c < 0 || c > s) continue;
            double d = along - c;
            double g = Math.exp(-d * d * inv2s2);
            resp[line * (s + 1) + c] += k < lnOn ? g : -g;
        }
        // the outer edges' typical response sets the scale
        double[] outer = new double[s];
        for (int r = 0; r < s; r++) outer[r] = 0.5 * (Math.abs(resp[r * (s + 1)]) + Math.abs(resp[r * (s + 1) + s]));
        Arrays.sort(outer);
        double amp = outer[s / 2];
        // too few events to tell a step from none: a response of n events varies by about √n, so a
        // read needs the typical outer edge well above that (true reads on the generator's passes,
        // noisy and 200 px/s included: ≥ 72; the one false read left on the real recordings: 4.2)
        if (amp < MIN_EDGE_RESPONSE) return null;
        // a boundary where brightness steps by +1 (black to white) along the motion gives OFF
        double sign = positive ? -1 : 1;
        boolean[] cells = new boolean[s * s];
        double total = 0;
        double[] cost = new double[2];
        double[] next = new double[2];
        byte[] from = new byte[2 * s];
        for (int r = 0; r < s; r++) {
            int base = r * (s + 1);
            for (int b = 0; b < 2; b++) {
                double e = sign * amp * (b - 1);
                double d = resp[base] - e;
                cost[b] = d * d;
            }
            for (int c = 1; c < s; c++) {
                for (int b = 0; b < 2; b++) {
                    double bestC = Double.MAX_VALUE;
                    int arg = 0;
                    for (int p = 0; p < 2; p++) {
                        double e = sign * amp * (b - p);
                        double d = resp[base + c] - e;
                        double cc = cost[p] + d * d;
                        if (cc < bestC) { bestC = cc; arg = p; }
                    }
                    next[b] = bestC;
                    from[c * 2 + b] = (byte) arg;
                }
                cost[0] = next[0];
                cost[1] = next[1];
            }
            int last = 0;
            double bestC = Double.MAX_VALUE;
            for (int b = 0; b < 2; b++) {
                double e = sign * amp * (1 - b);
                double d = resp[base + s] - e;
                double cc = cost[b] + d * d;
                if (cc < bestC) { bestC = cc; last = b; }
            }
            total += bestC;
            int b = last;
            for (int c = s - 1; c >= 0; c--) {
                int idx = rows ? r * s + c : c * s + r;
                cells[idx] = b == 1;
                if (c > 0) b = from[c * 2 + b];
            }
        }
        lastCost = total / (s * (s + 1) * amp * amp);
        lastAmp = amp;
        if (lastCost > maxCost) return null;
        return cells;
    }

    /** For tests: the segments of the last packet, ON then OFF, as x1, y1, x2, y2 each. */
    public List<float[]> lastSegments(boolean on) {
        List<float[]> l = new ArrayList<>();
        int n = on ? nOn : nOff;
        float[] s = on ? segOn : segOff;
        for (int k = 0; k < n; k++) l.add(Arrays.copyOfRange(s, 4 * k, 4 * k + 4));
        return l;
    }
}
