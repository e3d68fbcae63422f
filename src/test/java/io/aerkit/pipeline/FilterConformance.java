package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The checks every filter must pass, as static methods so that both the suite over all registered
 * filters ({@link AllFiltersConformanceTest}) and per-filter subclasses of
 * {@link EventFilterContractTest} (with a stream that exercises the algorithm) can run them.
 */
public final class FilterConformance {
    private FilterConformance() { }

    /** What one run of a filter over a stream produced: passed events and every result as text rows. */
    public record Run(EventPacket passed, String results) { }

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
        if (initialize) f.initialize(g);
        StringBuilder rows = new StringBuilder();
        f.results().unsubscribeAll();
        for (ResultKind<?> k : f.results().kinds()) subscribe(f, k, rows);
        EventPacket passed = new EventPacket(Math.max(16, stream.size()));
        int pos = 0;
        int c = 0;
        while (pos < stream.size()) {
            int len = Math.min(stream.size() - pos, Math.max(1, packetSizes[c++ % packetSizes.length]));
            EventPacket out = f.filterPacket(stream.slice(pos, pos + len));
            passed.addAll(out);
            pos += len;
        }
        f.finish();
        f.results().unsubscribeAll();
        return new Run(passed, rows.toString());
    }

    private static <R extends Result> void subscribe(EventFilter f, ResultKind<R> k, StringBuilder rows) {
        f.results().subscribe(k, r -> {
            rows.append(k.name()).append(':');
            k.appendRows(r, rows);
        });
    }

    public static void emptyPacket(Supplier<? extends EventFilter> factory, SensorGeometry g) {
        EventFilter f = factory.get();
        f.initialize(g);
        EventPacket out = f.filterPacket(new EventPacket(0));
        assertEquals(0, out.size(), f.name() + ": an empty packet must give an empty output");
        out = f.filterPacket(new EventPacket(4).slice(0, 0));
        assertEquals(0, out.size(), f.name() + ": an empty view must give an empty output");
    }

    public static void resetRestoresInitialState(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        EventFilter f = factory.get();
        Run first = run(f, g, stream, new int[]{4096}, true);
        f.reset();
        Run second = run(f, g, stream, new int[]{4096}, false);
        assertTrue(first.passed().contentEquals(second.passed()), f.name() + ": after reset the filter must pass the same events");
        assertEquals(first.results(), second.results(), f.name() + ": after reset the filter must give the same results");
        Run fresh = run(factory.get(), g, stream, new int[]{4096}, true);
        assertTrue(fresh.passed().contentEquals(second.passed()), f.name() + ": reset must equal a fresh instance");
    }

    public static void inputUnmodified(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        EventPacket copy = stream.copy();
        run(factory.get(), g, stream, new int[]{1000, 7, 3000}, true);
        assertTrue(copy.contentEquals(stream), factory.get().name() + ": the input packet was modified");
    }

    public static void packetSplitInvariance(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        Run whole = run(factory.get(), g, stream, new int[]{stream.size()}, true);
        List<int[]> cuts = new ArrayList<>();
        cuts.add(new int[]{1});
        cuts.add(new int[]{17, 1, 256, 3});
        cuts.add(new int[]{4096});
        for (int[] cut : cuts) {
            EventPacket s = cut[0] == 1 && cut.length == 1 ? stream.slice(0, Math.min(stream.size(), 5000)) : stream;
            Run ref = s == stream ? whole : run(factory.get(), g, s, new int[]{s.size()}, true);
            Run split = run(factory.get(), g, s, cut, true);
            String name = factory.get().name();
            assertTrue(ref.passed().contentEquals(split.passed()),
                    name + ": packets cut as " + java.util.Arrays.toString(cut) + " pass other events than one packet");
            assertEquals(ref.results(), split.results(),
                    name + ": packets cut as " + java.util.Arrays.toString(cut) + " give other results than one packet");
        }
    }

    public static void outputSorted(Supplier<? extends EventFilter> factory, SensorGeometry g, EventPacket stream) {
        Run r = run(factory.get(), g, stream, new int[]{1000}, true);
        EventPacket p = r.passed();
        for (int i = 1; i < p.size(); i++) {
            assertTrue(p.t(i - 1) <= p.t(i), factory.get().name() + ": output not in time order at event " + i);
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
}
