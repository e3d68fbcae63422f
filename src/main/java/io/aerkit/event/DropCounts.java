package io.aerkit.event;

import java.util.Collections;
import java.util.Map;
import java.util.TreeMap;

/** Counts of records a reader (or filter) discarded, by reason (e.g. "out_of_order", "outside_sensor"). */
public final class DropCounts {
    private final Map<String, Long> counts = new TreeMap<>();

    public void add(String reason, long n) {
        if (n != 0) counts.merge(reason, n, Long::sum);
    }

    public void increment(String reason) { add(reason, 1); }

    /** Adds every count of {@code other}. */
    public void addAll(DropCounts other) {
        for (Map.Entry<String, Long> e : other.counts.entrySet()) add(e.getKey(), e.getValue());
    }

    public void clear() { counts.clear(); }

    public long get(String reason) { return counts.getOrDefault(reason, 0L); }

    public long total() {
        long s = 0;
        for (long v : counts.values()) s += v;
        return s;
    }

    public Map<String, Long> asMap() { return Collections.unmodifiableMap(counts); }

    @Override
    public String toString() { return counts.toString(); }
}
