package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.ResultKind;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Events outside the sensor, mixed into a generator stream (at the same times as real events, in
 * the gaps between them, before the first one, and at coordinates just outside, far outside and
 * 0xFFFF), are counted in {@code dropped()} as "outside_sensor", every one of them, and change
 * nothing else: the results of {@code elised}, {@code orientation} and {@code support-regions}
 * (every row, full precision) equal those of the clean stream, elised and support-regions pass
 * every event (they are analysers), and orientation passes exactly what it passes of the clean
 * stream.
 */
class LinesFiltersOutsideSensorTest {
    @Test
    void outsideEventsAreCountedAndChangeNothing() {
        SimRun.Simulated bar = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 100_000);
        SensorGeometry g = bar.geometry();
        EventPacket clean = bar.events();
        EventPacket dirty = new EventPacket(clean.size() + clean.size() / 10);
        int inserted = 0;
        // before the first event, far enough to start another snapshot clock if it counted
        dirty.add(clean.t(0) - 12_345, g.width(), 3, true);
        inserted++;
        for (int i = 0; i < clean.size(); i++) {
            long t = clean.t(i);
            if (i % 37 == 0) {
                int k = (i / 37) % 4;
                int x = k == 0 ? g.width() : k == 1 ? 5 : k == 2 ? g.width() + 1000 : 0xFFFF;
                int y = k == 1 ? g.height() : k == 3 ? 0xFFFF : i % g.height();
                dirty.add(t, x, y, i % 2 == 0);
                inserted++;
            }
            dirty.add(t, clean.x(i), clean.y(i), clean.on(i));
            // in a gap of the stream: between this event and the next
            if (i % 1001 == 0 && i + 1 < clean.size() && clean.t(i + 1) > t + 1) {
                dirty.add(t + 1, g.width() + 7, 0, false);
                inserted++;
            }
        }
        for (Supplier<EventFilter> factory : LinesFiltersStateTest.filters()) {
            EventFilter a = factory.get(), b = factory.get();
            a.initialize(g);
            b.initialize(g);
            List<String> passedA = new ArrayList<>(), passedB = new ArrayList<>();
            List<String> rowsA = run(a, clean, passedA), rowsB = run(b, dirty, passedB);
            String name = a.name() + " " + a.parameters().list().stream().filter(p -> !p.valueAsString().equals(p.defaultAsString()))
                    .map(p -> p.name() + "=" + p.valueAsString()).toList();
            assertTrue(rowsA.size() > 50, name + ": too few result rows for a meaningful check: " + rowsA.size());
            assertEquals(0, a.dropped().total(), name + ": drops of the clean stream");
            assertEquals(inserted, b.dropped().get("outside_sensor"), name + ": outside_sensor");
            assertEquals(inserted, b.dropped().total(), name + ": all drops");
            assertEquals(rowsA.size(), rowsB.size(), name + ": result rows");
            for (int i = 0; i < rowsA.size(); i++) assertEquals(rowsA.get(i), rowsB.get(i), name + ": result row " + i);
            List<String> want = new ArrayList<>();
            if (a instanceof OrientationFilter) want = passedA;
            else for (int i = 0; i < dirty.size(); i++) want.add(dirty.t(i) + " " + dirty.x(i) + " " + dirty.y(i) + " " + dirty.on(i));
            assertEquals(want, passedB, name + ": passed events");
        }
    }

    private static List<String> run(EventFilter f, EventPacket ev, List<String> passed) {
        List<String> rows = new ArrayList<>();
        for (ResultKind<?> k : f.results().kinds()) subscribe(f, k, rows);
        for (int i = 0; i < ev.size(); i += 4096) {
            EventPacket out = f.filterPacket(ev.slice(i, Math.min(ev.size(), i + 4096)));
            for (int j = 0; j < out.size(); j++) passed.add(out.t(j) + " " + out.x(j) + " " + out.y(j) + " " + out.on(j));
        }
        f.finish();
        return rows;
    }

    private static <R extends io.aerkit.pipeline.Result> void subscribe(EventFilter f, ResultKind<R> k, List<String> rows) {
        f.results().subscribe(k, r -> rows.addAll(LinesFiltersStateTest.fullRows(r)));
    }
}
