package io.aerkit.eval;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.EventLabels;
import io.aerkit.sim.MotionTruth;
import io.aerkit.sim.RigidMotion;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import io.aerkit.sim.TrueSegment;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The two scenes of real recordings' failures (slow stop-and-go motion, flickering lamps): their
 * motion, event rates and labels, and the support measure of their true edges reported as segments.
 */
class ChallengeScenesTest {
    /** Simulates the scene with the slow scene's sensor noise, scoring its true edges as segments every 1 ms. */
    private static SegmentSupport truthSupport(Scene scene, long durationUs, double sigma, double noiseHz, long[] events, EventLabels[] labels) {
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.parameters().set("thresholdSigma", Double.toString(sigma));
        sim.parameters().set("noiseRateHz", Double.toString(noiseHz));
        sim.start(null, durationUs);
        SensorGeometry g = sim.geometry();
        SegmentSupport m = new SegmentSupport(g.width(), g.height());
        Batch b = new Batch();
        long next = 1000;
        while (sim.next(b)) {
            EventPacket e = b.events();
            if (!e.isEmpty()) {
                for (; next <= e.lastTimestamp(); next += 1000) m.addSnapshot(truthAsSegments((EdgeTruth) scene, next, g));
            }
            m.addEvents(e);
            events[0] += e.size();
        }
        m.finish();
        labels[0] = sim.labels();
        return m;
    }

    private static SegmentSnapshot truthAsSegments(EdgeTruth truth, long t, SensorGeometry g) {
        List<TrueSegment> edges = truth.edgesAt(t);
        int n = 0;
        double[] c = new double[4 * edges.size()];
        for (TrueSegment raw : edges) {
            TrueSegment e = raw.clippedTo(g);
            if (e == null) continue;
            c[4 * n] = e.x0() + 0.5; c[4 * n + 1] = e.y0() + 0.5; c[4 * n + 2] = e.x1() + 0.5; c[4 * n + 3] = e.y1() + 0.5;
            n++;
        }
        return new SegmentSnapshot(t, n, new long[n], c, new int[n], new long[n]);
    }

    @Test
    void stopAndGoSquareMovesSlowlyPausesAndItsTrueEdgesAreSupported() {
        Scene s = Scenes.create("stop-and-go-square");
        s.prepare(s.defaultGeometry(), 1);
        RigidMotion moving = ((MotionTruth) s).motionAt(500_000), paused = ((MotionTruth) s).motionAt(1_250_000);
        double v = Math.hypot(moving.vxPxPerS(), moving.vyPxPerS());
        assertTrue(v >= 30 && v <= 50.0001, "peak speed mid-move: " + v);
        assertEquals(0, Math.hypot(paused.vxPxPerS(), paused.vyPxPerS()), 1e-12, "paused");
        assertEquals(((MotionTruth) s).motionAt(1_000_000).txPx(), ((MotionTruth) s).motionAt(1_499_999).txPx(), 1e-12);
        for (double t = 0; t < 20e6; t += 10_000) {
            for (TrueSegment e : ((EdgeTruth) s).edgesAt(t)) {
                assertTrue(e.clippedTo(s.defaultGeometry()) != null && Math.abs(e.clippedTo(s.defaultGeometry()).length() - 40) < 1e-9,
                        "the whole square stays in view at " + t);
            }
        }
        long[] n = new long[1];
        EventLabels[] l = new EventLabels[1];
        SegmentSupport m = truthSupport(Scenes.create("stop-and-go-square"), 3_000_000, 0.05, 0.2, n, l);
        double rate = n[0] / 3.0;
        System.out.println("stop-and-go-square: " + n[0] + " events in 3 s; its true edges as segments: " + m.report());
        assertTrue(rate > 7000 && rate < 14000, "about 10 k events/s: " + rate);
        // the true edges keep their support (the window follows the activity) well above chance
        assertTrue(m.support() >= 0.85, m.report().toString());
        assertTrue(m.support() >= m.chance() + 0.4, m.report().toString());
    }

    @Test
    void flickerBarsLampsFireAllAtOnceBesideTheBarsWhoseEdgesAreTheTruth() {
        Scene s = Scenes.create("flicker-bars");
        long[] n = new long[1];
        EventLabels[] l = new EventLabels[1];
        SegmentSupport m = truthSupport(s, 100_000, 0.03, 0.1, n, l);
        assertEquals(8, ((EdgeTruth) s).edgesAt(50_000).size(), "the bars' edges only");
        long lamp = 0;
        for (int i = 0; i < l[0].size(); i++) lamp += l[0].get(i);
        double share = (double) lamp / n[0];
        System.out.println("flicker-bars: " + n[0] + " events in 0.1 s, " + lamp + " of the lamps; the bars' true edges as segments: " + m.report());
        assertTrue(share > 0.1 && share < 0.5, "lamp events: " + share);
        assertTrue(m.support() >= 0.95, m.report().toString());
    }
}
