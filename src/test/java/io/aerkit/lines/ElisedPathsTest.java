package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The detector has two per-event paths that must agree to the last bit: the loop of
 * {@link ElisedDetector#addRun} (the 3×3 Sobel, the surfaces and the buffer in its locals) and
 * {@link ElisedDetector#addEvent} (through the surface's and the buffer's methods, the path of the
 * 5×5 kernel). The same streams go through both, with snapshots at the same times, and every
 * segment's coordinates and every region's sums are compared exactly.
 */
class ElisedPathsTest {
    private static final long SNAPSHOT_US = 1000;

    @Test
    void runAndSingleEventsAgree() {
        SimRun.Simulated bar = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 150_000);
        SimRun.Simulated bars = SimRun.simulate("translating-bars", Map.of(), Map.of(), 100_000);
        compare(bar, bar.events(), 8000, "rotating bar");
        // a small buffer: most evictions take a member out of its region
        compare(bar, bar.events(), 300, "rotating bar, buffer of 300");
        compare(bars, bars.events(), 8000, "translating bars");
        // the surfaces' epoch moves inside a run of events
        compare(bar, shifted(bar.events(), (1L << 30) - 60_000), 8000, "rotating bar across an epoch move");
    }

    private static void compare(SimRun.Simulated sim, EventPacket ev, int bufferSize, String what) {
        int w = sim.geometry().width(), h = sim.geometry().height();
        ElisedDetector run = new ElisedDetector(w, h, bufferSize);
        ElisedDetector one = new ElisedDetector(w, h, bufferSize);
        List<String> a = new ArrayList<>(), b = new ArrayList<>();
        long[] t = ev.timestamps();
        short[] xs = ev.xs(), ys = ev.ys();
        byte[] ps = ev.polarities();
        int n = ev.size(), off = ev.offset();
        long next = (t[off] / SNAPSHOT_US + 1) * SNAPSHOT_US;
        int i = off;
        while (i < off + n) {
            i = run.addRun(t, xs, ys, ps, i, off + n, next);
            if (i < off + n) {
                snapshot(run, next, a);
                next = (t[i] / SNAPSHOT_US + 1) * SNAPSHOT_US;
            }
        }
        next = (t[off] / SNAPSHOT_US + 1) * SNAPSHOT_US;
        for (int k = 0; k < n; k++) {
            long tk = ev.t(k);
            if (tk >= next) {
                snapshot(one, next, b);
                next = (tk / SNAPSHOT_US + 1) * SNAPSHOT_US;
            }
            one.addEvent(tk, ev.x(k), ev.y(k), ev.on(k));
        }
        assertTrue(a.size() > 200, what + ": segments " + a.size());
        for (int k = 0; k < Math.min(a.size(), b.size()); k++) assertEquals(a.get(k), b.get(k), what + ": row " + k);
        assertEquals(a.size(), b.size(), what + ": rows");
        assertEquals(state(run), state(one), what + ": the regions after the stream");
    }

    private static void snapshot(ElisedDetector d, long tUs, List<String> out) {
        d.snapshot(tUs, (r, x1, y1, x2, y2) -> out.add(tUs + " " + r.id() + " " + Double.doubleToRawLongBits(x1) + " "
                + Double.doubleToRawLongBits(y1) + " " + Double.doubleToRawLongBits(x2) + " " + Double.doubleToRawLongBits(y2)));
    }

    /** Every live region's id, size and sums, to the last bit. */
    private static String state(ElisedDetector d) {
        StringBuilder sb = new StringBuilder();
        SupportPool p = d.regions();
        for (int i = 0; i < p.activeCount(); i++) {
            SupportRegion r = p.active(i);
            sb.append(r.id).append(':').append(r.count).append(' ').append(r.m10).append(' ').append(r.m02).append(' ')
                    .append(Double.doubleToRawLongBits(r.cos2Sum)).append(' ').append(Double.doubleToRawLongBits(r.w11)).append(' ')
                    .append(Double.doubleToRawLongBits(r.a4)).append(' ').append(Double.doubleToRawLongBits(r.b5)).append('\n');
        }
        return sb.toString();
    }

    private static EventPacket shifted(EventPacket in, long shift) {
        EventPacket out = new EventPacket(in.size());
        for (int i = 0; i < in.size(); i++) out.add(in.t(i) + shift, in.x(i), in.y(i), in.on(i));
        return out;
    }
}
