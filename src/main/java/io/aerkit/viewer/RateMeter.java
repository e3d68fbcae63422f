package io.aerkit.viewer;

import io.aerkit.pipeline.FilterChain;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Event rates for the status bar, per second of recording time: the chain's input and each
 * stage's output since the last measurement. Rates stay at their last value while the recording
 * time does not advance (paused). Used by the playback thread only.
 */
final class RateMeter {
    private long events;
    private long markUs;
    private double inputRate;
    /** Per stage label: events out at the last mark, and the last output rate. */
    private final Map<String, double[]> stages = new HashMap<>();

    /** Starts over at recording time {@code nowUs} (open, seek). */
    void restart(long nowUs) {
        events = 0;
        markUs = nowUs;
        inputRate = 0;
        stages.clear();
    }

    void countInput(int n) { events += n; }

    double inputRate() { return inputRate; }

    /** Measures up to {@code nowUs} and returns every stage's counters and rates, in chain order. */
    List<Snapshot.StageStat> measure(FilterChain chain, long nowUs) {
        long deltaUs = nowUs - markUs;
        List<Snapshot.StageStat> stats = new ArrayList<>();
        for (FilterChain.Stage st : chain.stages()) {
            double[] mark = stages.computeIfAbsent(st.label(), k -> new double[]{st.eventsOut(), 0});
            if (deltaUs > 0) {
                mark[1] = (st.eventsOut() - mark[0]) * 1e6 / deltaUs;
                mark[0] = st.eventsOut();
            }
            double speed = st.nanos() > 0 ? st.eventsIn() / (st.nanos() / 1e9) : 0;
            stats.add(new Snapshot.StageStat(st.label(), st.enabled(), st.eventsIn(), st.eventsOut(), mark[1], speed));
        }
        if (deltaUs > 0) {
            inputRate = events * 1e6 / deltaUs;
            events = 0;
            markUs = nowUs;
        }
        return List.copyOf(stats);
    }
}
