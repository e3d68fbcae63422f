package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * The checks every filter must pass, as static methods so that both the suite over all registered
 * filters ({@link AllFiltersConformanceTest}) and per-filter subclasses of
 * {@link EventFilterContractTest} (with a stream that exercises the algorithm) can run them. The
 * checks of state and parameters are in {@link StateConformance}.
 */
public final class FilterConformance {
    private FilterConformance() { }

    /** What one run of a filter over a stream produced: passed events and every result as text rows. */
    public record Run(EventPacket passed, String results) { }

    /** Packet sizes of the checks that do not compare cuts: odd sizes, one of a single event. */
    static final int[] MIXED = {1000, 7, 1, 3000};

    /** A seeded random stream: noise plus a moving vertical edge, sorted by time. */
    public static EventPacket randomStream(SensorGeometry g, int n, long seed) {
        Random r = new Random(seed);
        EventPacket p = new EventPacket(n);
        long t = 1_000_000_000L;
        for (int i = 0; i < n; i++) {
            t += r.nextInt(20);
            int x;
            int y;
            if (r.nextInt(4) == 0) {
                x = r.nextInt(g.width());
                y = r.nextInt(g.height());
            } else {
                x = (int) ((t / 500) % g.width());
                y = r.nextInt(g.height());
                if (r.nextBoolean() && x + 1 < g.width()) x++;
            }
            p.add(t, x, y, r.nextBoolean());
        }
        return p;
    }

    /** Runs {@code stream} through a freshly initialised filter, cut into packets of the given sizes (cycled). */
    public static Run run(EventFilter f, SensorGeometry g, EventPacket stream, int[] packetSizes, boolean initialize) {
        return run(f, ConformanceStream.of("stream", g, stream), packetSizes, initialize);
    }

    /** The same over a stream with frames and IMU samples. */
    public static Run run(EventFilter f, ConformanceStream s, int[] packetSizes, boolean initialize) {
        if (initialize) ConformanceStream.initialize(f, s.geometry());
        return new FilterRunner(f).all(s, packetSizes).toRun();
    }

    public static void emptyPacket(Supplier<? extends EventFilter> factory, SensorGeometry g) {
        EventFilter f = factory.get();
        ConformanceStream.initialize(f, g);
        EventPacket out = f.filterPacket(new EventPacket(0));
        assertEquals(0, out.size(), f.name() + ": an empty packet must give an empty output");
        out = f.filterPacket(new EventPacket(4).slice(0, 0));
        assertEquals(0, out.size(), f.name() + ": an empty view must give an empty output");
    }

    public static void resetRestoresInitialState(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        resetRestoresInitialState(factory, ConformanceStream.of("stream", g, stream));
    }

    public static void resetRestoresInitialState(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        EventFilter f = factory.get();
        Run first = run(f, s, new int[]{4096}, true);
        f.reset();
        Run second = run(f, s, new int[]{4096}, false);
        assertSame(first, second, f.name() + " on " + s.name() + ": after reset the filter must behave as before");
        Run fresh = run(factory.get(), s, new int[]{4096}, true);
        assertSame(fresh, second, f.name() + " on " + s.name() + ": reset must equal a fresh instance");
    }

    public static void inputUnmodified(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        inputUnmodified(factory, ConformanceStream.of("stream", g, stream));
    }

    public static void inputUnmodified(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        EventPacket copy = s.events().copy();
        run(factory.get(), s, new int[]{1000, 7, 3000}, true);
        assertTrue(copy.contentEquals(s.events()), factory.get().name() + ": the input packet was modified");
    }

    public static void packetSplitInvariance(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        packetSplitInvariance(factory, ConformanceStream.of("stream", g, stream));
    }

    public static void packetSplitInvariance(Supplier<? extends EventFilter> factory, ConformanceStream stream) {
        Run whole = run(factory.get(), stream, new int[]{stream.size()}, true);
        List<int[]> cuts = new ArrayList<>();
        cuts.add(new int[]{1});
        cuts.add(new int[]{17, 1, 256, 3});
        cuts.add(new int[]{4096});
        String name = factory.get().name();
        for (int[] cut : cuts) {
            ConformanceStream s = cut[0] == 1 && cut.length == 1 ? stream.head(5000) : stream;
            Run ref = s == stream ? whole : run(factory.get(), s, new int[]{s.size()}, true);
            Run split = run(factory.get(), s, cut, true);
            assertSame(ref, split, name + " on " + s.name() + ": packets cut as " + java.util.Arrays.toString(cut)
                    + " differ from one packet");
        }
    }

