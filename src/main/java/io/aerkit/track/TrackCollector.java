package io.aerkit.track;

import io.aerkit.pipeline.ResultListener;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Gathers published {@link TrackUpdates} into one list of updates per feature id (t_us, x, y, θ per
 * row), for evaluation in memory; the same rows a tracks_pose.csv would hold.
 */
public final class TrackCollector implements ResultListener<TrackUpdates> {
    private final Map<Integer, List<double[]>> rows = new TreeMap<>();

    @Override
    public void onResult(TrackUpdates u) {
        for (int i = 0; i < u.size(); i++) {
            rows.computeIfAbsent(u.id(i), k -> new ArrayList<>()).add(new double[]{u.tUs(i), u.x(i), u.y(i), u.theta(i)});
        }
    }

    /** id → rows (t_us, x, y, θ), in time order; at repeated times the later row wins. */
    public Map<Integer, List<double[]>> rows() {
        Map<Integer, List<double[]>> out = new LinkedHashMap<>();
        for (Map.Entry<Integer, List<double[]>> e : rows.entrySet()) {
            List<double[]> l = new ArrayList<>();
            for (double[] r : e.getValue()) {
                if (!l.isEmpty() && l.get(l.size() - 1)[0] == r[0]) l.remove(l.size() - 1);
                l.add(r);
            }
            out.put(e.getKey(), l);
        }
        return out;
    }
}
