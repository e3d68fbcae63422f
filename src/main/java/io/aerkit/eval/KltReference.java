package io.aerkit.eval;

import io.aerkit.event.Frame;
import io.aerkit.marker.OpenCvNative;
import io.aerkit.track.FeatureDetector;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfFloat;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.Point;
import org.opencv.core.Size;
import org.opencv.core.TermCriteria;
import org.opencv.video.Video;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reference tracks from the APS frames, as Tedaldi et al. score their tracker on real recordings:
 * OpenCV's pyramidal Lucas-Kanade (window 21×21, 3 levels) from frame to frame, each reference
 * starting at its estimated track's first position on the first frame at or after its start (within
 * {@link #START_TOLERANCE_US}) and ending when LK loses it or it leaves the frame. Frames are fed in
 * time order ({@link #frame}); every step also records the motion blur it implies (the step's speed
 * times the frame's exposure), since LK on blurred frames is no reference.
 */
public final class KltReference {
    /** A track starts on a frame at most this long after its first row. */
    public static final long START_TOLERANCE_US = 1000;
    /** Median blur above this (px) makes the reference unreliable. */
    public static final double BLUR_LIMIT_PX = 1.0;

    private final Map<Integer, FeatureTrack> estimates;
    private final Map<Integer, List<double[]>> rows = new HashMap<>();
    private final Map<Integer, double[]> active = new LinkedHashMap<>();
    private final java.util.Set<Integer> started = new java.util.HashSet<>();
    private final List<Double> blur = new ArrayList<>();
    private Mat prev;
    private long prevUs;
    private int frames;

    public KltReference(Map<Integer, FeatureTrack> estimates) {
        OpenCvNative.load();
        this.estimates = estimates;
    }

    /** The next frame in time order. */
    public void frame(Frame f) {
        Mat gray = FeatureDetector.gray8(f);
        long t = f.timestampUs();
        frames++;
        if (prev != null && !active.isEmpty()) step(gray, f, t);
        for (FeatureTrack e : estimates.values()) {
            if (started.contains(e.id()) || e.firstUs() > t || t - e.firstUs() > START_TOLERANCE_US) continue;
            started.add(e.id());
            double x = e.x()[0];
            double y = e.y()[0];
            active.put(e.id(), new double[]{x, y});
            List<double[]> l = new ArrayList<>();
            l.add(new double[]{e.firstUs(), x, y, 0});
            rows.put(e.id(), l);
        }
        if (prev != null) prev.release();
        prev = gray;
        prevUs = t;
    }

    private void step(Mat gray, Frame f, long t) {
        List<Integer> ids = new ArrayList<>(active.keySet());
        Point[] pts = new Point[ids.size()];
        for (int k = 0; k < pts.length; k++) {
            double[] p = active.get(ids.get(k));
            pts[k] = new Point(p[0] - f.positionX(), p[1] - f.positionY());
        }
        MatOfPoint2f from = new MatOfPoint2f(pts);
        MatOfPoint2f to = new MatOfPoint2f();
        MatOfByte status = new MatOfByte();
        MatOfFloat err = new MatOfFloat();
        Video.calcOpticalFlowPyrLK(prev, gray, from, to, status, err, new Size(21, 21), 3,
                new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 30, 0.01));
        Point[] out = to.toArray();
        byte[] ok = status.toArray();
        double exposureS = (f.exposureEndUs() - f.exposureStartUs()) * 1e-6;
        double dtS = Math.max(1e-6, (t - prevUs) * 1e-6);
        for (int k = 0; k < ids.size(); k++) {
            int id = ids.get(k);
            double x = out[k].x + f.positionX();
            double y = out[k].y + f.positionY();
            if (ok[k] == 0 || out[k].x < 0 || out[k].y < 0 || out[k].x > f.width() - 1 || out[k].y > f.height() - 1) {
                active.remove(id);
                continue;
            }
            double[] p = active.get(id);
            blur.add(Math.hypot(x - p[0], y - p[1]) / dtS * exposureS);
            p[0] = x;
            p[1] = y;
            rows.get(id).add(new double[]{t, x, y, Double.NaN});
        }
    }

    /** id → reference track (θ unknown), for the estimates that started on a frame. */
    public Map<Integer, FeatureTrack> tracks() {
        Map<Integer, FeatureTrack> m = new LinkedHashMap<>();
        for (Map.Entry<Integer, List<double[]>> e : rows.entrySet()) m.put(e.getKey(), TracksFiles.track(e.getKey(), e.getValue(), false));
        return m;
    }

    public int frames() { return frames; }

    /** Median motion blur over all steps, px (NaN without steps). */
    public double medianBlurPx() {
        if (blur.isEmpty()) return Double.NaN;
        double[] v = blur.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return v[v.length / 2];
    }

    public double maxBlurPx() { return blur.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN); }

    /** True when the median blur is within {@link #BLUR_LIMIT_PX}. */
    public boolean reliable() { return !blur.isEmpty() && medianBlurPx() <= BLUR_LIMIT_PX; }
}