    public static void outputSorted(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        Run r = run(factory.get(), g, stream, new int[]{1000}, true);
        EventPacket p = r.passed();
        for (int i = 1; i < p.size(); i++) {
            if (p.t(i - 1) > p.t(i)) fail(factory.get().name() + ": output not in time order at event " + i);
        }
    }

    public static void describesParameters(Supplier<? extends EventFilter> factory) {
        EventFilter f = factory.get();
        assertTrue(f.name().matches("[a-z][a-z0-9-]*"), "filter name '" + f.name() + "' must be lower-case");
        assertTrue(!f.description().isBlank(), f.name() + ": a filter needs a description");
        for (Parameter p : f.parameters().list()) {
            assertTrue(!p.description().isBlank(), p.qualifiedName() + ": a parameter needs a description");
            String before = p.valueAsString();
            p.setFromString(p.defaultAsString());
            assertEquals(before, p.valueAsString(), p.qualifiedName() + ": default must parse back to itself");
        }
    }

    /**
     * A filter that declares {@code changesEvents() == false} passes a subsequence of its input:
     * every passed event is an input event, in input order, with time, x, y and polarity unchanged.
     */
    public static void passesEventsUnchanged(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        EventFilter f = factory.get();
        assertTrue(!f.changesEvents(), f.name() + " declares that it changes events: use changedEventsInsideSensor");
        ConformanceStream.initialize(f, s.geometry());
        EventPacket out = new FilterRunner(f).all(s, MIXED).passed();
        EventPacket in = s.events();
        int j = 0;
        for (int i = 0; i < out.size(); i++) {
            while (j < in.size() && !(in.t(j) == out.t(i) && in.x(j) == out.x(i) && in.y(j) == out.y(i) && in.on(j) == out.on(i))) j++;
            if (j == in.size()) {
                fail(f.name() + " on " + s.name() + ": passed event " + i + " (t=" + out.t(i) + " x=" + out.x(i) + " y=" + out.y(i)
                        + " on=" + out.on(i) + ") is not an input event after the previous one with every field unchanged,"
                        + " yet changesEvents() is false");
            }
            j++;
        }
    }

    /**
     * A filter that declares {@code changesEvents() == true} (an undistortion, a crop that shifts
     * coordinates) still passes only events inside the sensor, at times inside the span of its input.
     */
    public static void changedEventsInsideSensor(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        EventFilter f = factory.get();
        assertTrue(f.changesEvents(), f.name() + ": this check is for filters that declare changesEvents()");
        ConformanceStream.initialize(f, s.geometry());
        EventPacket out = new FilterRunner(f).all(s, MIXED).passed();
        EventPacket in = s.events();
        SensorGeometry g = s.geometry();
        long first = in.size() == 0 ? 0 : in.t(0);
        long last = in.size() == 0 ? 0 : in.t(in.size() - 1);
        for (int i = 0; i < out.size(); i++) {
            if (!g.contains(out.x(i), out.y(i)) || out.t(i) < first || out.t(i) > last) {
                fail(f.name() + " on " + s.name() + ": passed event " + i + " (t=" + out.t(i) + " x=" + out.x(i) + " y=" + out.y(i)
                        + ") lies outside the sensor " + g.width() + "x" + g.height() + " or the input's span [" + first + ", " + last + "]");
            }
        }
    }

    /**
     * Results come out in time order (over all kinds), each at a time inside the span of the inputs
     * the filter was given (events, and frames and IMU samples when it wants them).
     */
    public static void resultsInTimeOrder(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        EventFilter f = factory.get();
        ConformanceStream.initialize(f, s.geometry());
        FilterRunner r = new FilterRunner(f).all(s, MIXED);
        long[] span = s.span(f);
        for (int i = 0; i < r.results(); i++) {
            long t = r.resultTime(i);
            if (t < span[0] || t > span[1]) {
                fail(f.name() + " on " + s.name() + ": result " + i + " at t=" + t + " µs lies outside the inputs' span ["
                        + span[0] + ", " + span[1] + "]");
            }
            if (i > 0 && t < r.resultTime(i - 1)) {
                fail(f.name() + " on " + s.name() + ": result " + i + " at t=" + t + " µs comes after result " + (i - 1)
                        + " at t=" + r.resultTime(i - 1) + " µs");
            }
        }
    }

