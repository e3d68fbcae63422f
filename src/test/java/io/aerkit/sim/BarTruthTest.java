package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The rendered bars' edges against the truth segments. Along a pixel line crossing one edge, the
 * summed dark coverage of the pixels equals the distance from the far end of the window to the
 * edge's crossing of that line's centre (exact for a straight edge), and the 50 % level lies at the
 * edge; both are compared with the truth.
 */
class BarTruthTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    @Test
    void rotatingBarLongEdgesMatchTruthAtManyAngles() {
        Scene s = Scenes.create("rotating-bar");
        s.parameters().set("speedDegPerS", "37.3");
        s.prepare(G, 1);
        check(s, 1.0, 0.1, 0, 1);
    }

    @Test
    void rotatingBarEdgesMatchTruthAtOtherSpeedsAndStartAngles() {
        for (String[] v : new String[][] {{"91.7", "13"}, {"-203.3", "-71.9"}, {"719.1", "45"}}) {
            Scene s = Scenes.create("rotating-bar");
            s.parameters().set("speedDegPerS", v[0]);
            s.parameters().set("startAngleDeg", v[1]);
            s.prepare(G, 1);
            check(s, 1.0, 0.1, 0, 1);
        }
    }

    @Test
    void translatingBarsEdgesMatchTruth() {
        Scene s = Scenes.create("translating-bars");
        s.parameters().set("directionDeg", "80");
        s.parameters().set("barAngleDeg", "-10");
        s.parameters().set("startPx", "-40");
        s.prepare(G, 1);
        check(s, 1.0, 0.1, 0, 5);
    }

    @Test
    void translatingBarsEdgesMatchTruthAtOtherAngles() {
        for (String[] v : new String[][] {{"33", "57.3"}, {"-120", "29"}, {"171", "-83.5"}}) {
            Scene s = Scenes.create("translating-bars");
            s.parameters().set("directionDeg", v[0]);
            s.parameters().set("barAngleDeg", v[1]);
            s.parameters().set("speedPxPerS", "137.1");
            s.parameters().set("startPx", "-40");
            s.prepare(G, 1);
            check(s, 1.0, 0.1, 0, 5);
        }
    }

    /** Checks edges with ids a and b at 40 instants, on the pixel lines crossing their middle part. */
    private static void check(Scene s, double white, double black, int a, int b) {
        float[] img = new float[G.pixels()];
        double worstArea = 0;
        double worstHalf = 0;
        int lines = 0;
        for (int k = 0; k < 40; k++) {
            double t = k * 97_000.0 + 123.4;
            s.render(t, img);
            for (TrueSegment e : ((EdgeTruth) s).edgesAt(t)) {
                if (e.id() != a && e.id() != b) continue;
                double dx = e.x1() - e.x0();
                double dy = e.y1() - e.y0();
                boolean steep = Math.abs(dy) > Math.abs(dx);
                // pixel lines through the middle 60 % of the edge, scanning along the more perpendicular axis
                for (double u = 0.2; u <= 0.8; u += 0.05) {
                    double px = e.x0() + u * dx;
                    double py = e.y0() + u * dy;
                    int line = (int) Math.round(steep ? py : px);
                    if (line < 1 || line >= (steep ? G.height() - 1 : G.width() - 1)) continue;
                    // exact crossing of the edge with the centre of this pixel line
                    double cross = steep ? e.x0() + (line - e.y0()) * dx / dy : e.y0() + (line - e.x0()) * dy / dx;
                    int lo = (int) Math.floor(cross) - 3;
                    int hi = (int) Math.floor(cross) + 4;
                    if (lo < 0 || hi >= (steep ? G.width() : G.height())) continue;
                    double vLo = value(img, steep, line, lo);
                    double vHi = value(img, steep, line, hi);
                    if (Math.abs(Math.abs(vHi - vLo) - (white - black)) > 1e-4) continue; // window must span exactly one edge
                    boolean darkHigh = vHi < vLo;
                    double dark = 0;
                    for (int i = lo; i <= hi; i++) dark += (white - value(img, steep, line, i)) / (white - black);
                    double est = darkHigh ? hi + 0.5 - dark : lo - 0.5 + dark;
                    worstArea = Math.max(worstArea, Math.abs(est - cross));
                    double mid = 0.5 * (white + black);
                    for (int i = lo; i < hi; i++) {
                        double v0 = value(img, steep, line, i);
                        double v1 = value(img, steep, line, i + 1);
                        if ((v0 - mid) * (v1 - mid) <= 0 && v0 != v1) {
                            worstHalf = Math.max(worstHalf, Math.abs(i + (v0 - mid) / (v0 - v1) - cross));
                            break;
                        }
                    }
                    lines++;
                }
            }
        }
        assertTrue(lines > 400, "enough pixel lines were checked: " + lines);
        // float pixels: the sum of ~8 coverages is exact to a few float ulps (worst measured 1.9e-7 px
        // over the eight configurations here); 1e-6 leaves a margin and still fails on any real error
        assertEquals(0, worstArea, 1e-6, "coverage-area edge position vs truth (px), " + s.name() + " " + s.parameters().values());
        // the 50 % level of a linear interpolation between pixel values is only an estimate (worst 0.086 px)
        assertEquals(0, worstHalf, 0.1, "50 % crossing vs truth (px)");
    }

    private static double value(float[] img, boolean alongRow, int line, int i) {
        return alongRow ? img[line * G.width() + i] : img[i * G.width() + line];
    }

    @Test
    void framesAverageOverTheExposureSoFastBarsBlur() {
        Scene s = Scenes.create("translating-bars");
        s.parameters().set("speedPxPerS", "1000");
        s.parameters().set("startPx", "-30");
        Simulator sim = new Simulator(s);
        sim.parameters().set("frameRateHz", "50");
        sim.parameters().set("exposureUs", "10000");
        sim.start(G, 20_000);
        Batch b = new Batch();
        Frame f = null;
        while (sim.next(b)) if (!b.frames().isEmpty()) f = b.frames().get(0);
        assertEquals(10_000, f.timestampUs());
        assertEquals(5_000, f.exposureStartUs());
        // column through the long bar only: the leading edge smears over v·exposure = 10 px
        int x = 70;
        int ramp = 0;
        for (int y = 0; y < G.height(); y++) {
            int v = f.sample(x, y, 0);
            if (v > 0.1 * 255 + 8 && v < 255 - 8) ramp++;
        }
        // two edges of the bar, each blurred over ~10 px (the bar is 10 px wide: the blurs meet)
        assertTrue(ramp >= 16 && ramp <= 22, "blurred pixels in the column: " + ramp);
        // at the exposure midpoint the blurred profile is centred on the true edge positions
        double[] c = new double[G.height()];
        for (int y = 0; y < G.height(); y++) c[y] = (255 - f.sample(x, y, 0)) / (255 * 0.9);
        double mass = 0;
        double moment = 0;
        for (int y = 0; y < G.height(); y++) { mass += c[y]; moment += c[y] * y; }
        RigidMotion m = ((MotionTruth) s).motionAt(f.timestampUs());
        double barCentreY = m.tyPx() + 25; // the long bar sits gapPx/2 below the pair's centre
        assertEquals(barCentreY, moment / mass, 0.1, "centroid of the blurred bar at the frame timestamp");
    }
}
