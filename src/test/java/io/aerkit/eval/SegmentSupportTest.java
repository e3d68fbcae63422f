package io.aerkit.eval;

import io.aerkit.event.EventPacket;
import io.aerkit.lines.SegmentSnapshot;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The support measure on hand-made events and segments, where every sample's fate is known. */
class SegmentSupportTest {
    private static SegmentSnapshot segments(long t, double... c) {
        int n = c.length / 4;
        return new SegmentSnapshot(t, n, new long[n], c, new int[n], new long[n]);
    }

    /** One event per pixel of row y, x in [x0, x1), at time t. */
    private static void row(EventPacket p, long t, int y, int x0, int x1) {
        for (int x = x0; x < x1; x++) p.add(t, x, y, true);
    }

    @Test
    void supportedWhereEventsFiredWithin2PxAndChanceFromTheSegmentMoved5Px() {
        SegmentSupport m = new SegmentSupport(128, 128);
        EventPacket p = new EventPacket();
        row(p, 10_000, 40, 20, 60);
        // on the row (pixel centres at +0.5): 40 px, all supported; 1.5 px beside it: all
        // supported; 3 px beside it: none. Moved 5 px either way none is supported.
        m.addSnapshot(segments(20_000, 20, 40.5, 60, 40.5, 20, 42, 60, 42, 20, 43.5, 60, 43.5));
        p.add(20_000, 0, 0, true);  // the first event at the snapshot's time scores it
        m.addEvents(p);
        m.finish();
        assertEquals(1, m.snapshots());
        assertEquals(3, m.segmentsPerSnapshot(), 1e-12);
        assertEquals(2.0 / 3, m.support(), 1e-12);
        // the third segment moved 5 px towards the row lies 1.5 px beside it: half of its length counts
        assertEquals(0.5 / 3, m.chance(), 1e-12);
    }

    /** The support at 200 ms of a segment on row 40, which fired at rowUs, with n events elsewhere from otherUs on. */
    private static double rowThenOthers(long rowUs, long otherUs, int n) {
        SegmentSupport m = new SegmentSupport(128, 128);
        EventPacket p = new EventPacket();
        row(p, rowUs, 40, 20, 60);
        for (int i = 0; i < n; i++) p.add(otherUs + i, 100, 100, true);
        m.addSnapshot(segments(200_000, 20, 40.5, 60, 40.5));
        m.addEvents(p);
        m.finish();
        return m.support();
    }

    @Test
    void theWindowIsTheLast1000EventsOrTheLast50MsWhicheverIsLonger() {
        // quiet: the row fired 200 ms ago, and only 10 events since: still in the window
        assertEquals(1.0, rowThenOthers(1000, 100_000, 10), 1e-12);
        // busy: 2000 events elsewhere within the last 10 ms: the row's events have left the window
        assertEquals(0.0, rowThenOthers(1000, 190_000, 2000), 1e-12);
        // busy, but the row fired within the last 50 ms: in the window though 2000 events came after
        assertEquals(1.0, rowThenOthers(160_000, 190_000, 2000), 1e-12);
    }

    @Test
    void eventsAtOrAfterTheSnapshotAreNotItsSupportAndOneSnapshotIsScoredPer20Ms() {
        SegmentSupport m = new SegmentSupport(128, 128);
        m.addSnapshot(segments(20_000, 20, 40.5, 60, 40.5));
        m.addSnapshot(segments(21_000, 20, 40.5, 60, 40.5));   // same 20 ms slot: not scored
        EventPacket p = new EventPacket();
        row(p, 20_000, 40, 20, 60);
        m.addEvents(p);
        m.addSnapshot(segments(40_000, 20, 40.5, 60, 40.5));
        m.finish();
        assertEquals(2, m.snapshots());
        assertEquals(0.5, m.support(), 1e-12);
        assertTrue(Double.isNaN(new SegmentSupport(8, 8).support()));
    }

    @Test
    void onAFastSensorASnapshotIsScoredEvery50000EventsWithinA20MsSlot() {
        SegmentSupport m = new SegmentSupport(128, 128);
        m.addSnapshot(segments(1_000, 20, 40.5, 60, 40.5));   // the slot's first: scored
        EventPacket p = new EventPacket();
        for (int i = 0; i < 49_999; i++) p.add(1_000 + i / 100, 100, 100, true);
        m.addEvents(p);
        m.addSnapshot(segments(2_000, 20, 40.5, 60, 40.5));   // 49,999 events since: not scored
        EventPacket q = new EventPacket();
        q.add(2_100, 100, 100, true);
        m.addEvents(q);
        m.addSnapshot(segments(3_000, 20, 40.5, 60, 40.5));   // 50,000: scored
        m.addSnapshot(segments(4_000, 20, 40.5, 60, 40.5));   // none since: not scored
        m.finish();
        assertEquals(2, m.snapshots());
        assertEquals(SegmentSupport.PERIOD_EVENTS, m.report().get("support_period_events"));
    }

    /**
     * Saved in the middle of a stream (snapshots still pending, the event ring part full) and
     * restored into a new measure, it ends with the report of the measure that ran through.
     */
    @Test
    void savedAndRestoredMidStreamItReportsWhatTheUninterruptedMeasureReports() {
        SegmentSupport whole = new SegmentSupport(128, 128);
        SegmentSupport first = new SegmentSupport(128, 128);
        for (SegmentSupport m : java.util.List.of(whole, first)) {
            EventPacket p = new EventPacket();
            row(p, 5_000, 40, 20, 60);
            m.addSnapshot(segments(20_000, 20, 40.5, 60, 40.5, 10, 80.5, 30, 80.5));
            row(p, 21_000, 80, 10, 30);
            m.addEvents(p);
            m.addSnapshot(segments(45_000, 20, 40.5, 60, 40.5));   // pending at the save
        }
        io.aerkit.pipeline.StateWriter w = new io.aerkit.pipeline.StateWriter();
        first.saveState(w);
        SegmentSupport resumed = new SegmentSupport(128, 128);
        io.aerkit.pipeline.StateReader r = new io.aerkit.pipeline.StateReader(w.toByteArray(), "segment support");
        resumed.restoreState(r);
        r.end();
        for (SegmentSupport m : java.util.List.of(whole, resumed)) {
            EventPacket p = new EventPacket();
            row(p, 44_000, 40, 30, 50);
            row(p, 50_000, 100, 0, 10);
            m.addEvents(p);
            m.finish();
        }
        assertEquals(2, whole.snapshots());
        assertEquals(whole.report(), resumed.report());
        assertTrue(whole.support() > 0 && whole.support() < 1, "a support strictly between 0 and 1: " + whole.support());
        SegmentSupport other = new SegmentSupport(64, 64);
        assertThrows(IllegalStateException.class, () -> other.restoreState(new io.aerkit.pipeline.StateReader(w.toByteArray(), "segment support")));
    }
}
