package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterConformance;
import org.junit.jupiter.api.Test;

import java.util.HashMap;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Each optimised filter against a brute-force reference written here, on seeded streams. */
class BasicFiltersTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    private static EventPacket runAll(EventFilter f, EventPacket s) {
        f.initialize(G);
        return f.filterPacket(s).copy();
    }

    @Test
    void refractoryMatchesReference() {
        EventPacket s = FilterConformance.randomStream(G, 50_000, 3);
        RefractoryFilter f = new RefractoryFilter();
        f.parameters().set("periodUs", "700");
        EventPacket out = runAll(f, s);
        Map<Integer, Long> last = new HashMap<>();
        EventPacket ref = new EventPacket();
        for (int i = 0; i < s.size(); i++) {
            int key = s.y(i) * G.width() + s.x(i);
            Long l = last.get(key);
            if (l == null || s.t(i) - l >= 700) {
                last.put(key, s.t(i));
                ref.addFrom(s, i);
            }
        }
        assertTrue(ref.size() < s.size() && ref.size() > 0, "the stream must exercise the filter");
        assertTrue(ref.contentEquals(out), "refractory differs from the reference");
    }

    @Test
    void backgroundActivityMatchesReference() {
        EventPacket s = FilterConformance.randomStream(G, 50_000, 4);
        BackgroundActivityFilter f = new BackgroundActivityFilter();
        f.parameters().set("windowUs", "2000");
        EventPacket out = runAll(f, s);
        EventPacket ref = new EventPacket();
        for (int i = 0; i < s.size(); i++) {
            boolean pass = false;
            for (int j = i - 1; j >= 0 && s.t(i) - s.t(j) <= 2000; j--) {
                int dx = Math.abs(s.x(j) - s.x(i));
                int dy = Math.abs(s.y(j) - s.y(i));
                if (dx <= 1 && dy <= 1 && (dx | dy) != 0) { pass = true; break; }
            }
            if (pass) ref.addFrom(s, i);
        }
        assertTrue(ref.size() < s.size() && ref.size() > 0, "the stream must exercise the filter");
        assertTrue(ref.contentEquals(out), "ba differs from the reference: " + ref.size() + " vs " + out.size());
    }

    @Test
    void roiAndPolarity() {
        EventPacket s = FilterConformance.randomStream(G, 20_000, 5);
        RegionOfInterestFilter roi = new RegionOfInterestFilter();
        roi.parameters().set("x", "10");
        roi.parameters().set("y", "20");
        roi.parameters().set("width", "30");
        roi.parameters().set("height", "40");
        EventPacket in = runAll(roi, s);
        roi.parameters().set("invert", "true");
        EventPacket outside = roi.filterPacket(s).copy();
        assertEquals(s.size(), in.size() + outside.size());
        for (int i = 0; i < in.size(); i++) {
            assertTrue(in.x(i) >= 10 && in.x(i) < 40 && in.y(i) >= 20 && in.y(i) < 60);
        }
        PolarityFilter pol = new PolarityFilter();
        EventPacket on = runAll(pol, s);
        assertEquals(s.countOn(), on.size());
        assertEquals(on.size(), on.countOn());
        pol.parameters().set("keep", "off");
        assertEquals(s.size() - s.countOn(), pol.filterPacket(s).size());
        pol.parameters().set("keep", "BOTH");
        assertEquals(s.size(), pol.filterPacket(s).size());
    }

    @Test
    void eventsOutsideTheSensorAreCountedNotLost() {
        EventPacket s = new EventPacket();
        s.add(10, 5, 5, true);
        s.add(20, 240, 5, true);
        s.add(30, -1, 5, true);
        s.add(40, 6, 180, false);
        RefractoryFilter f = new RefractoryFilter();
        assertEquals(1, runAll(f, s).size());
        assertEquals(3, f.dropped().get("outside_sensor"));
        // the selection filters drop them too, also when the selection would take them (an inverted
        // region, both polarities), and count them
        RegionOfInterestFilter roi = new RegionOfInterestFilter();
        roi.parameters().set("width", "3");
        roi.parameters().set("invert", "true");
        EventPacket r = runAll(roi, s);
        assertEquals(1, r.size());
        assertEquals(5, r.x(0));
        assertEquals(3, roi.dropped().get("outside_sensor"));
        PolarityFilter pol = new PolarityFilter();
        pol.parameters().set("keep", "BOTH");
        EventPacket p = runAll(pol, s);
        assertEquals(1, p.size());
        assertEquals(10, p.t(0));
        assertEquals(3, pol.dropped().get("outside_sensor"));
    }

    @Test
    void invalidParameterIsRefusedWithNameAndRange() {
        RefractoryFilter f = new RefractoryFilter();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> f.parameters().set("periodUs", "-5"));
        assertTrue(e.getMessage().contains("refractory.periodUs") && e.getMessage().contains("0..60000000"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> f.parameters().set("periodUs", "abc"));
        assertTrue(e.getMessage().contains("refractory.periodUs"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> f.parameters().set("nope", "1"));
        assertTrue(e.getMessage().contains("periodUs"), e.getMessage());
    }
}
