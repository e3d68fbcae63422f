package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.Parameter;
import io.aerkit.pipeline.ResultKind;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@code bufferSize} (and {@code pixelsPerBufferedEvent}, which sizes the buffer with it) of elised and support-regions is structural: its descriptor says so, a new
 * value set between packets changes nothing until the next reset (the results go on exactly as
 * without the change), and after the reset the filter does what a fresh one with the new value
 * does. The other parameters of the three lines filters are not structural.
 */
class LinesFiltersStructuralTest {
    @Test
    void bufferSizeTakesEffectAtReset() {
        SimRun.Simulated bar = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 80_000);
        EventPacket ev = bar.events();
        int half = ev.size() / 2;
        for (Supplier<EventFilter> factory : List.<Supplier<EventFilter>>of(ElisedFilter::new, SupportRegionsFilter::new)) {
            EventFilter plain = factory.get(), changed = factory.get();
            assertTrue(changed.parameters().get("bufferSize").structural(), changed.name() + ": bufferSize is structural");
            assertTrue(changed.parameters().get("pixelsPerBufferedEvent").structural(), changed.name() + ": pixelsPerBufferedEvent is structural");
            for (Parameter p : changed.parameters().list())
                if (!p.name().equals("bufferSize") && !p.name().equals("pixelsPerBufferedEvent")) assertFalse(p.structural(), changed.name() + "." + p.name() + " is not structural");
            plain.initialize(bar.geometry());
            changed.initialize(bar.geometry());
            List<String> a = new ArrayList<>(), b = new ArrayList<>();
            subscribe(plain, a);
            subscribe(changed, b);
            feed(plain, ev, 0, half);
            feed(changed, ev, 0, half);
            changed.parameters().set("bufferSize", "500");
            feed(plain, ev, half, ev.size());
            feed(changed, ev, half, ev.size());
            assertTrue(a.size() > 50, changed.name() + ": too few rows " + a.size());
            assertEquals(a, b, changed.name() + ": a new bufferSize changes nothing before the reset");
            // after the reset: as a fresh filter with bufferSize=500
            changed.reset();
            EventFilter fresh = factory.get();
            fresh.parameters().set("bufferSize", "500");
            fresh.initialize(bar.geometry());
            List<String> c = new ArrayList<>(), d = new ArrayList<>();
            changed.results().unsubscribeAll();
            subscribe(changed, c);
            subscribe(fresh, d);
            feed(changed, ev, 0, ev.size());
            feed(fresh, ev, 0, ev.size());
            assertEquals(d, c, changed.name() + ": after the reset, as a fresh filter with the new value");
            assertNotEquals(a, c, changed.name() + ": the new buffer size changes the results");
        }
        for (Parameter p : new OrientationFilter().parameters().list()) assertFalse(p.structural(), "orientation." + p.name());
    }

    private static void feed(EventFilter f, EventPacket ev, int from, int to) {
        for (int i = from; i < to; i += 3000) f.filterPacket(ev.slice(i, Math.min(to, i + 3000)));
    }

    private static void subscribe(EventFilter f, List<String> rows) {
        for (ResultKind<?> k : f.results().kinds()) sub(f, k, rows);
    }

    private static <R extends io.aerkit.pipeline.Result> void sub(EventFilter f, ResultKind<R> k, List<String> rows) {
        f.results().subscribe(k, r -> rows.addAll(LinesFiltersStateTest.fullRows(r)));
    }
}
