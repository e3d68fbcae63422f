package io.aerkit.track;

import io.aerkit.event.Frame;
import io.aerkit.marker.OpenCvNative;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.Point;
import org.opencv.core.Size;
import org.opencv.core.TermCriteria;
import org.opencv.imgproc.Imgproc;

import java.util.ArrayList;
import java.util.List;

/**
 * Finds features on an APS frame with OpenCV, as Tedaldi et al. do: Harris corners (strongest
 * first, at least {@code minDistancePx} apart, refined to sub-pixel), the Canny edge map, and for
 * each corner the edge pixels of the square patch around it as its model point set. Coordinates
 * are sensor pixels with pixel centres at integers (a frame's ROI position is added).
 *
 * <p>Beyond the paper, each edge pixel is moved along its normal to the centroid of the
 * log-intensity gradient across the edge (within ±2 px, at most 1 px): an edge passing a pixel
 * fires events in equal steps of log intensity, so events fall about that centroid and not about
 * the pixel Canny picked. Without it the model sits a few tenths of a pixel off the events, on the
 * bright or dark side, and the registration carries that offset as an error along the corner's
 * bisector. Normals come from a Sobel gradient of the log image.
 */
public final class FeatureDetector {
    /** A corner and its patch's edge points (sub-pixel) with their unit normals (towards the brighter side). */
    public record Candidate(double x, double y, double[] xs, double[] ys, double[] nx, double[] ny) {
        public int size() { return xs.length; }
    }

    /** Detection settings (see the icp filter's parameters). */
    public record Settings(int patchSize, double harrisQuality, double minDistancePx, double cannyLow, double cannyHigh,
                           int minModelPoints, boolean subPixel) { }

