package io.aerkit.lines;

import io.aerkit.event.DropCounts;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/** What the three lines filters' states share: the drop counts (kept across a restore, as across packets). */
final class FilterState {
    private FilterState() { }

    static void saveDrops(StateWriter out, DropCounts drops) {
        out.i32(drops.asMap().size());
        drops.asMap().forEach((reason, n) -> out.string(reason).i64(n));
    }

    static void restoreDrops(StateReader in, DropCounts drops) {
        int n = in.i32();
        if (n < 0) throw new IllegalStateException("negative number of drop reasons " + n);
        drops.clear();
        for (int i = 0; i < n; i++) {
            String reason = in.string();
            drops.add(reason, in.i64());
        }
    }

    /**
     * The state of a filter built on a detector and a snapshot clock ({@code elised},
     * {@code support-regions}): a tag with the filter's name, the detector, the clock and the drops.
     */
    static void saveDetector(String name, ElisedDetector detector, SnapshotFeeder feeder, DropCounts drops, StateWriter out) {
        if (detector == null) throw new IllegalStateException(name + " was not initialised with a sensor geometry");
        out.tag(name + " 1");
        detector.saveState(out);
        feeder.saveState(out);
        saveDrops(out, drops);
    }

    /** Reads what {@link #saveDetector} wrote; on an IllegalStateException (another sensor, buffer size or filter) runs {@code reset}. */
    static void restoreDetector(String name, ElisedDetector detector, SnapshotFeeder feeder, DropCounts drops, StateReader in,
                                Runnable reset) {
        if (detector == null) throw new IllegalStateException(name + " was not initialised with a sensor geometry");
        try {
            in.expectTag(name + " 1");
            detector.restoreState(in);
            feeder.restoreState(in);
            restoreDrops(in, drops);
        } catch (RuntimeException e) {
            reset.run();
            throw e;
        }
    }
}
