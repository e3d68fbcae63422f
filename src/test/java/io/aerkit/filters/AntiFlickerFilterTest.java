package io.aerkit.filters;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** antiflicker on the translating bars beside two lamps blinking at 100 Hz, scored by the events' labels. */
class AntiFlickerFilterTest {
    private static LabelledStream barsAndLamps() {
        return new LabelledStream.Builder("translating-bars", 1_000_000, 5)
                .lamp(200, 20, 30, 30, 100, 1_500)
                .lamp(5, 120, 30, 30, 100, 6_200)
                .build();
    }

    @Test
    void removesTheLampsAndKeepsTheBars() {
        LabelledStream s = barsAndLamps();
        AntiFlickerFilter f = new AntiFlickerFilter();
        boolean[] pass = s.passed(f, 4096);
        double lamps = s.removed(pass, LabelledStream.LAMP, 0);
        double bars = s.removed(pass, LabelledStream.SCENE, 0);
        System.out.printf("antiflicker on %s: lamps %.4f removed, bars %.4f%n", s, lamps, bars);
        assertTrue(lamps >= 0.95, "lamp events removed: " + lamps);
        assertTrue(bars <= 0.02, "bar events removed: " + bars);
        long lampEvents = Math.round(lamps * s.count(LabelledStream.LAMP));
        long barEvents = Math.round(bars * s.count(LabelledStream.SCENE));
        assertEquals(lampEvents + barEvents, f.dropped().get("flicker"), "every removal counted as flicker");
    }

    @Test
    void removesTheRenderedLampsOfTheFlickerBarsScene() {
        // the generator's flicker-bars: lamps rendered through the event model (a dip of the light
        // each 10 ms), every event labelled by the scene (1 lamp, 0 bars and noise)
        io.aerkit.sim.Simulator sim = new io.aerkit.sim.Simulator(io.aerkit.sim.Scenes.create("flicker-bars"));
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.start(null, 1_000_000);
        AntiFlickerFilter f = new AntiFlickerFilter();
        f.initialize(sim.geometry());
        io.aerkit.event.Batch b = new io.aerkit.event.Batch();
        long[] in = new long[2], out = new long[2];
        int labelled = 0;
        while (sim.next(b)) {
            io.aerkit.event.EventPacket e = b.events();
            io.aerkit.event.EventPacket kept = f.filterPacket(e);
            // the output keeps the input's order: walk both, the label of each input event from the scene's labels
            int j = 0;
            for (int i = 0; i < e.size(); i++) {
                int lab = sim.labels().get(labelled + i);
                in[lab]++;
                if (j < kept.size() && kept.t(j) == e.t(i) && kept.x(j) == e.x(i) && kept.y(j) == e.y(i) && kept.on(j) == e.on(i)) {
                    out[lab]++;
                    j++;
                }
            }
            assertEquals(kept.size(), j, "every kept event found in order");
            labelled += e.size();
        }
        double lamps = 1 - (double) out[1] / in[1], bars = 1 - (double) out[0] / in[0];
        System.out.printf("antiflicker on flicker-bars: %d lamp events, %.4f removed; %d others, %.4f removed%n", in[1], lamps, in[0], bars);
        assertTrue(lamps >= 0.95, "lamp events removed: " + lamps);
        assertTrue(bars <= 0.02, "bar events removed: " + bars);
        assertEquals(in[0] + in[1] - out[0] - out[1], f.dropped().get("flicker"), "every removal counted as flicker");
    }

    @Test
    void outsideTheBandNothingIsRemoved() {
        LabelledStream s = barsAndLamps();
        AntiFlickerFilter f = new AntiFlickerFilter();
        f.parameters().set("minFreqHz", "150");
        boolean[] pass = s.passed(f, 1000);
        assertEquals(0.0, s.removed(pass, LabelledStream.LAMP, 0), "a 100 Hz lamp below a 150 Hz band");
        assertEquals(0, f.dropped().get("flicker"));
    }

    @Test
    void aPixelThatStopsBlinkingPassesAgain() {
        AntiFlickerFilter f = new AntiFlickerFilter();
        f.initialize(io.aerkit.event.SensorGeometry.DVS128);
        io.aerkit.event.EventPacket p = new io.aerkit.event.EventPacket();
        for (int k = 0; k < 10; k++) {               // 100 Hz: OFF at the dip, ON 2 ms later
            p.add(k * 10_000L, 7, 9, false);
            p.add(k * 10_000L + 2_000, 7, 9, true);
        }
        p.add(200_000, 7, 9, false);                 // long after the last dip
        p.add(202_000, 7, 9, true);
        io.aerkit.event.EventPacket out = f.filterPacket(p).copy();
        // dip 0 follows no ON event, so the transitions start at dip 1; dip 4 completes 3 periods:
        // dips 0..3 pass (8 events), dips 4..9 are removed (12), the late pair passes again
        assertEquals(8 + 2, out.size(), out.toString());
        assertEquals(12, f.dropped().get("flicker"));
        assertEquals(30_000, out.t(6));
        assertEquals(200_000, out.t(out.size() - 2));
    }
}
