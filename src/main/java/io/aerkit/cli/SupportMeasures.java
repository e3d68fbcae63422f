package io.aerkit.cli;

import io.aerkit.eval.SegmentSupport;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.ResultKind;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The support measure ({@link SegmentSupport}) of every stage that emits line segments, for
 * summary.json: the stage's snapshots against the chain's output events (an analyser such as
 * {@code elised} passes every event it saw, so these are the events it analysed: a filter before
 * it, such as {@code hotpixel}, has already removed what it removes).
 */
public final class SupportMeasures {
    private final Map<String, SegmentSupport> byStage = new LinkedHashMap<>();

    public SupportMeasures(FilterChain chain, SensorGeometry g) {
        for (FilterChain.Stage s : chain.stages()) {
            for (ResultKind<?> k : s.filter().results().kinds()) {
                if (k != SegmentSnapshot.KIND) continue;
                SegmentSupport m = new SegmentSupport(g.width(), g.height());
                byStage.put(s.label(), m);
                s.filter().results().subscribe(SegmentSnapshot.KIND, m::addSnapshot);
            }
        }
    }

    public boolean isEmpty() { return byStage.isEmpty(); }

    /** The chain's output events of one packet (after the stages published their snapshots for it). */
    public void events(EventPacket p) {
        for (SegmentSupport m : byStage.values()) m.addEvents(p);
    }

    /** Writes every stage's measure (see {@link SegmentSupport#saveState}). */
    public void saveState(io.aerkit.pipeline.StateWriter w) {
        w.i32(byStage.size());
        byStage.forEach((label, m) -> {
            w.string(label);
            m.saveState(w);
        });
    }

    /** Restores what {@link #saveState} wrote, into the measures of the same chain. */
    public void restoreState(io.aerkit.pipeline.StateReader r) {
        int n = r.i32();
        if (n != byStage.size()) throw new IllegalStateException("support measures state of " + n + " stages, this chain has " + byStage.size());
        for (int i = 0; i < n; i++) {
            String label = r.string();
            SegmentSupport m = byStage.get(label);
            if (m == null) throw new IllegalStateException("support measures state of stage " + label + ", which this chain lacks");
            m.restoreState(r);
        }
    }

    /** stage label → the measure's report, after scoring what is pending. */
    public Map<String, Object> finish() {
        Map<String, Object> r = new LinkedHashMap<>();
        for (Map.Entry<String, SegmentSupport> e : byStage.entrySet()) {
            e.getValue().finish();
            r.put(e.getKey(), e.getValue().report());
        }
        return r;
    }
}
