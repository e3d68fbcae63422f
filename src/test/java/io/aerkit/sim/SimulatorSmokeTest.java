package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** End-to-end: bar scenes produce time-ordered events that lie on the true edges. */
class SimulatorSmokeTest {
    @Test
    void rotatingBarEventsLieOnTrueEdges() {
        check(Scenes.create("rotating-bar"));
    }

    @Test
    void translatingBarsEventsLieOnTrueEdges() {
        check(Scenes.create("translating-bars"));
    }

    private static void check(Scene scene) {
        Simulator sim = new Simulator(scene);
        sim.parameters().set("noiseRateHz", "0");
        sim.parameters().set("frameRateHz", "0");
        Batch b = new Batch();
        sim.start(null, 200_000);
        long last = Long.MIN_VALUE;
        long n = 0;
        long far = 0;
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) {
                long t = e.t(i);
                assertTrue(t >= last, "timestamps must not decrease");
                last = t;
                if (i % 37 != 0) continue;
                List<TrueSegment> segs = ((EdgeTruth) scene).edgesAt(t);
                double d = Double.MAX_VALUE;
                for (TrueSegment s : segs) d = Math.min(d, s.distanceToSegment(e.x(i), e.y(i)));
                n++;
                if (d > 1.0) far++;
            }
        }
        assertTrue(n > 100, "events were generated");
        assertTrue(far <= n / 100, far + " of " + n + " events are more than 1 px from every true edge");
    }
}
