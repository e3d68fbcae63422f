package io.aerkit.lines;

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
 * times and across a 40-minute gap, every stamp equals what {@link TimestampSurface#update} gives,
 * and the segments do not depend on where the stream lies in time.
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
        EventPacket gapped = withGap(base, 0);
        EventPacket shifted = withGap(base, shift);

        ElisedFilter a = new ElisedFilter(), b = new ElisedFilter();
        List<String> segA = new ArrayList<>(), segB = new ArrayList<>();
        a.initialize(sim.geometry());
        b.initialize(sim.geometry());
        a.results().subscribe(SegmentSnapshot.KIND, s -> record(s, 0, segA));
        b.results().subscribe(SegmentSnapshot.KIND, s -> record(s, shift, segB));
        TimestampSurface ref = new TimestampSurface(sim.geometry().width(), sim.geometry().height());
        for (int i = 0; i < shifted.size(); i += 4096) {
            a.filterPacket(gapped.slice(i, Math.min(gapped.size(), i + 4096)));
            b.filterPacket(shifted.slice(i, Math.min(shifted.size(), i + 4096)));
            for (int j = i; j < Math.min(shifted.size(), i + 4096); j++) {
                ref.update(shifted.x(j), shifted.y(j), shifted.on(j), shifted.t(j));
            }
            if (i == 0 || i + 4096 >= shifted.size() || (i / 4096) % 7 == 3) {
                TimestampSurface got = b.detector().surface();
                for (int y = 0; y < ref.height(); y++) {
                    for (int x = 0; x < ref.width(); x++) {
                        assertEquals(ref.time(x, y, true), got.time(x, y, true), "ON stamp at " + x + "," + y);
                        assertEquals(ref.time(x, y, false), got.time(x, y, false), "OFF stamp at " + x + "," + y);
                    }
                }
            }
        }
        assertTrue(segA.size() > 300, "segments: " + segA.size());
        long afterGap = segA.stream().filter(l -> Long.parseLong(l.substring(0, l.indexOf(' '))) > GAP_US).count();
        assertTrue(afterGap > 100, "segments after the gap: " + afterGap);
        for (int i = 0; i < Math.min(segA.size(), segB.size()); i++) {
            assertEquals(segA.get(i), segB.get(i), "segment row " + i + " (t_us id x1 y1 x2 y2 support)");
        }
        assertEquals(segA.size(), segB.size(), "segment rows");
    }

    /** The events with {@code shift} added and, from the middle on, the gap as well. */
    private static EventPacket withGap(EventPacket in, long shift) {
        EventPacket out = new EventPacket(in.size());
        for (int i = 0; i < in.size(); i++) {
            long t = in.t(i) + shift + (i >= in.size() / 2 ? GAP_US : 0);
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
