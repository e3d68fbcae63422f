package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;

import java.util.Arrays;

/**
 * Drives a filter over a {@link ConformanceStream} for the conformance checks and records what it
 * did: the events passed, every result as a line "kind@time" and its rows, the result times and
 * how many results wrote at least one row. A run may be fed in pieces and may switch to another
 * filter instance between them ({@link #attach}), so a run interrupted by a state transfer is
 * recorded as one.
 */
final class FilterRunner {
    private EventFilter filter;
    private final StringBuilder rows = new StringBuilder();
    private long[] times = new long[64];
    private int results;
    private int nonEmpty;
    private final EventPacket passed = new EventPacket(1024);

    FilterRunner(EventFilter f) { attach(f); }

    /** Freshly created filter, with {@code from}'s parameter values copied before it is initialised for {@code g}. */
    static <F extends EventFilter> F fresh(java.util.function.Supplier<F> factory, EventFilter from, SensorGeometry g) {
        F f = factory.get();
        if (from != null) copyParameters(from, f);
        ConformanceStream.initialize(f, g);
        return f;
    }

    static void copyParameters(EventFilter from, EventFilter to) {
        for (Parameter p : from.parameters().list()) to.parameters().set(p.name(), p.valueAsString());
    }

    EventFilter filter() { return filter; }

    /** From now on records {@code f} (and no longer the previous filter). */
    FilterRunner attach(EventFilter f) {
        if (filter != null) filter.results().unsubscribeAll();
        filter = f;
        f.results().unsubscribeAll();
        for (ResultKind<?> k : f.results().kinds()) subscribe(f, k);
        return this;
    }

    private <R extends Result> void subscribe(EventFilter f, ResultKind<R> k) {
        f.results().subscribe(k, r -> {
            rows.append(k.name()).append('@').append(r.timeUs()).append('\n');
            int start = rows.length();
            k.appendRows(r, rows);
            if (rows.length() > start) nonEmpty++;
            if (results == times.length) times = Arrays.copyOf(times, 2 * results);
            times[results++] = r.timeUs();
        });
    }

    /**
     * Feeds events {@code [from, to)} in packets of the given sizes (cycled), cut also where a frame or
     * IMU sample comes, which go to the filter if it wants them; those placed at {@code to} wait for
     * the next piece, except at the end of the stream.
     */
    FilterRunner feed(ConformanceStream s, int from, int to, int[] packetSizes) {
        EventPacket ev = s.events();
        int n = ev.size();
        boolean last = to == n;
        int[] fp = s.framePos();
        int[] ip = s.imuPos();
        boolean frames = filter.wantsFrames();
        boolean imu = filter.wantsImu();
        int fi = 0;
        while (fi < fp.length && fp[fi] < from) fi++;
        int ii = 0;
        while (ii < ip.length && ip[ii] < from) ii++;
        int pos = from;
        int c = 0;
        while (true) {
            boolean hasF = frames && fi < fp.length && (fp[fi] < to || last);
            boolean hasI = imu && ii < ip.length && (ip[ii] < to || last);
            int limit = to;
            if (hasF) limit = Math.min(limit, fp[fi]);
            if (hasI) limit = Math.min(limit, ip[ii]);
            while (pos < limit) {
                int len = Math.min(limit - pos, Math.max(1, packetSizes[c++ % packetSizes.length]));
                passed.addAll(filter.filterPacket(ev.slice(pos, pos + len)));
                pos += len;
            }
            if (!hasF && !hasI) break;
            boolean frameFirst = hasF && (!hasI || fp[fi] < ip[ii]
                    || (fp[fi] == ip[ii] && s.frames().get(fi).timestampUs() <= s.imu().t(ii)));
            if (frameFirst) filter.acceptFrame(s.frames().get(fi++));
            else filter.acceptImu(s.imu(), ii++);
        }
        return this;
    }

    /** Feeds the whole stream, then {@code finish}. */
    FilterRunner all(ConformanceStream s, int[] packetSizes) {
        return feed(s, 0, s.size(), packetSizes).finish();
    }

    /** Ends the stream ({@link EventFilter#finish}) and stops listening. */
    FilterRunner finish() {
        filter.finish();
        filter.results().unsubscribeAll();
        return this;
    }

    EventPacket passed() { return passed; }
    String rows() { return rows.toString(); }
    int results() { return results; }
    /** Results that wrote at least one row (a snapshot with something in it). */
    int nonEmptyResults() { return nonEmpty; }
    long resultTime(int i) { return times[i]; }

    FilterConformance.Run toRun() { return new FilterConformance.Run(passed.copy(), rows()); }
}
