package io.aerkit.eval;

import io.aerkit.event.SensorGeometry;
import io.aerkit.sim.MotionTruth;
import io.aerkit.sim.RigidMotion;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Scores feature tracks against reference tracks, the way the field does:
 * <ul>
 * <li>rpg_feature_tracking_analysis (Gehrig et al.): the estimate, interpolated linearly at the
 * reference's times, is cut at its first error above {@link #CUT_PX}; the <em>tracking error</em> is
 * the mean of the errors before the cut, pooled over all tracks; the <em>feature age</em> is the
 * time from the first sample to the last before the cut, here also relative to the duration of the
 * reference track (the time the feature stays in view);</li>
 * <li>the CVPR 2023 benchmark (Messikommer et al., uzh-rpg/deep_ev_tracker {@code benchmark.py}): for
 * each threshold 1…31 px, the relative feature age of every track as that code computes it (the
 * estimate held at its last position after it ends; the age ends one sample before the sample
 * preceding the first error above the threshold; 0 when that is the first), the inlier ratio (tracks
 * with an age above 0) and the mean age of those; reported are the mean age over the thresholds and
 * the <em>expected feature age</em>, the mean over the thresholds of inlier ratio × age.</li>
 * </ul>
 * Orientation errors (when both tracks carry θ) are the rotation since the track's start against
 * the reference's.
 */
public final class TracksEvaluator {
    /** rpg_feature_tracking_analysis cuts a track at its first error above this. */
    public static final double CUT_PX = 10;

    private final List<Map<String, Object>> perTrack = new ArrayList<>();
    private double errSum;
    private long errCount;
    private double angSum;
    private long angCount;
    private double maxErr;
    private int tracks;
    private int unmatched;
    private double relAgeSum;
    private double relAgeMin = Double.POSITIVE_INFINITY;
    private int kept99;
    private final double[][] faRel = new double[31][];
    private final List<double[]> faRows = new ArrayList<>();

    /**
     * The true track of a starting point under a scene's rigid motion, sampled every {@code stepUs}
     * from {@code t0} while the point stays on the sensor ([−½, w−½] × [−½, h−½]) and before
     * {@code endUs}; θ is the rotation since {@code t0}.
     */
    public static FeatureTrack trueTrack(int id, long t0, double x0, double y0, MotionTruth truth, SensorGeometry g,
                                         long endUs, long stepUs) {
        RigidMotion m0 = truth.motionAt(t0);
        double c = Math.cos(-m0.angleRad());
        double s = Math.sin(-m0.angleRad());
        double qx = c * (x0 - m0.txPx()) - s * (y0 - m0.tyPx());
        double qy = s * (x0 - m0.txPx()) + c * (y0 - m0.tyPx());
        List<long[]> ts = new ArrayList<>();
        List<double[]> ps = new ArrayList<>();
        for (long t = t0; t <= endUs; t += stepUs) {
            RigidMotion m = truth.motionAt(t);
            double x = m.applyX(qx, qy);
            double y = m.applyY(qx, qy);
            if (x < -0.5 || y < -0.5 || x > g.width() - 0.5 || y > g.height() - 0.5) break;
            ts.add(new long[]{t});
            ps.add(new double[]{x, y, m.angleRad() - m0.angleRad()});
        }
        int n = ts.size();
        long[] tt = new long[n];
        double[] xs = new double[n];
        double[] ys = new double[n];
        double[] th = new double[n];
        for (int k = 0; k < n; k++) {
            tt[k] = ts.get(k)[0];
            xs[k] = ps.get(k)[0];
            ys[k] = ps.get(k)[1];
            th[k] = ps.get(k)[2];
        }
        return new FeatureTrack(id, tt, xs, ys, th);
    }

