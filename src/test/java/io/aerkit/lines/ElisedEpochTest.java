package io.aerkit.lines;

import io.aerkit.surface.EventRingBuffer;
import io.aerkit.surface.TimestampSurface;
import io.aerkit.event.EventPacket;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The detector stamps its timestamp surfaces in its own per-event loop (ElisedDetector.addRun),
 * so the surfaces' epoch moves are checked here through the detector: on absolute Unix-epoch
 * times, across a 40-minute gap and inside a stretch of events, every stamp equals what
 * {@link TimestampSurface#update} gives, and the segments (compared to the last bit) do not depend
 * on where the stream lies in time.
 */
class ElisedEpochTest {
    private static final long GAP_US = 40L * 60 * 1_000_000;

    @Test
    void stampsAndSegmentsAcrossEpochMoves() {
        SimRun.Simulated sim = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of(), 200_000);
        EventPacket base = sim.events();
        // a gap of 40 minutes in the middle: the surfaces' epoch moves there (and once at the start
        // for the shifted stream, whose times are Unix-epoch µs)
        long shift = 1_765_000_000_000_000L;
        List<String> plain = run(sim, withGap(base, 0, GAP_US), 0);
        List<String> shifted = run(sim, withGap(base, shift, GAP_US), shift);
        assertTrue(plain.size() > 300, "segments: " + plain.size());
        long afterGap = plain.stream().filter(l -> Long.parseLong(l.substring(0, l.indexOf(' '))) > GAP_US).count();
        assertTrue(afterGap > 100, "segments after the gap: " + afterGap);
        assertSame(plain, shifted);
    }

    @Test
    void epochMoveInsideAStretchOfEvents() {
        // the stream starts 100.8 ms before 2^30 µs past the first epoch, so the epoch moves in
        // the middle of a run of events, with no gap (a multiple of snapshotUs: the same snapshots)
        SimRun.Simulated sim = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of(), 200_000);
        long shift = (1L << 30) - 100_824;
        List<String> plain = run(sim, withGap(sim.events(), 0, 0), 0);
        List<String> crossing = run(sim, withGap(sim.events(), shift, 0), shift);
        assertTrue(plain.size() > 300, "segments: " + plain.size());
        assertSame(plain, crossing);
    }

    /**
     * The stream through elised in packets of 4096, its segments with times less {@code shift};
     * the detector's stamps are compared with {@link TimestampSurface#update}'s along the way.
     */
    private static List<String> run(SimRun.Simulated sim, EventPacket events, long shift) {
        ElisedFilter f = new ElisedFilter();
        List<String> seg = new ArrayList<>();
        f.initialize(sim.geometry());
        f.results().subscribe(SegmentSnapshot.KIND, s -> record(s, shift, seg));
        TimestampSurface ref = new TimestampSurface(sim.geometry().width(), sim.geometry().height());
        for (int i = 0; i < events.size(); i += 4096) {
            int end = Math.min(events.size(), i + 4096);
            f.filterPacket(events.slice(i, end));
            for (int j = i; j < end; j++) ref.update(events.x(j), events.y(j), events.on(j), events.t(j));
            if (i == 0 || end == events.size() || (i / 4096) % 7 == 3) {
                TimestampSurface got = f.detector().surface();
                for (int y = 0; y < ref.height(); y++) {
                    for (int x = 0; x < ref.width(); x++) {
                        assertEquals(ref.time(x, y, true), got.time(x, y, true), "ON stamp at " + x + "," + y);
                        assertEquals(ref.time(x, y, false), got.time(x, y, false), "OFF stamp at " + x + "," + y);
                    }
                }
            }
        }
        return seg;
    }

    private static void assertSame(List<String> expected, List<String> got) {
        for (int i = 0; i < Math.min(expected.size(), got.size()); i++) {
            assertEquals(expected.get(i), got.get(i), "segment row " + i + " (t_us id x1 y1 x2 y2 support)");
        }
        assertEquals(expected.size(), got.size(), "segment rows");
    }

    /** The events with {@code shift} added and, from the middle on, {@code gap} as well. */
    private static EventPacket withGap(EventPacket in, long shift, long gap) {
        EventPacket out = new EventPacket(in.size());
        for (int i = 0; i < in.size(); i++) {
            long t = in.t(i) + shift + (i >= in.size() / 2 ? gap : 0);
            out.add(t, in.x(i), in.y(i), in.on(i));
        }
        return out;
    }

    private static void record(SegmentSnapshot s, long shift, List<String> out) {
        for (int i = 0; i < s.size(); i++) {
            out.add((s.timeUs() - shift) + " " + s.id(i) + " " + s.x1(i) + " " + s.y1(i) + " " + s.x2(i) + " " + s.y2(i) + " " + s.support(i));
        }
    }
}
