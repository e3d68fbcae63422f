package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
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
 *
 * <p>The report's reuse of its list of large regions and of the whole last snapshot
 * ({@code ElisedDetector.emit}: the pool's largeEpoch, the repeat of an unchanged report) is
 * checked the same way: every published snapshot must hold exactly the live regions of at least
 * minSupport pixels that fit, in order of id, each with its region's size and birth time, and
 * some snapshots must have been repeats. A size crossing minSupport, a merge that gives a region
 * another id or a change of minSupport mid-stream that did not reach the report would fail here.
 * The repeat's own conditions are checked directly on a detector
 * ({@link #aReportRepeatsOnlyWhatANewOneWouldGive}): the fit mode, the fit time (which only a
 * caller taking snapshots for times before events it already gave can change without a new
 * version; the filter never does) and the sink.
 */
class ElisedSnapshotCacheTest {

    /** A recording under ../shared/data, all of its events (a skipped test without the data). */
    private record Recording(EventPacket events, SensorGeometry geometry) {
        static Recording read(String relative) throws Exception {
            try (RecordingReader r = Formats.open(TestData.file(relative))) {
                SensorGeometry g = r.geometry();
                return new Recording(TestData.readAll(r), g);
            }
        }
    }

    @Test
    void reportedSegmentsEqualFreshFitsOnARealRecording() throws Exception {
        Recording rec = Recording.read("real/aestream_davis.aedat4");
        for (String fit : new String[]{"compensated", "plain"}) {
            int segments = check(rec.events(), rec.geometry(), fit, false);
            assertTrue(segments > 1000, fit + ": only " + segments + " segments compared");
        }
    }

    @Test
    void reportsOnASlowRecordingAreTheLargeRegionsAlsoWhenRepeated() throws Exception {
        Recording rec = Recording.read("real/dvs128_tmpdiff_2007_aedat1.dat");
        // the parameters changed mid-stream too: minSupport, then the fit mode
        int segments = check(rec.events(), rec.geometry(), "compensated", true);
        assertTrue(segments > 10_000, "only " + segments + " segments compared");
    }

    @Test
    void reportsOnTheStopAndGoSceneAreTheLargeRegionsAlsoWhenRepeated() {
        SimRun.Simulated sim = SimRun.simulate("stop-and-go-square", Map.of(), Map.of("thresholdSigma", "0.05", "noiseRateHz", "0.2"), 1_600_000);
        int segments = check(sim.events(), sim.geometry(), "compensated", false);
        assertTrue(segments > 1000, "only " + segments + " segments compared");
    }

    @Test
    void reportedSegmentsEqualFreshFitsOnAGeneratorScene() {
        SimRun.Simulated sim = SimRun.simulate("translating-bars", Map.of("speedPxPerS", "1300"), Map.of(), 150_000);
        int segments = check(sim.events(), sim.geometry(), "compensated", false);
        assertTrue(segments > 100, "only " + segments + " segments compared");
    }

    /** A sink that can repeat, as the filter's: the segments as lines of bits, and the repeats. */
    private static final class Recorder implements ElisedDetector.SegmentSink {
        final List<String> got = new ArrayList<>();
        final boolean canRepeat;
        int repeats;

        Recorder(boolean canRepeat) { this.canRepeat = canRepeat; }

        @Override
        public void segment(SupportRegion r, double x1, double y1, double x2, double y2) {
            got.add(r.id() + " " + Double.doubleToRawLongBits(x1) + " " + Double.doubleToRawLongBits(y1) + " "
                    + Double.doubleToRawLongBits(x2) + " " + Double.doubleToRawLongBits(y2));
        }

        @Override public boolean canRepeat() { return canRepeat; }
        @Override public void repeat() { repeats++; }
    }

    /** The report of d at tUs through a sink that cannot repeat (every segment, fitted or from the fit cache). */
    private static List<String> full(ElisedDetector d, long tUs) {
        Recorder all = new Recorder(false);
        d.snapshot(tUs, all);
        return all.got;
    }

    /**
     * With no event between two snapshots, the report repeats; it does not when the fit mode
     * changed between them, when the first snapshot's time lay before the regions' latest events
     * (their fits are evaluated at the snapshot time then, so a later one differs), or when the
     * last report went to another sink.
     */
    @Test
    void aReportRepeatsOnlyWhatANewOneWouldGive() {
        SimRun.Simulated sim = SimRun.simulate("translating-bars", Map.of("speedPxPerS", "1300"), Map.of(), 60_000);
        EventPacket ev = sim.events();
        long last = ev.t(ev.size() - 1);
        for (boolean early : new boolean[]{false, true}) {
            ElisedDetector d = new ElisedDetector(sim.geometry().width(), sim.geometry().height(), new ElisedConfig());
            long next = 1000;
            for (int i = 0; i < ev.size(); i++) {
                // split and merge every ms, as the filter does
                for (; ev.t(i) >= next; next += 1000) d.snapshot(next, null);
                d.addEvent(ev.t(i), ev.x(i), ev.y(i), ev.on(i));
            }
            Recorder rec = new Recorder(true);
            if (!early) {
                // from here no split, merge or retirement changes a region, so only the fit mode
                // differs between the last two snapshots below (a pass with these settings first)
                d.setWidthToSplitPx(1e9);
                d.setMergeGapPx(0);
                d.setMemberAgeUs(0);
                d.snapshot(last + 1, null);
            }
            // early: a snapshot 5 ms before the latest events, then 2 ms later
            long t0 = early ? last - 5000 : last + 2, t1 = early ? last - 3000 : last + 2000;
            d.snapshot(t0, rec);
            assertTrue(rec.got.size() >= 2, rec.got.size() + " segments");
            assertEquals(0, rec.repeats);
            rec.got.clear();
            d.snapshot(t1, rec);
            if (early) {
                assertEquals(0, rec.repeats, "a report for an earlier time was repeated");
                assertEquals(full(d, t1), rec.got);
                continue;
            }
            assertEquals(1, rec.repeats, "the same regions at the same versions were reported again");
            assertTrue(rec.got.isEmpty());
            // another sink that can repeat gets the whole report, and rec then the whole again
            Recorder other = new Recorder(true);
            d.snapshot(t1 + 100, other);
            assertEquals(0, other.repeats, "repeated to a sink that did not have the last report");
            assertEquals(full(d, t1 + 100), other.got);
            d.snapshot(t1 + 200, rec);
            assertEquals(1, rec.repeats, "repeated to a sink after another sink's report");
            assertEquals(full(d, t1 + 200), rec.got);
            rec.got.clear();
            // the other fit mode: a new report, equal to the one a sink that cannot repeat gets
            d.setCompensated(false);
            d.snapshot(t1 + 1000, rec);
            assertEquals(1, rec.repeats, "repeated across a change of the fit mode");
            assertEquals(full(d, t1 + 1000), rec.got);
        }
    }

    /** A region the report must hold, and its endpoints from a fresh fit. */
    private record Expected(SupportRegion region, double x1, double y1, double x2, double y2) { }

    /**
     * Feeds the events in packets of 4096, checks every snapshot, returns the segments compared;
     * with {@code changes}, minSupport goes to 12 after a third of the events and back to the
     * default after half, and the fit mode turns to the other one after two thirds.
     */
    private static int check(EventPacket all, SensorGeometry g, String fit, boolean changes) {
        ElisedFilter f = new ElisedFilter();
        f.parameters().set("fit", fit);
        f.initialize(g);
        SegmentFitter fresh = new SegmentFitter();
        boolean[] compensated = {fit.equals("compensated")};
        int[] compared = {0};
        long[] snapshots = {0};
        f.results().subscribe(SegmentSnapshot.KIND, s -> {
            ElisedDetector d = f.detector();
            snapshots[0]++;
            // what the report must hold: every live region of at least minSupport pixels that fits,
            // by id, with its fresh fit
            List<Expected> want = new ArrayList<>();
            SupportPool pool = d.regions();
            for (int i = 0; i < pool.activeCount(); i++) {
                SupportRegion r = pool.active(i);
                if (r.size() < d.minSupport) continue;
                boolean ok = compensated[0] ? fresh.fitCompensated(r, ElisedDetector.fitTimeUs(r, s.timeUs())) : fresh.fitPlain(r);
                if (ok) want.add(new Expected(r, fresh.x1, fresh.y1, fresh.x2, fresh.y2));
            }
            want.sort(Comparator.comparingLong(e -> e.region().id()));
            assertEquals(want.size(), s.size(), "segments at " + s.timeUs());
            for (int i = 0; i < s.size(); i++) {
                Expected e = want.get(i);
                SupportRegion r = e.region();
                String at = "segment " + s.id(i) + " at " + s.timeUs();
                assertEquals(r.id(), s.id(i), at);
                assertEquals(r.size(), s.support(i), at);
                assertEquals(r.birthUs(), s.birthUs(i), at);
                assertEquals(e.x1(), s.x1(i), 0, at);
                assertEquals(e.y1(), s.y1(i), 0, at);
                assertEquals(e.x2(), s.x2(i), 0, at);
                assertEquals(e.y2(), s.y2(i), 0, at);
                compared[0]++;
            }
        });
        int defaultMin = f.detector().minSupport;
        for (int i = 0; i < all.size(); i += 4096) {
            if (changes && i >= all.size() / 3 && i < all.size() / 2) f.parameters().set("minSupport", "12");
            if (changes && i >= all.size() / 2) f.parameters().set("minSupport", Integer.toString(defaultMin));
            if (changes && i >= 2 * all.size() / 3 && compensated[0] == fit.equals("compensated")) {
                compensated[0] = !compensated[0];
                f.parameters().set("fit", compensated[0] ? "compensated" : "plain");
            }
            f.filterPacket(all.slice(i, Math.min(all.size(), i + 4096)));
        }
        // the repeat was taken, and not always
        long repeated = f.detector().reportsRepeated;
        assertTrue(repeated > 0 && repeated < snapshots[0], repeated + " of " + snapshots[0] + " snapshots repeated");
        return compared[0];
    }
}
