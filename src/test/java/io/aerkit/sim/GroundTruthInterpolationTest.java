package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * docs/ground-truth.md's "Between samples": for every scene {@link Scenes} registers, with its
 * default parameters over the CLI's default 2 s and the default 1 ms interval, every position the
 * truth file gives between samples (edge endpoints, vertices, marker and object corners, and points
 * carried by the rigid motion) is within 1e-3 px of the live scene's, except the rotating star
 * once it turns faster than ~600 °/s, whose bound is the chord of its tips' arc. Sample intervals
 * across a periodic scene's wrap-around are left out here (the file extrapolates there;
 * {@code GroundTruthFileTest.wrapAroundIsNotInterpolatedAcross} covers them).
 */
class GroundTruthInterpolationTest {
    private static final long DURATION_US = 2_000_000;
    private static final long INTERVAL_US = 1000;

    @TempDir
    Path dir;

    @Test
    void everyRegisteredSceneInterpolatesWithin1e3PxAtItsDefaults() throws Exception {
        List<String> names = Scenes.names();
        assertEquals(9, names.size(), "a new scene is checked here too: " + names);
        for (String name : names) {
            Scene s = Scenes.create(name);
            Simulator sim = new Simulator(s);
            sim.parameters().set("frameRateHz", "0");
            sim.parameters().set("imuRateHz", "0");
            sim.start(null, DURATION_US); // prepares the scene; the truth is analytic, no events are needed
            StringWriter w = new StringWriter();
            GroundTruthWriter.write(w, sim, INTERVAL_US);
            Path p = dir.resolve(name + ".json");
            Files.writeString(p, w.toString());
            GroundTruth gt = GroundTruth.read(p);
            SensorGeometry g = sim.geometry();
            double r = 0.5 * Math.hypot(g.width(), g.height());
            double worst = 0;
            double worstStar = 0;
            int compared = 0;
            for (long k = 0; k < DURATION_US / INTERVAL_US; k++) {
                long t0 = k * INTERVAL_US;
                long t1 = t0 + INTERVAL_US;
                if (wraps(s, t0, t1)) continue;
                for (double f = 0.1; f < 1; f += 0.2) {
                    double t = t0 + f * INTERVAL_US;
                    double e = worstError(s, gt, t, r);
                    compared++;
                    if (s instanceof RotatingStarScene && ((MotionTruth) s).motionAt(t1).omegaDegPerS() > 600) {
                        // linear interpolation cuts the tips' arc: sagitta r·(ω·Δt)²/8 at the interval's top speed
                        double w1 = Math.toRadians(((MotionTruth) s).motionAt(t1).omegaDegPerS()) * INTERVAL_US * 1e-6;
                        double chord = 70 * w1 * w1 / 8;
                        assertTrue(e <= chord * 1.05 + 2e-5, name + " at " + t + " µs: " + e + " px vs chord " + chord);
                        worstStar = Math.max(worstStar, e);
                    } else {
                        assertTrue(e <= 1e-3, name + " at " + t + " µs: " + e + " px");
                        worst = Math.max(worst, e);
                    }
                }
            }
            assertTrue(compared > 0.9 * 5 * DURATION_US / INTERVAL_US, name + ": most intervals compared: " + compared);
            System.out.println("ground truth interpolation " + name + ": worst " + worst + " px"
                    + (worstStar > 0 ? ", beyond 600 °/s " + worstStar + " px" : ""));
        }
    }

    /** True when the live motion jumps in [t0, t1] (a periodic scene restarting its pass). */
    private static boolean wraps(Scene s, long t0, long t1) {
        if (!(s instanceof MotionTruth m)) return false;
        RigidMotion a = m.motionAt(t0);
        RigidMotion b = m.motionAt(t1);
        double dt = (t1 - t0) * 1e-6;
        return Math.hypot(b.txPx() - a.txPx() - a.vxPxPerS() * dt, b.tyPx() - a.tyPx() - a.vyPxPerS() * dt) > 1
                || (s instanceof IndependentObjectScene o && jumps(o.backgroundMotionAt(t0), o.backgroundMotionAt(t1), dt));
    }

    private static boolean jumps(RigidMotion a, RigidMotion b, double dt) {
        return Math.hypot(b.txPx() - a.txPx() - a.vxPxPerS() * dt, b.tyPx() - a.tyPx() - a.vyPxPerS() * dt) > 1;
    }

    /** Largest distance (px) between a live and an interpolated position at {@code t}. */
    private static double worstError(Scene s, GroundTruth gt, double t, double r) {
        double e = 0;
        if (s instanceof EdgeTruth live) {
            List<TrueSegment> a = live.edgesAt(t);
            List<TrueSegment> b = gt.edgesAt(t);
            assertEquals(a.size(), b.size(), s.name() + ": edges at " + t);
            for (int i = 0; i < a.size(); i++) {
                assertEquals(a.get(i).id(), b.get(i).id());
                e = Math.max(e, Math.hypot(a.get(i).x0() - b.get(i).x0(), a.get(i).y0() - b.get(i).y0()));
                e = Math.max(e, Math.hypot(a.get(i).x1() - b.get(i).x1(), a.get(i).y1() - b.get(i).y1()));
            }
        }
        if (s instanceof VertexTruth live) e = Math.max(e, points(live.verticesAt(t), gt.verticesAt(t)));
        if (s instanceof MarkerTruth live) e = Math.max(e, points(live.cornersAt(t), gt.cornersAt(t)));
        if (s instanceof IndependentObjectScene live) e = Math.max(e, points(live.objectCornersAt(t), gt.objectCornersAt(t)));
        if (s instanceof MotionTruth live) {
            RigidMotion a = live.motionAt(t);
            RigidMotion b = gt.motionAt(t);
            // model points on a circle as large as the sensor's half diagonal
            for (int q = 0; q < 8; q++) {
                double mx = r * Math.cos(q * Math.PI / 4);
                double my = r * Math.sin(q * Math.PI / 4);
                e = Math.max(e, Math.hypot(a.applyX(mx, my) - b.applyX(mx, my), a.applyY(mx, my) - b.applyY(mx, my)));
            }
        }
        return e;
    }

    private static double points(double[] a, double[] b) {
        assertEquals(a.length, b.length);
        double e = 0;
        for (int i = 0; i + 1 < a.length; i += 2) e = Math.max(e, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1]));
        return e;
    }
}
