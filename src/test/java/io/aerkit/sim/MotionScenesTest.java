package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Star, camera-rotation and independent-object scenes against their truth. */
class MotionScenesTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    @Test
    void starReachesTheTargetSpeedAndItsPixelsMatchTheTrueVertices() {
        RotatingStarScene s = new RotatingStarScene();
        s.prepare(G, 1);
        assertEquals(1600, s.motionAt(1_600_000).omegaDegPerS(), 1e-9, "1000 °/s² from rest: 1600 °/s at 1.6 s");
        assertEquals(1800, s.motionAt(2_500_000).omegaDegPerS(), 1e-9, "capped at the top speed");
        assertEquals(0.5 * 1000 * 1.6 * 1.6, s.motionAt(1_600_000).angleDeg(), 1e-9);
        assertEquals(20, s.vertexCount());
        float[] img = new float[G.pixels()];
        for (double t : new double[]{0, 700_000.5, 1_600_000, 2_300_000}) {
            s.render(t, img);
            double[] v = s.verticesAt(t);
            double[] xs = new double[20];
            double[] ys = new double[20];
            for (int k = 0; k < 20; k++) { xs[k] = v[2 * k]; ys[k] = v[2 * k + 1]; }
            // the tip radius is exact
            assertEquals(70, Math.hypot(xs[0] - 119.5, ys[0] - 89.5), 1e-9);
            // pixels around every vertex: the rendered value is white − 0.9 × (area of the true polygon in the pixel)
            for (int k = 0; k < 20; k++) {
                int x0 = (int) Math.round(xs[k]);
                int y0 = (int) Math.round(ys[k]);
                for (int y = y0 - 2; y <= y0 + 2; y++) {
                    for (int x = x0 - 2; x <= x0 + 2; x++) {
                        double a = CoverageRasterTest.clippedArea(xs, ys, x - 0.5, y - 0.5, x + 0.5, y + 0.5);
                        assertEquals(1 - 0.9 * a, img[y * G.width() + x], 1e-5, "pixel " + x + "," + y + " at t=" + t);
                    }
                }
            }
        }
    }

    @Test
    void gyroMatchesTheImageRotationAndGravityTurnsWithTheCamera() {
        CameraRotationScene s = new CameraRotationScene();
        s.parameters().set("profile", "sine");
        s.parameters().set("speedDegPerS", "120");
        Simulator sim = new Simulator(s);
        sim.parameters().set("frameRateHz", "0");
        sim.start(G, 300_000);
        Batch b = new Batch();
        ImuPacket imu = new ImuPacket();
        while (sim.next(b)) imu.addAll(b.imu());
        assertEquals(300, imu.size());
        // integrate the gyro (trapezoid) from 0 to 299 ms and compare with the truth roll
        double roll = 0;
        for (int i = 1; i < imu.size(); i++) roll += 0.5 * (imu.gz(i) + imu.gz(i - 1)) * (imu.t(i) - imu.t(i - 1)) * 1e-6;
        long tEnd = imu.t(imu.size() - 1);
        assertEquals(Math.toDegrees(s.cameraAngleRad(tEnd)), roll, 0.01, "integrated gyro vs camera roll (°)");
        double th = s.cameraAngleRad(tEnd);
        assertEquals(-Math.sin(th), imu.ax(imu.size() - 1), 1e-6);
        assertEquals(-Math.cos(th), imu.ay(imu.size() - 1), 1e-6);
        // the image at t1 is the image at t0 turned by −(roll difference): check against the opposite sign
        float[] a = new float[G.pixels()];
        float[] c = new float[G.pixels()];
        double t0 = 100_000;
        double t1 = 110_000;
        s.render(t0, a);
        s.render(t1, c);
        double d = s.cameraAngleRad(t1) - s.cameraAngleRad(t0);
        assertTrue(Math.toDegrees(d) > 0.5, "the camera turned");
        double right = warpError(a, c, d);
        double wrong = warpError(a, c, -d);
        assertTrue(right < 0.25 * wrong, "image motion agrees with the gyro sign: " + right + " vs " + wrong);
    }

    /** Mean |I1(p) − I0(c + R(d)(p − c))| over the central disk, bilinear sampling. */
    private static double warpError(float[] i0, float[] i1, double d) {
        double cx = 119.5;
        double cy = 89.5;
        double cs = Math.cos(d);
        double sn = Math.sin(d);
        double sum = 0;
        int n = 0;
        for (int y = 0; y < G.height(); y++) {
            for (int x = 0; x < G.width(); x++) {
                if (Math.hypot(x - cx, y - cy) > 80) continue;
                double sx = cx + cs * (x - cx) - sn * (y - cy);
                double sy = cy + sn * (x - cx) + cs * (y - cy);
                int ix = (int) Math.floor(sx);
                int iy = (int) Math.floor(sy);
                double fx = sx - ix;
                double fy = sy - iy;
                double v = (1 - fx) * (1 - fy) * i0[iy * G.width() + ix] + fx * (1 - fy) * i0[iy * G.width() + ix + 1]
                        + (1 - fx) * fy * i0[(iy + 1) * G.width() + ix] + fx * fy * i0[(iy + 1) * G.width() + ix + 1];
                sum += Math.abs(i1[y * G.width() + x] - v);
                n++;
            }
        }
        return sum / n;
    }

    @Test
    void independentObjectEventsAreLabelledByTheObjectFootprint() {
        IndependentObjectScene s = new IndependentObjectScene();
        Simulator sim = new Simulator(s);
        sim.parameters().set("noiseRateHz", "0");
        sim.parameters().set("frameRateHz", "0");
        sim.start(G, 200_000);
        Batch b = new Batch();
        long index = 0;
        long object = 0;
        long background = 0;
        while (sim.next(b)) {
            EventPacket e = b.events();
            for (int i = 0; i < e.size(); i++, index++) {
                int label = sim.labels().get((int) index);
                double[] c = s.objectCornersAt(e.t(i));
                // axis-aligned square: distance of the pixel centre outside it
                double dx = Math.max(0, Math.max(c[0] - e.x(i), e.x(i) - c[2]));
                double dy = Math.max(0, Math.max(c[1] - e.y(i), e.y(i) - c[5]));
                double outside = Math.hypot(dx, dy);
                if (label == 1) {
                    object++;
                    assertTrue(outside < 1.0, "object event " + index + " is " + outside + " px outside the object");
                } else {
                    background++;
                    boolean inside = e.x(i) > c[0] + 1 && e.x(i) < c[2] - 1 && e.y(i) > c[1] + 1 && e.y(i) < c[5] - 1;
                    assertTrue(!inside, "background event " + index + " inside the object");
                }
            }
        }
        assertEquals(index, sim.labels().size(), "one label per event");
        assertTrue(object > 1000 && background > 10 * 1000, "both kinds occur: " + object + " object, " + background + " background");
    }

    @Test
    void imuNoiseAndBiasHaveTheConfiguredStatistics() {
        Simulator sim = new Simulator(new CameraRotationScene());
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("gyroNoiseDegPerS", "0.5");
        sim.parameters().set("gyroBiasDegPerS", "2");
        sim.parameters().set("accelNoiseG", "0.01");
        sim.start(G, 400_000);
        Batch b = new Batch();
        ImuPacket imu = new ImuPacket();
        while (sim.next(b)) imu.addAll(b.imu());
        double sum = 0;
        double sum2 = 0;
        double ax2 = 0;
        for (int i = 0; i < imu.size(); i++) {
            double e = imu.gz(i) - 90 - 2;
            sum += e;
            sum2 += e * e;
            ax2 += Math.pow(imu.ax(i) + Math.sin(Math.toRadians(90 * imu.t(i) * 1e-6)), 2);
        }
        int n = imu.size();
        assertEquals(0, sum / n, 5 * 0.5 / Math.sqrt(n), "gyro error mean is the bias only");
        assertEquals(0.5, Math.sqrt(sum2 / n - (sum / n) * (sum / n)), 0.05, "gyro noise sd");
        assertEquals(0.01, Math.sqrt(ax2 / n), 0.001, "accelerometer noise sd");
    }
}
