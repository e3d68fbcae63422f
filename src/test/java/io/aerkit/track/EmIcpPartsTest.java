package io.aerkit.track;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.Rotations;
import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The parts of emicp: the template's rotation through K Rᵀ K⁻¹, and EM-ICP's flow on a corner moved at a known velocity. */
class EmIcpPartsTest {
    /** A camera rolling by θ about its optical axis turns a still point's image by −θ about the principal point. */
    @Test
    void rollTurnsTheImageAboutThePrincipalPoint() {
        CameraCalibration c = CameraCalibration.of(210, 210, 118.5, 91.25, CameraCalibration.Distortion.NONE, new double[0], 240, 180, "test");
        RotationWarp w = new RotationWarp(c, 240, 180);
        double th = Math.toRadians(25);
        w.prepare(Rotations.fromQuaternion(Math.cos(th / 2), 0, 0, Math.sin(th / 2)));
        double[] out = new double[2];
        double px = 160;
        double py = 40;
        w.map(px, py, out);
        double dx = px - 118.5;
        double dy = py - 91.25;
        assertEquals(118.5 + Math.cos(-th) * dx - Math.sin(-th) * dy, out[0], 1e-9);
        assertEquals(91.25 + Math.sin(-th) * dx + Math.cos(-th) * dy, out[1], 1e-9);
        // a pan about the camera's y axis moves the principal point by fx·tan(φ) along −x
        double ph = Math.toRadians(5);
        w.prepare(Rotations.fromQuaternion(Math.cos(ph / 2), 0, Math.sin(ph / 2), 0));
        w.map(118.5, 91.25, out);
        assertEquals(118.5 - 210 * Math.tan(ph), out[0], 1e-9);
        assertEquals(91.25, out[1], 1e-9);
    }

    /** Events of an L corner moving at (150, −90) px/s: EM-ICP's windows follow it to within a tenth of a pixel. */
    @Test
    void flowOfAMovingCorner() {
        double vx = 150e-6;
        double vy = -90e-6;
        double cx = 100.3;
        double cy = 80.6;
        int n = 58;
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n / 2; i++) {
            xs[i] = cx + 0.5 * i;
            ys[i] = cy;
            xs[n / 2 + i] = cx;
            ys[n / 2 + i] = cy + 0.5 * i;
        }
        EmIcpTracker.Settings s = new EmIcpTracker.Settings();
        EmIcpTracker tr = new EmIcpTracker(240, 180, 29, 600, s);
        long[] lastUpdate = {0};
        EmIcpTracker.Sink sink = (f, t) -> lastUpdate[0] = t;
        tr.add(0, cx, cy, xs, ys, n, 0, null, sink);
        SplittableRandom rng = new SplittableRandom(3);
        for (long t = 0; t < 120_000; t += 50) {
            double along = rng.nextDouble(0, 14);
            boolean horizontal = rng.nextBoolean();
            double x = cx + vx * t + (horizontal ? along : 0);
            double y = cy + vy * t + (horizontal ? 0 : along);
            // dithered to the pixel grid: round(x + U(−½, ½)) has mean x, so the grid adds noise, not bias
            tr.event(t, (int) Math.round(x + rng.nextDouble(-0.5, 0.5)), (int) Math.round(y + rng.nextDouble(-0.5, 0.5)), null, sink);
        }
        assertEquals(1, tr.features().size(), "the corner is still tracked");
        EmIcpTracker.Feature f = tr.features().get(0);
        assertTrue(tr.windows() >= 8, "windows " + tr.windows()); // 2 px at 175 px/s: one every 11.4 ms
        long t = lastUpdate[0];
        assertTrue(t > 100_000, "last update at " + t);
        assertEquals(cx + vx * t, f.x(), 0.1, "x at " + t);
        assertEquals(cy + vy * t, f.y(), 0.1, "y at " + t);
        assertEquals(150, f.flowX(), 15);
        assertEquals(-90, f.flowY(), 15);
    }
}