    /** Scores one estimated track against its reference (sampled at the times to compare at). */
    public void add(FeatureTrack est, FeatureTrack ref) {
        if (ref == null || ref.size() < 2) {
            unmatched++;
            return;
        }
        tracks++;
        double[] p = new double[3];
        long t0 = ref.firstUs();
        double duration = ref.lastUs() - t0;
        int n = ref.size();
        double[] err = new double[n];
        for (int k = 0; k < n; k++) {
            est.at(ref.tUs()[k], p);
            err[k] = Math.hypot(p[0] - ref.x()[k], p[1] - ref.y()[k]);
        }
        // rpg: compared where the estimate exists, cut at the first error above 10 px
        long last = Math.min(est.lastUs(), ref.lastUs());
        double sum = 0;
        int cnt = 0;
        long lastOk = t0;
        double worst = 0;
        double ang = 0;
        int angN = 0;
        boolean theta = est.hasTheta() && ref.hasTheta();
        for (int k = 1; k < n && ref.tUs()[k] <= last; k++) {
            if (err[k] > CUT_PX) break;
            sum += err[k];
            cnt++;
            worst = Math.max(worst, err[k]);
            lastOk = ref.tUs()[k];
            if (theta) {
                est.at(ref.tUs()[k], p);
                ang += Math.abs(Math.toDegrees(wrap(p[2] - ref.theta()[k])));
                angN++;
            }
        }
        errSum += sum;
        errCount += cnt;
        angSum += ang;
        angCount += angN;
        maxErr = Math.max(maxErr, worst);
        double rel = (lastOk - t0) / duration;
        relAgeSum += rel;
        relAgeMin = Math.min(relAgeMin, rel);
        if (rel >= 0.99) kept99++;
        // CVPR 2023: the estimate held after its end (err[] already is), thresholds 1..31
        double[] row = new double[31];
        for (int th = 1; th <= 31; th++) {
            int first = -1;
            for (int k = 1; k < n; k++) {
                if (err[k] > th) { first = k - 1; break; } // index into the errors without the first sample
            }
            int idxEnd;
            if (first < 0) idxEnd = n - 1;
            else idxEnd = first > 1 ? first - 1 : 0;
            row[th - 1] = idxEnd == 0 ? 0 : (ref.tUs()[idxEnd] - t0) / duration;
        }
        faRows.add(row);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("id", est.id());
        m.put("t0_us", t0);
        m.put("in_view_us", (long) duration);
        m.put("age_us", lastOk - t0);
        m.put("relative_age", rel);
        m.put("mean_error_px", cnt > 0 ? sum / cnt : Double.NaN);
        m.put("max_error_px", worst);
        if (theta) m.put("mean_orientation_error_deg", angN > 0 ? ang / angN : Double.NaN);
        perTrack.add(m);
    }

    private static double wrap(double a) {
        while (a > Math.PI) a -= 2 * Math.PI;
        while (a <= -Math.PI) a += 2 * Math.PI;
        return a;
    }

    public int tracks() { return tracks; }
    /** One map per scored track (id, t0_us, in_view_us, age_us, relative_age, errors). */
    public List<Map<String, Object>> perTrack() { return perTrack; }
    public double meanErrorPx() { return errCount > 0 ? errSum / errCount : Double.NaN; }
    public double maxErrorPx() { return maxErr; }
    public double meanOrientationErrorDeg() { return angCount > 0 ? angSum / angCount : Double.NaN; }
    public double meanRelativeAge() { return tracks > 0 ? relAgeSum / tracks : Double.NaN; }
    public double minRelativeAge() { return tracks > 0 ? relAgeMin : Double.NaN; }
    /** Tracks followed for at least 99 % of the time they stay in view. */
    public int keptAtLeast99() { return kept99; }

    /** CVPR 2023: mean over thresholds 1…31 px of the mean relative age of the tracks with age > 0. */
    public double featureAge() { return cvpr()[0]; }

    /** CVPR 2023: mean over thresholds of inlier ratio × that age. */
    public double expectedFeatureAge() { return cvpr()[1]; }

    private double[] cvpr() {
        int n = faRows.size();
        if (n == 0) return new double[]{Double.NaN, Double.NaN};
        double fa = 0;
        double efa = 0;
        for (int th = 0; th < 31; th++) {
            int nz = 0;
            double s = 0;
            for (double[] r : faRows) if (r[th] > 0) { nz++; s += r[th]; }
            double mean = nz > 0 ? s / nz : 0;
            double ratio = (double) nz / n;
            fa += mean;
            efa += ratio * mean;
        }
        return new double[]{fa / 31, efa / 31};
    }

    /** The figures as a map (for JSON). */
    public Map<String, Object> report() {
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("tracks", tracks);
        r.put("tracks_without_reference", unmatched);
        r.put("mean_error_px", meanErrorPx());
        r.put("max_error_px", maxErr);
        r.put("mean_orientation_error_deg", meanOrientationErrorDeg());
        r.put("mean_relative_age", meanRelativeAge());
        r.put("min_relative_age", minRelativeAge());
        r.put("tracks_kept_99", kept99);
        r.put("feature_age_1_31", featureAge());
        r.put("expected_feature_age", expectedFeatureAge());
        r.put("per_track", perTrack);
        return r;
    }
}
