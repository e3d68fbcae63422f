package io.aerkit.viewer;

import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import io.aerkit.pipeline.Results;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The latest results of every stage and kind, plus a short history for trails. The viewer knows no
 * filter: it subscribes to every kind a filter declares and lets each result draw itself. Results
 * are kept by reference (they are immutable by convention) and drawn into {@link DisplayList}s
 * only when a snapshot is made, so a filter publishing at a high rate costs one store per result.
 *
 * <p>Used by the playback thread only (filters publish on the thread that runs them).
 */
final class ResultStore {
    /** How many past results a point-like kind keeps for its trail. */
    static final int TRAIL = 48;

    /** One stage's results of one kind: a ring of the last {@link #TRAIL}. */
    private static final class Track {
        final Result[] ring = new Result[TRAIL];
        int next;
        int count;

        void add(Result r) {
            ring[next] = r;
            next = (next + 1) % TRAIL;
            if (count < TRAIL) count++;
        }

        Result latest() { return count == 0 ? null : ring[(next - 1 + TRAIL) % TRAIL]; }

        /** The i-th newest result, 0 = latest. */
        Result back(int i) { return ring[((next - 1 - i) % TRAIL + TRAIL) % TRAIL]; }
    }

    private final Map<String, Track> tracks = new LinkedHashMap<>();

    /** Subscribes to every result kind of every stage (call after the chain changed). */
    void attach(FilterChain chain) {
        for (FilterChain.Stage s : chain.stages()) {
            Results rs = s.filter().results();
            rs.unsubscribeAll();
            for (ResultKind<?> k : rs.kinds()) subscribe(rs, k, s.label() + "/" + k.name());
        }
        List<String> keep = new ArrayList<>();
        for (FilterChain.Stage s : chain.stages()) keep.add(s.label() + "/");
        tracks.keySet().removeIf(key -> keep.stream().noneMatch(key::startsWith));
    }

    private <R extends Result> void subscribe(Results rs, ResultKind<R> kind, String key) {
        rs.subscribe(kind, r -> tracks.computeIfAbsent(key, k -> new Track()).add(r));
    }

    void clear() { tracks.clear(); }

    /** Forgets the results of one stage (its filter was reset). */
    void clearStage(String label) { tracks.keySet().removeIf(k -> k.startsWith(label + "/")); }

    /**
     * Drawing data for a snapshot at {@code nowUs}: the latest result of each stage and kind, and
     * for point-like kinds the predecessors younger than {@code trailUs}, oldest first and fading.
     */
    List<Overlay> overlays(long nowUs, long trailUs, java.util.Set<String> disabledStages, int sensorWidth, int sensorHeight) {
        List<Overlay> out = new ArrayList<>();
        for (Map.Entry<String, Track> e : tracks.entrySet()) {
            String stage = e.getKey().substring(0, e.getKey().indexOf('/'));
            if (disabledStages.contains(stage)) continue;
            Track t = e.getValue();
            Result latest = t.latest();
            if (latest == null) continue;
            DisplayList d = new DisplayList();
            latest.draw(d);
            if (d.isPointLike(sensorWidth, sensorHeight)) {
                for (int i = t.count - 1; i >= 1; i--) {
                    Result r = t.back(i);
                    long age = nowUs - r.timeUs();
                    if (age < 0 || age > trailUs) continue;
                    DisplayList old = new DisplayList();
                    r.draw(old);
                    out.add(new Overlay(old, 0.15f + 0.6f * (1f - (float) age / Math.max(1, trailUs))));
                }
            }
            out.add(new Overlay(d, 1f));
        }
        return out;
    }

    /** A recorded drawing and the opacity to replay it with. */
    record Overlay(DisplayList drawing, float alpha) { }
}
