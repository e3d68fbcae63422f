package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.EventFilterContractTest;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;
import java.util.Map;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * support-regions on two horizontal bars translating down at 400 px/s: every published region
 * lies on a true edge with its orientation, and the long edges' regions have their length. Also
 * the conformance suite on that stream.
 */
class SupportRegionsFilterTest extends EventFilterContractTest {
    private static SimRun.Simulated run;

    static synchronized SimRun.Simulated scene() {
        if (run == null) run = SimRun.simulate("translating-bars", Map.of("speedPxPerS", "400"), Map.of(), 150_000);
        return run;
    }

    @Override protected EventFilter newFilter() { return new SupportRegionsFilter(); }

    @Override protected EventPacket stream() { return scene().events(); }

    @Test
    void regionsLieOnTheTrueEdgesWithTheirOrientationAndLength() {
        SimRun.Simulated s = scene();
        EdgeTruth truth = s.truth();
        SupportRegionsFilter f = new SupportRegionsFilter();
        f.initialize(s.geometry());
        List<RegionSnapshot> snaps = new ArrayList<>();
        f.results().subscribe(RegionSnapshot.KIND, snaps::add);
        EventPacket all = s.events();
        assertEquals(all.size(), f.filterPacket(all).size(), "an analyser passes every event");
        int regions = 0, onEdge = 0, longRegions = 0, longOk = 0;
        for (RegionSnapshot r : snaps) {
            if (r.timeUs() < 20_000) continue;
            for (int i = 0; i < r.size(); i++) {
                regions++;
                // truth has pixel centres at integers
                double x = r.cx(i) - 0.5, y = r.cy(i) - 0.5;
                TrueSegment best = null;
                double bestD = Double.MAX_VALUE;
                for (TrueSegment e : truth.edgesAt(r.timeUs())) {
                    double d = e.distanceToSegment(x, y);
                    if (d < bestD) { bestD = d; best = e; }
                }
                double da = Math.abs(r.angleDeg(i) - best.orientationDeg()) % 180;
                da = Math.min(da, 180 - da);
                if (bestD <= 4 && da <= 5) onEdge++;
                if (best.length() > 100 && bestD <= 4) {
                    longRegions++;
                    if (Math.abs(r.lengthPx(i) - best.length()) <= 0.1 * best.length()) longOk++;
                }
            }
        }
        System.out.printf("support-regions: %d regions in %d snapshots, %d on a true edge (±4 px, ±5°); long edges %d, length within 10 %%: %d%n",
                regions, snaps.size(), onEdge, longRegions, longOk);
        assertTrue(regions > 80, "regions published: " + regions);
        assertTrue(onEdge >= 0.9 * regions, onEdge + " of " + regions + " regions on a true edge");
        assertTrue(longRegions > 20 && longOk >= 0.8 * longRegions, longOk + " of " + longRegions + " long-edge regions have its length");
    }
}
