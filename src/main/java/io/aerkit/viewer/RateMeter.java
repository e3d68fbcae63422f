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
            double speed = speed(st.eventsIn(), st.nanos());
            stats.add(new Snapshot.StageStat(st.label(), st.enabled(), st.eventsIn(), st.eventsOut(), mark[1], speed));
        }
        if (deltaUs > 0) {
            inputRate = events * 1e6 / deltaUs;
            events = 0;
            markUs = nowUs;
        }
        return List.copyOf(stats);
    }

    /**
     * A stage's speed measured over less processing time than this is not shown (0): the
     * counters restart at every seek, and the first events after one run before the JIT has
     * compiled the filter (a screenshot of grasp at 0.3 s showed elised "runs at 193.4 k" ev/s,
     * a recording `bench filter elised` runs at about 2 M events/s).
     */
    static final long MIN_MEASURED_NANOS = 200_000_000L;

    /** Events per second of processing, or 0 when measured over less than MIN_MEASURED_NANOS. */
    static double speed(long eventsIn, long nanos) {
        return nanos >= MIN_MEASURED_NANOS ? eventsIn / (nanos / 1e9) : 0;
    }
}
