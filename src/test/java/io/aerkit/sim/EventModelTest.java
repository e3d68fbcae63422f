package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Statistical and exact checks of the ESIM pixel model on scenes whose intensities are known. */
class EventModelTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    /** Bars moving down over a white background: every pixel the long bar passes sees white → black → white. */
    private static Simulator bars(double sigma, long refractoryUs, double noiseHz) {
        Scene s = Scenes.create("translating-bars");
        s.parameters().set("speedPxPerS", "400");
        s.parameters().set("startPx", "-120");
        Simulator sim = new Simulator(s);
        sim.parameters().set("thresholdSigma", Double.toString(sigma));
        sim.parameters().set("refractoryUs", Long.toString(refractoryUs));
        sim.parameters().set("noiseRateHz", Double.toString(noiseHz));
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.parameters().set("seed", "11");
        return sim;
    }

    @Test
    void eventsPerPixelAlongAMovingEdgeAreDeltaLOverC() {
        Simulator sim = bars(0.03, 0, 0);
        // 0.6 s at 400 px/s: the pair moves 240 px, so the long bar wholly crosses the central rows
        sim.start(G, 600_000);
        int[] on = new int[G.pixels()];
        int[] off = new int[G.pixels()];
        int[] firstPol = new int[G.pixels()];
        java.util.Arrays.fill(firstPol, -1);
        Batch b = new Batch();
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) {
                int p = e.y(i) * G.width() + e.x(i);
                if (e.on(i)) on[p]++; else off[p]++;
                if (firstPol[p] < 0) firstPol[p] = e.on(i) ? 1 : 0;
            }
        }
        double deltaL = Math.log(1e-3 + 1.0) - Math.log(1e-3 + 0.1);
        double sumOff = 0;
        int n = 0;
        // columns passed only by the long bar (x = 119.5 ± 65; the short bar spans 119.5 ± 35)
        for (int y = 60; y <= 120; y++) {
            for (int x = 60; x <= 82; x++) {
                int p = y * G.width() + x;
                EventModel m = sim.model();
                // the reference starts at L(0), so the leading (darkening) edge gives exactly floor(ΔL / C_off)
                assertEquals((int) Math.floor(deltaL / m.thresholdOff(p) + 1e-6), off[p], "OFF events at " + x + "," + y);
                assertEquals(0, firstPol[p], "a darkening edge starts with OFF at " + x + "," + y);
                // the trailing edge brings L back to L(0), k·C_off above the reference: floor(k·C_off / C_on) ON events
                assertEquals((int) Math.floor(off[p] * m.thresholdOff(p) / m.thresholdOn(p) + 1e-6), on[p], "ON events at " + x + "," + y);
                sumOff += off[p];
                n++;
            }
        }
        double mean = sumOff / n;
        double expect = deltaL / 0.2;
        assertTrue(Math.abs(mean - expect) < 1.0, "mean OFF events per pixel " + mean + " vs ΔL/C " + expect);
    }

    @Test
    void timestampsNonDecreasingWithNoiseAndRefractory() {
        Simulator sim = bars(0.05, 200, 5);
        sim.start(G, 300_000);
        Batch b = new Batch();
        long last = Long.MIN_VALUE;
        long count = 0;
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) {
                assertTrue(e.t(i) >= last, "event " + count + " goes back in time");
                last = e.t(i);
                count++;
            }
        }
        assertTrue(count > 10_000);
        assertTrue(sim.dropped().get("refractory") > 0, "a 200 µs refractory period drops events at 400 px/s");
    }

    @Test
    void refractoryPeriodIsRespectedPerPixel() {
        Simulator sim = bars(0.03, 300, 0);
        sim.start(G, 300_000);
        long[] lastT = new long[G.pixels()];
        java.util.Arrays.fill(lastT, Long.MIN_VALUE / 2);
        Batch b = new Batch();
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) {
                int p = e.y(i) * G.width() + e.x(i);
                assertTrue(e.t(i) - lastT[p] >= 300, "two events within 300 µs at pixel " + p);
                lastT[p] = e.t(i);
            }
        }
    }

    @Test
    void staticSceneYieldsOnlyTheNoiseRate() {
        Scene s = Scenes.create("rotating-bar");
        s.parameters().set("speedDegPerS", "0");
        Simulator sim = new Simulator(s);
        sim.parameters().set("noiseRateHz", "2");
        sim.parameters().set("frameRateHz", "0");
        sim.start(G, 1_000_000);
        Batch b = new Batch();
        long n = 0;
        long on = 0;
        while (sim.next(b)) {
            n += b.events().size();
            on += b.events().countOn();
        }
        double expect = 2.0 * G.pixels();
        // Poisson: 5 standard deviations
        assertTrue(Math.abs(n - expect) < 5 * Math.sqrt(expect), "noise events " + n + " vs " + expect);
        assertTrue(Math.abs(on - n / 2.0) < 5 * Math.sqrt(n / 4.0), "noise polarity is balanced: " + on + " of " + n);

        sim.parameters().set("noiseRateHz", "0");
        sim.start(G, 300_000);
        long quiet = 0;
        while (sim.next(b)) quiet += b.events().size();
        assertEquals(0, quiet, "a static scene without noise yields no events");
    }

    @Test
    void sameSeedSameStreamOtherSeedOtherStream() {
        EventPacket a = collect(bars(0.03, 50, 1), 1);
        EventPacket a2 = collect(bars(0.03, 50, 1), 1);
        EventPacket c = collect(bars(0.03, 50, 1), 2);
        assertTrue(a.contentEquals(a2), "a seed reproduces the stream");
        assertTrue(!a.contentEquals(c), "another seed changes thresholds and noise");
    }

    private static EventPacket collect(Simulator sim, long seed) {
        sim.parameters().set("seed", Long.toString(seed));
        sim.start(G, 100_000);
        EventPacket all = new EventPacket();
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        return all;
    }
}
