package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The ¼ px sampling is fine enough: sampling five times finer changes neither the number of events
 * nor their mean time materially; and the rasteriser conserves area for any polygon.
 */
class SamplingConvergenceTest {
    private static long[] stats(double maxStepPx) {
        Scene s = Scenes.create("rotating-star");
        s.parameters().set("accelerationDegPerS2", "20000");
        Simulator sim = new Simulator(s);
        sim.parameters().set("noiseRateHz", "0");
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.parameters().set("refractoryUs", "0");
        sim.parameters().set("maxStepPx", Double.toString(maxStepPx));
        sim.start(SensorGeometry.DAVIS240, 100_000);
        Batch b = new Batch();
        long n = 0;
        long sumT = 0;
        long on = 0;
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++) sumT += e.t(i);
            n += e.size();
            on += e.countOn();
        }
        return new long[]{n, sumT / Math.max(1, n), on};
    }

    @Test
    void finerSamplingChangesLittle() {
        long[] coarse = stats(0.25);
        long[] fine = stats(0.05);
        assertTrue(coarse[0] > 50_000, "events: " + coarse[0]);
        assertEquals(1.0, (double) coarse[0] / fine[0], 0.01, "event count, ¼ px vs 1/20 px sampling");
        assertEquals(1.0, (double) coarse[2] / fine[2], 0.01, "ON count");
        assertEquals(fine[1], coarse[1], 100, "mean event time (µs)");
    }

    @Property(tries = 200, seed = "42")
    void coverageSumsToThePolygonAreaInsideTheImage(@ForAll @DoubleRange(min = -5, max = 35) double cx,
                                                    @ForAll @DoubleRange(min = -5, max = 25) double cy,
                                                    @ForAll @DoubleRange(min = 0.2, max = 15) double r,
                                                    @ForAll @IntRange(min = 3, max = 9) int n,
                                                    @ForAll @DoubleRange(min = 0, max = 6.3) double a0) {
        int w = 30;
        int h = 20;
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int k = 0; k < n; k++) {
            xs[k] = cx + r * Math.cos(a0 + 2 * Math.PI * k / n);
            ys[k] = cy + r * Math.sin(a0 + 2 * Math.PI * k / n) * 0.6;
        }
        CoverageRaster raster = new CoverageRaster(w, h);
        float[] img = new float[w * h];
        raster.fillPolygon(xs, ys, n, 1);
        raster.addTo(img);
        double sum = 0;
        for (float v : img) {
            assertTrue(v >= -1e-5 && v <= 1 + 1e-5, "coverage in [0, 1]: " + v);
            sum += v;
        }
        double expect = CoverageRasterTest.clippedArea(xs, ys, -0.5, -0.5, w - 0.5, h - 0.5);
        assertEquals(expect, sum, 1e-3 * Math.max(1, expect));
    }
}