    /**
     * On the generator scene it names ({@link EventFilter#exampleScene()}, else the suite's default)
     * the filter passes events and, when it declares result kinds, publishes at least one result with
     * content, so the comparisons run on that stream compare something.
     */
    public static void exampleSceneYieldsResults(Supplier<? extends EventFilter> factory) {
        EventFilter f = factory.get();
        ConformanceStream s = ConformanceStream.sceneFor(f);
        assertTrue(s.size() > 0, s.name() + " has no events");
        ConformanceStream.initialize(f, s.geometry());
        FilterRunner r = new FilterRunner(f).all(s, new int[]{4096});
        assertTrue(r.passed().size() > 0, f.name() + " passes none of the " + s.size() + " events of " + s.name());
        if (!f.results().kinds().isEmpty()) {
            assertTrue(r.nonEmptyResults() > 0, f.name() + " declares result kinds " + kindNames(f) + " but publishes no result"
                    + " with content on " + s.name() + " (" + r.results() + " empty ones); name a scene in exampleScene()");
        }
    }

    /**
     * Events outside the sensor (x or y at or past the edge, or negative as signed shorts) mixed into
     * the stream are counted in {@link EventFilter#dropped()} (the total over reasons grows by exactly
     * the number mixed in) and change nothing else: the passed events inside the sensor and the
     * results equal those of the same stream without them.
     */
    public static void outsideEventsCounted(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        int count = Math.max(5, Math.min(500, s.size() / 100));
        ConformanceStream dirty = s.withOutsideEvents(count, 11);
        EventFilter clean = factory.get();
        ConformanceStream.initialize(clean, s.geometry());
        FilterRunner rc = new FilterRunner(clean).all(s, new int[]{1000});
        EventFilter f = factory.get();
        ConformanceStream.initialize(f, s.geometry());
        FilterRunner rd = new FilterRunner(f).all(dirty, new int[]{1000});
        long counted = f.dropped().total() - clean.dropped().total();
        assertEquals(count, counted, f.name() + " on " + s.name() + ": " + count + " events outside the sensor, but dropped() counts "
                + counted + " more than without them: " + f.dropped());
        EventPacket inside = new EventPacket(rd.passed().size() + 1);
        for (int i = 0; i < rd.passed().size(); i++) {
            if (ConformanceStream.inside(rd.passed(), i, s.geometry())) inside.addFrom(rd.passed(), i);
        }
        assertSame(rc.toRun(), new Run(inside, rd.rows()), f.name() + " on " + s.name()
                + ": events outside the sensor changed the events passed inside it or the results");
    }

    static String kindNames(EventFilter f) {
        List<String> n = new ArrayList<>();
        for (ResultKind<?> k : f.results().kinds()) n.add(k.name());
        return n.toString();
    }

    /** Fails with {@code what} and the first difference when the runs passed other events or gave other results. */
    static void assertSame(Run expected, Run actual, String what) {
        EventPacket a = expected.passed();
        EventPacket b = actual.passed();
        if (!a.contentEquals(b)) {
            int i = 0;
            while (i < Math.min(a.size(), b.size()) && a.t(i) == b.t(i) && a.x(i) == b.x(i) && a.y(i) == b.y(i) && a.on(i) == b.on(i)) i++;
            fail(what + ": passed " + b.size() + " events instead of " + a.size() + ", first difference at passed event " + i
                    + " (" + event(a, i) + " expected, " + event(b, i) + ")");
        }
        if (!expected.results().equals(actual.results())) {
            String[] x = expected.results().split("\n", -1);
            String[] y = actual.results().split("\n", -1);
            int i = 0;
            while (i < Math.min(x.length, y.length) && x[i].equals(y[i])) i++;
            fail(what + ": results differ at row " + i + " of " + x.length + ": expected '" + (i < x.length ? x[i] : "<end>")
                    + "', got '" + (i < y.length ? y[i] : "<end>") + "'");
        }
    }

    private static String event(EventPacket p, int i) {
        return i < p.size() ? "t=" + p.t(i) + " x=" + p.x(i) + " y=" + p.y(i) + " on=" + p.on(i) : "none";
    }
}