    /** The 8-bit gray image of a frame (16-bit samples shifted down, colour averaged). */
    public static Mat gray8(Frame f) {
        OpenCvNative.load();
        int w = f.width();
        int h = f.height();
        byte[] g = new byte[w * h];
        if (f.channels() == 1 && f.bitsPerSample() == 8) {
            System.arraycopy(f.data8(), 0, g, 0, g.length);
        } else {
            int shift = f.bitsPerSample() == 16 ? 8 : 0;
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int v;
                    if (f.channels() == 1) v = f.sample(x, y, 0) >> shift;
                    else v = ((f.sample(x, y, 0) + f.sample(x, y, 1) + f.sample(x, y, 2)) / 3) >> shift;
                    g[y * w + x] = (byte) v;
                }
            }
        }
        Mat m = new Mat(h, w, CvType.CV_8UC1);
        m.put(0, 0, g);
        return m;
    }

    /**
     * Up to {@code max} candidates on {@code frame}, strongest first, none within
     * {@code minDistancePx} of the points in {@code avoidX/avoidY} (the features still tracked) and
     * each with at least {@code minModelPoints} edge pixels in its patch.
     */
    public static List<Candidate> detect(Frame frame, Settings s, int max, double[] avoidX, double[] avoidY, int avoid) {
        List<Candidate> out = new ArrayList<>();
        if (max <= 0) return out;
        Mat gray = gray8(frame);
        byte[] e = edgeMap(gray, s);
        MatOfPoint corners = new MatOfPoint();
        // ask for more than needed: some fall near tracked features or have too few edge pixels
        Imgproc.goodFeaturesToTrack(gray, corners, max + avoid + 16, s.harrisQuality(), s.minDistancePx(), new Mat(), 3, true, 0.04);
        Point[] pts = corners.toArray();
        if (pts.length > 0) {
            MatOfPoint2f sub = new MatOfPoint2f(pts);
            Imgproc.cornerSubPix(gray, sub, new Size(2, 2), new Size(-1, -1),
                    new TermCriteria(TermCriteria.EPS + TermCriteria.COUNT, 30, 0.01));
            pts = sub.toArray();
        }
        for (Point p : pts) {
            if (out.size() >= max) break;
            double cx = p.x + frame.positionX();
            double cy = p.y + frame.positionY();
            boolean near = false;
            for (int k = 0; k < avoid && !near; k++) near = Math.hypot(avoidX[k] - cx, avoidY[k] - cy) < s.minDistancePx();
            for (Candidate c : out) near |= Math.hypot(c.x() - cx, c.y() - cy) < s.minDistancePx();
            if (near) continue;
            Candidate c = patch(frame, e, gray, s, cx, cy);
            if (c != null) out.add(c);
        }
        gray.release();
        return out;
    }

    /**
     * The model of a given position (a seed): the edge pixels of the patch around (x, y) on the
     * frame, or null when fewer than {@code minModelPoints}.
     */
    public static Candidate at(Frame frame, Settings s, double x, double y) {
        Mat gray = gray8(frame);
        byte[] e = edgeMap(gray, s);
        Candidate c = patch(frame, e, gray, s, x, y);
        gray.release();
        return c;
    }

    private static byte[] edgeMap(Mat gray, Settings s) {
        Mat edges = new Mat();
        Imgproc.Canny(gray, edges, s.cannyLow(), s.cannyHigh());
        byte[] e = new byte[gray.rows() * gray.cols()];
        edges.get(0, 0, e);
        edges.release();
        return e;
    }

    /** The edge points of the patch around sensor position (x, y), or null when too few. */
    private static Candidate patch(Frame frame, byte[] e, Mat gray, Settings s, double x, double y) {
        int w = frame.width();
        int h = frame.height();
        int half = s.patchSize() / 2;
        int ix = (int) Math.round(x) - frame.positionX();
        int iy = (int) Math.round(y) - frame.positionY();
        int cap = s.patchSize() * s.patchSize();
        double[] bx = new double[cap];
        double[] by = new double[cap];
        double[] bnx = new double[cap];
        double[] bny = new double[cap];
        float[] logImage = null;
        int n = 0;
        for (int yy = Math.max(0, iy - half); yy <= Math.min(h - 1, iy + half); yy++) {
            for (int xx = Math.max(0, ix - half); xx <= Math.min(w - 1, ix + half); xx++) {
                if (e[yy * w + xx] == 0) continue;
                if (logImage == null) logImage = logImage(gray);
                double gx = 0;
                double gy = 0;
                if (xx > 0 && yy > 0 && xx < w - 1 && yy < h - 1) {
                    gx = (at(logImage, w, xx + 1, yy - 1) + 2 * at(logImage, w, xx + 1, yy) + at(logImage, w, xx + 1, yy + 1))
                            - (at(logImage, w, xx - 1, yy - 1) + 2 * at(logImage, w, xx - 1, yy) + at(logImage, w, xx - 1, yy + 1));
                    gy = (at(logImage, w, xx - 1, yy + 1) + 2 * at(logImage, w, xx, yy + 1) + at(logImage, w, xx + 1, yy + 1))
                            - (at(logImage, w, xx - 1, yy - 1) + 2 * at(logImage, w, xx, yy - 1) + at(logImage, w, xx + 1, yy - 1));
                }
                double g = Math.hypot(gx, gy);
                double nx = g > 0 ? gx / g : 0;
                double ny = g > 0 ? gy / g : 0;
                double shift = g > 0 && s.subPixel() ? centroidShift(logImage, w, h, xx, yy, nx, ny) : 0;
                bx[n] = xx + shift * nx + frame.positionX();
                by[n] = yy + shift * ny + frame.positionY();
                bnx[n] = nx;
                bny[n] = ny;
                n++;
            }
        }
        if (n < s.minModelPoints()) return null;
        return new Candidate(x, y, java.util.Arrays.copyOf(bx, n), java.util.Arrays.copyOf(by, n),
                java.util.Arrays.copyOf(bnx, n), java.util.Arrays.copyOf(bny, n));
    }

    private static float[] logImage(Mat gray) {
        int w = gray.cols();
        int h = gray.rows();
        byte[] g = new byte[w * h];
        gray.get(0, 0, g);
        float[] l = new float[w * h];
        for (int i = 0; i < l.length; i++) l[i] = (float) Math.log(1 + (g[i] & 0xFF));
        return l;
    }

    private static double at(float[] img, int w, int x, int y) { return img[y * w + x]; }

    private static double bilinear(float[] img, int w, int h, double x, double y) {
        x = Math.max(0, Math.min(w - 1.000001, x));
        y = Math.max(0, Math.min(h - 1.000001, y));
        int x0 = (int) x;
        int y0 = (int) y;
        double fx = x - x0;
        double fy = y - y0;
        double a = img[y0 * w + x0] * (1 - fx) + img[y0 * w + x0 + 1] * fx;
        double b = img[(y0 + 1) * w + x0] * (1 - fx) + img[(y0 + 1) * w + x0 + 1] * fx;
        return a * (1 - fy) + b * fy;
    }

    /** Offset along the normal of the centroid of |dL/ds| over s in [-2, 2], clamped to ±1 px. */
    private static double centroidShift(float[] img, int w, int h, int x, int y, double nx, double ny) {
        double step = 0.25;
        double prev = bilinear(img, w, h, x - 2 * nx, y - 2 * ny);
        double sum = 0;
        double moment = 0;
        for (double sPos = -2 + step; sPos <= 2 + 1e-9; sPos += step) {
            double v = bilinear(img, w, h, x + sPos * nx, y + sPos * ny);
            double d = Math.abs(v - prev);
            sum += d;
            moment += d * (sPos - step / 2);
            prev = v;
        }
        if (sum <= 0) return 0;
        return Math.max(-1, Math.min(1, moment / sum));
    }
}
