package io.aerkit.lines;

import io.aerkit.event.DropCounts;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/** What the state of {@code elised} and {@code support-regions} shares: the detector, the snapshot clock and the drop counts (kept across a restore, as across packets). */
final class FilterState {
    private FilterState() { }

    /**
     * The state of a filter built on a detector and a snapshot clock ({@code elised},
     * {@code support-regions}): a tag with the filter's name, the detector, the clock and the drops.
     */
    static void saveDetector(String name, ElisedDetector detector, SnapshotFeeder feeder, DropCounts drops, StateWriter out) {
        if (detector == null) throw new IllegalStateException(name + " was not initialised with a sensor geometry");
        out.tag(name + " 1");
        detector.saveState(out);
        feeder.saveState(out);
        out.dropCounts(drops);
    }

    /** Reads what {@link #saveDetector} wrote; on an IllegalStateException (another sensor, buffer size or filter) runs {@code reset}. */
    static void restoreDetector(String name, ElisedDetector detector, SnapshotFeeder feeder, DropCounts drops, StateReader in,
                                Runnable reset) {
        if (detector == null) throw new IllegalStateException(name + " was not initialised with a sensor geometry");
        try {
            in.expectTag(name + " 1");
            detector.restoreState(in);
            feeder.restoreState(in);
            in.dropCounts(drops);
        } catch (RuntimeException e) {
            reset.run();
            throw e;
        }
    }
}
