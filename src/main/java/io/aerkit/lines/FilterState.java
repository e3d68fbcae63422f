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
}
