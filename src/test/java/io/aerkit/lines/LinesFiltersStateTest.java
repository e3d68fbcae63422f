package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * State save and restore of {@code elised}, {@code orientation} and {@code support-regions}: one
 * instance runs a stream uninterrupted and saves its state at several cut points (between
 * packets, mid-stream; saving must not change what it does); for each cut, a fresh instance
 * (initialised for the same sensor, same parameters) restores that state and runs the rest of
 * the stream. Its passed events (every field) and the rows of every result (full precision: the
 * raw bits of every coordinate) must equal the uninterrupted instance's from the cut on, and its
 * drop counts at the end too. On the bundled recording and on generator streams (with a small
 * buffer, so that most evictions take a member out of its region, and with the paper's variant).
 * Restoring into another sensor size, or elised's state into another buffer size, fails with an
 * IllegalStateException.
 */
class LinesFiltersStateTest {
    private static final int[] PACKETS = {4096, 1, 777, 10_000, 3};

    /** What a filter did from packet {@code from} on: passed events, result rows, drops at the end. */
    record Out(List<String> events, List<String> rows, String drops) { }

    static List<Supplier<EventFilter>> filters() {
        List<Supplier<EventFilter>> l = new ArrayList<>();
        l.add(ElisedFilter::new);
        l.add(() -> {
            EventFilter f = new ElisedFilter();
            f.parameters().set("bufferSize", "300");
            return f;
        });
        l.add(() -> {
            EventFilter f = new ElisedFilter();
            f.parameters().set("fit", "plain");
            f.parameters().set("clustering", "paper");
            f.parameters().set("sobelSize", "5");
            f.parameters().set("widthToSplitPx", "15");
            return f;
        });
        l.add(OrientationFilter::new);
        l.add(() -> {
            EventFilter f = new OrientationFilter();
            f.parameters().set("sobelSize", "5");
            f.parameters().set("snapshotUs", "2500");
            return f;
        });
        l.add(SupportRegionsFilter::new);
        return l;
    }

    @Test
    void bundledRecordingContinuesExactlyAfterARestore() throws Exception {
        EventPacket ev = ElisedPinTest.bundled();
        for (Supplier<EventFilter> f : filters()) check(f, ElisedPinTest.geometry, ev, new int[]{1, 9, 30, 57}, "bundled recording");
    }

    @Test
    void generatorStreamContinuesExactlyAfterARestore() {
        SimRun.Simulated bar = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 120_000);
        for (Supplier<EventFilter> f : filters()) check(f, bar.geometry(), bar.events(), new int[]{0, 2, 5, 13, 22}, "rotating bar 720°/s");
        SimRun.Simulated bars = SimRun.simulate("translating-bars", Map.of(), Map.of(), 80_000);
        for (Supplier<EventFilter> f : filters()) check(f, bars.geometry(), bars.events(), new int[]{3, 11}, "translating bars");
    }

    private static void check(Supplier<EventFilter> factory, SensorGeometry g, EventPacket ev, int[] cuts, String what) {
        List<int[]> packets = packets(ev.size());
        EventFilter whole = factory.get();
        whole.initialize(g);
        List<byte[]> states = new ArrayList<>();
        List<Integer> eventsAt = new ArrayList<>(), rowsAt = new ArrayList<>();
        Out all = run(whole, ev, packets, 0, cuts, states, eventsAt, rowsAt);
        String name = whole.name() + " " + whole.parameters().list().stream().filter(p -> !p.valueAsString().equals(p.defaultAsString()))
                .map(p -> p.name() + "=" + p.valueAsString()).toList();
        assertTrue(all.rows().size() > 50, name + ", " + what + ": too few result rows for a meaningful check: " + all.rows().size());
        for (int c = 0; c < cuts.length; c++) {
            int cut = Math.min(cuts[c], packets.size());
            EventFilter fresh = factory.get();
            fresh.initialize(g);
            StateReader in = new StateReader(states.get(c), fresh.name());
            fresh.restoreState(in);
            in.end();
            Out rest = run(fresh, ev, packets, cut, new int[0], null, null, null);
            String at = name + ", " + what + ", restored at packet " + cut + " of " + packets.size();
            List<String> wantEv = all.events().subList(eventsAt.get(c), all.events().size());
            List<String> wantRows = all.rows().subList(rowsAt.get(c), all.rows().size());
            assertEquals(wantEv.size(), rest.events().size(), at + ": passed events");
            for (int i = 0; i < wantEv.size(); i++) assertEquals(wantEv.get(i), rest.events().get(i), at + ": passed event " + i);
            assertEquals(wantRows.size(), rest.rows().size(), at + ": result rows");
            for (int i = 0; i < wantRows.size(); i++) assertEquals(wantRows.get(i), rest.rows().get(i), at + ": result row " + i);
            assertEquals(all.drops(), rest.drops(), at + ": drops");
        }
    }

    /** Packets of the cycled PACKETS sizes, as [from, to). */
    private static List<int[]> packets(int n) {
        List<int[]> l = new ArrayList<>();
        for (int pos = 0, c = 0; pos < n; c++) {
            int len = Math.min(n - pos, PACKETS[c % PACKETS.length]);
            l.add(new int[]{pos, pos + len});
            pos += len;
        }
        return l;
    }

    /**
     * Runs packets {@code from..} through f; before each packet index listed in {@code saveAt}
     * (and after the last, for cuts past the end), saves f's state and where its output stood.
     */
    private static Out run(EventFilter f, EventPacket ev, List<int[]> packets, int from, int[] saveAt,
                           List<byte[]> states, List<Integer> eventsAt, List<Integer> rowsAt) {
        List<String> events = new ArrayList<>(), rows = new ArrayList<>();
        f.results().unsubscribeAll();
        for (ResultKind<?> k : f.results().kinds()) subscribe(f, k, rows);
        for (int p = from; p <= packets.size(); p++) {
            for (int s : saveAt) {
                if (Math.min(s, packets.size()) != p) continue;
                StateWriter w = new StateWriter();
                f.saveState(w);
                states.add(w.toByteArray());
                eventsAt.add(events.size());
                rowsAt.add(rows.size());
            }
            if (p == packets.size()) break;
            EventPacket out = f.filterPacket(ev.slice(packets.get(p)[0], packets.get(p)[1]));
            for (int i = 0; i < out.size(); i++) events.add(out.t(i) + " " + out.x(i) + " " + out.y(i) + " " + out.on(i));
        }
        f.finish();
        f.results().unsubscribeAll();
        // the cuts were saved in the order of saveAt only when it is sorted: it is, in every call here
        return new Out(events, rows, f.dropped().toString());
    }

    private static <R extends Result> void subscribe(EventFilter f, ResultKind<R> k, List<String> rows) {
        f.results().subscribe(k, r -> rows.addAll(fullRows(r)));
    }

    /** Every row of a result at full precision (raw bits of the doubles). */
    static List<String> fullRows(Result r) {
        List<String> l = new ArrayList<>();
        if (r instanceof SegmentSnapshot s) {
            for (int i = 0; i < s.size(); i++)
                l.add("seg " + s.timeUs() + " " + s.id(i) + " " + bits(s.x1(i)) + " " + bits(s.y1(i)) + " " + bits(s.x2(i)) + " "
                        + bits(s.y2(i)) + " " + s.support(i) + " " + s.birthUs(i));
            if (s.size() == 0) l.add("seg " + s.timeUs() + " none");
        } else if (r instanceof RegionSnapshot s) {
            for (int i = 0; i < s.size(); i++)
                l.add("reg " + s.timeUs() + " " + s.id(i) + " " + bits(s.cx(i)) + " " + bits(s.cy(i)) + " " + bits(s.angleDeg(i)) + " "
                        + bits(s.lengthPx(i)) + " " + bits(s.widthPx(i)) + " " + s.support(i));
            if (s.size() == 0) l.add("reg " + s.timeUs() + " none");
        } else if (r instanceof OrientationField s) {
            for (int i = 0; i < s.size(); i++)
                l.add("ori " + s.timeUs() + " " + s.eventUs(i) + " " + s.x(i) + " " + s.y(i) + " " + bits(s.angleDeg(i)));
            if (s.size() == 0) l.add("ori " + s.timeUs() + " none");
        } else {
            throw new AssertionError("unexpected result " + r);
        }
        return l;
    }

    private static String bits(double v) { return Long.toHexString(Double.doubleToRawLongBits(v)); }

    @Test
    void restoringIntoAnotherSensorFails() {
        SensorGeometry small = SensorGeometry.of(64, 48), large = SensorGeometry.of(80, 48);
        for (Supplier<EventFilter> factory : filters()) {
            EventFilter a = factory.get();
            a.initialize(small);
            EventPacket p = FilterConformanceStreams.edge(small, 5000);
            a.filterPacket(p);
            StateWriter w = new StateWriter();
            a.saveState(w);
            EventFilter b = factory.get();
            b.initialize(large);
            IllegalStateException e = assertThrows(IllegalStateException.class, () -> b.restoreState(new StateReader(w.toByteArray(), b.name())),
                    b.name() + ": a 64×48 state into an 80×48 instance");
            assertTrue(e.getMessage().contains("64×48") || e.getMessage().contains("array of"), e.getMessage());
            // the failed restore leaves b as after a reset: it runs the stream as a fresh instance does
            EventFilter c = factory.get();
            c.initialize(large);
            assertEquals(fullOutput(c, p), fullOutput(b, p), b.name() + ": after a failed restore");
        }
        // elised's state into an instance with another buffer size
        EventFilter a = new ElisedFilter();
        a.initialize(small);
        a.filterPacket(FilterConformanceStreams.edge(small, 5000));
        StateWriter w = new StateWriter();
        a.saveState(w);
        EventFilter b = new ElisedFilter();
        b.parameters().set("bufferSize", "4000");
        b.initialize(small);
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> b.restoreState(new StateReader(w.toByteArray(), "elised")));
        assertTrue(e.getMessage().contains("buffer of 8000"), e.getMessage());
        // and another filter's state
        EventFilter o = new OrientationFilter();
        o.initialize(small);
        assertThrows(IllegalStateException.class, () -> o.restoreState(new StateReader(w.toByteArray(), "orientation")));
    }

    private static List<String> fullOutput(EventFilter f, EventPacket p) {
        List<String> rows = new ArrayList<>();
        f.results().unsubscribeAll();
        for (ResultKind<?> k : f.results().kinds()) subscribe(f, k, rows);
        EventPacket out = f.filterPacket(p);
        for (int i = 0; i < out.size(); i++) rows.add(out.t(i) + " " + out.x(i) + " " + out.y(i) + " " + out.on(i));
        f.finish();
        f.results().unsubscribeAll();
        return rows;
    }

    /** A small deterministic stream for the sensor checks: an edge sweeping right. */
    static final class FilterConformanceStreams {
        static EventPacket edge(SensorGeometry g, int n) {
            EventPacket p = new EventPacket(n);
            java.util.SplittableRandom r = new java.util.SplittableRandom(7);
            long t = 1000;
            for (int i = 0; i < n; i++) {
                t += 1 + r.nextInt(20);
                int x = (int) ((t / 300) % g.width());
                p.add(t, x, r.nextInt(g.height()), (t / 300 / g.width()) % 2 == 0);
            }
            return p;
        }
    }
}
