package io.aerkit.track;

import io.aerkit.pipeline.Results;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;
import java.util.List;

/**
 * The feature updates of the current publishing period, in reused arrays, and their publication as
 * the two {@link TrackUpdates} kinds (tracks.txt and tracks_pose.csv) with the live features and
 * their trails. Shared by the trackers, so that their output is the same.
 */
final class TrackBuffer {
    private int n;
    private int[] ids = new int[256];
    private long[] t = new long[256];
    private double[] xyTheta = new double[768];

    void clear() { n = 0; }

    int size() { return n; }

    void add(int id, long tUs, double x, double y, double theta) {
        if (n == ids.length) {
            ids = Arrays.copyOf(ids, 2 * n);
            t = Arrays.copyOf(t, 2 * n);
            xyTheta = Arrays.copyOf(xyTheta, 6 * n);
        }
        ids[n] = id;
        t[n] = tUs;
        xyTheta[3 * n] = x;
        xyTheta[3 * n + 1] = y;
        xyTheta[3 * n + 2] = theta;
        n++;
    }

    void add(TrackedFeature f, long tUs) { add(f.id(), tUs, f.x(), f.y(), f.theta()); }

    /**
     * Publishes the pending updates (when there are any and someone listens), stamped with the time
     * of the latest, with the live features {@code fs} drawn as squares of side {@code patchSize};
     * then clears them.
     */
    void publish(Results results, List<? extends TrackedFeature> fs, int patchSize) {
        boolean a = results.hasListeners(TrackUpdates.KIND);
        boolean b = results.hasListeners(TrackUpdates.POSE_KIND);
        if ((a || b) && n > 0) {
            TrackUpdates u = build(t[n - 1], fs, patchSize);
            if (a) results.publish(TrackUpdates.KIND, u);
            if (b) results.publish(TrackUpdates.POSE_KIND, u.poses());
        }
        n = 0;
    }

    private TrackUpdates build(long tUs, List<? extends TrackedFeature> fs, int patchSize) {
        int m = fs.size();
        int[] fid = new int[m];
        double[] fxy = new double[3 * m];
        int[] start = new int[m + 1];
        float[] trails = new float[2 * Trail.SIZE * m];
        float[] one = new float[2 * Trail.SIZE];
        for (int k = 0; k < m; k++) {
            TrackedFeature f = fs.get(k);
            fid[k] = f.id();
            fxy[3 * k] = f.x();
            fxy[3 * k + 1] = f.y();
            fxy[3 * k + 2] = f.theta();
            int c = f.trail(one);
            System.arraycopy(one, 0, trails, 2 * start[k], 2 * c);
            start[k + 1] = start[k] + c;
        }
        return new TrackUpdates(tUs, n, ids, t, xyTheta, m, fid, fxy, patchSize, start, trails);
    }

    void save(StateWriter out) {
        out.ints(ids, 0, n).longs(t, 0, n).doubles(xyTheta, 0, 3 * n);
    }

    void restore(StateReader in) {
        ids = in.intArray();
        t = in.longArray();
        xyTheta = in.doubleArray();
        n = ids.length;
        if (ids.length == 0) {
            ids = new int[256];
            t = new long[256];
            xyTheta = new double[768];
        }
    }
}
