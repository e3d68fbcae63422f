package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The snapshot's reuse of fits (a region's fit is kept with the version of its sums) gives
 * exactly what a fresh fit gives: every reported segment is compared, to the last bit, with a fit
 * of its region made for this test at the same time. A change of a region's sums within a
 * snapshot (a width split, a merge) that did not bump its version would leave a stale fit and
 * fail here (checked: without the bump in {@code SupportRegion.accumulate} both tests fail). Run
 * on a real recording (hundreds of live regions, splits and merges at most snapshots) and on a
 * generator scene.
 */
class ElisedSnapshotCacheTest {

    @Test
    void reportedSegmentsEqualFreshFitsOnARealRecording() throws Exception {
        EventPacket all;
        SensorGeometry g;
        try (RecordingReader r = Formats.open(TestData.file("real/aestream_davis.aedat4"))) {
            g = r.geometry();
            all = TestData.readAll(r);
        }
        for (String fit : new String[]{"compensated", "plain"}) {
            int segments = check(all, g, fit);
            assertTrue(segments > 1000, fit + ": only " + segments + " segments compared");
        }
    }

    @Test
    void reportedSegmentsEqualFreshFitsOnAGeneratorScene() {
        SimRun.Simulated sim = SimRun.simulate("translating-bars", Map.of("speedPxPerS", "1300"), Map.of(), 150_000);
        int segments = check(sim.events(), sim.geometry(), "compensated");
        assertTrue(segments > 100, "only " + segments + " segments compared");
    }

    /** Feeds the events in packets of 4096, checks every snapshot, returns the segments compared. */
    private static int check(EventPacket all, SensorGeometry g, String fit) {
        ElisedFilter f = new ElisedFilter();
        f.parameters().set("fit", fit);
        f.initialize(g);
        SegmentFitter fresh = new SegmentFitter();
        boolean compensated = fit.equals("compensated");
        int[] compared = {0};
        f.results().subscribe(SegmentSnapshot.KIND, s -> {
            ElisedDetector d = f.detector();
            for (int i = 0; i < s.size(); i++) {
                SupportRegion r = find(d.regions(), s.id(i));
                boolean ok = compensated ? fresh.fitCompensated(r, ElisedDetector.fitTimeUs(r, s.timeUs())) : fresh.fitPlain(r);
                assertTrue(ok);
                String at = "segment " + s.id(i) + " at " + s.timeUs();
                assertEquals(fresh.x1, s.x1(i), 0, at);
                assertEquals(fresh.y1, s.y1(i), 0, at);
                assertEquals(fresh.x2, s.x2(i), 0, at);
                assertEquals(fresh.y2, s.y2(i), 0, at);
                compared[0]++;
            }
        });
        for (int i = 0; i < all.size(); i += 4096) f.filterPacket(all.slice(i, Math.min(all.size(), i + 4096)));
        return compared[0];
    }

    private static SupportRegion find(SupportPool pool, long id) {
        for (int i = 0; i < pool.activeCount(); i++) if (pool.active(i).id() == id) return pool.active(i);
        throw new AssertionError("no live region with id " + id);
    }
}
