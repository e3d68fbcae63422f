package io.aerkit.segment;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The segment filter's saved state on a stream where every prior acts: the conformance suite's
 * random streams have no tracked objects, so their windows set no silhouette and no depth order.
 */
class SegmentStateTest {
    /**
     * A filter restored, after every packet, into a fresh instance from the state the previous one
     * saved goes on exactly as one never interrupted: the same labels in every window.
     * Scattered blobs seed 4 over 0.9 s: blob 3 is set in front of blob 2 at the end of window 5,
     * and the order and the silhouettes act in its windows 6–8 (docs/segmentation.md). With the
     * depth order left out of the state (a fresh instance's empty order after each restore) the
     * labels differ from window 6 on (checked: "window 6's labels ... differ"), so this test fails.
     */
    @Test
    void aFilterRestoredAfterEveryPacketGoesOnAsOneNeverInterrupted() {
        Simulator sim = new Simulator(Scenes.create("scattered-blobs"));
        sim.parameters().set("seed", "4");
        sim.start(null, 900_000);
        EventPacket all = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        List<SegmentLabels> plain = run(all, sim.geometry(), false);
        List<SegmentLabels> restored = run(all, sim.geometry(), true);
        assertTrue(plain.size() >= 9, "windows: " + plain.size());
        assertEquals(plain.size(), restored.size(), "windows");
        for (int w = 0; w < plain.size(); w++) {
            int[] p = new int[plain.get(w).size()];
            int[] r = new int[restored.get(w).size()];
            for (int e = 0; e < p.length; e++) p[e] = plain.get(w).label(e);
            for (int e = 0; e < r.length; e++) r[e] = restored.get(w).label(e);
            assertArrayEquals(p, r, "window " + w + "'s labels");
        }
    }

    private static List<SegmentLabels> run(EventPacket all, SensorGeometry g, boolean restoreEachPacket) {
        List<SegmentLabels> labels = new ArrayList<>();
        SegmentFilter f = fresh(g, labels);
        for (int s = 0; s < all.size(); s += 4096) {
            f.filterPacket(all.slice(s, Math.min(all.size(), s + 4096)));
            if (restoreEachPacket) {
                StateWriter w = new StateWriter();
                f.saveState(w);
                f = fresh(g, labels);
                StateReader r = new StateReader(w.toByteArray(), f.name());
                f.restoreState(r);
                r.end();
            }
        }
        f.finish();
        return labels;
    }

    private static SegmentFilter fresh(SensorGeometry g, List<SegmentLabels> labels) {
        SegmentFilter f = new SegmentFilter();
        f.initialize(g);
        f.results().subscribe(SegmentLabels.KIND, labels::add);
        return f;
    }
}
