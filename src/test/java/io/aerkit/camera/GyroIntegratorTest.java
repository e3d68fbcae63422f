package io.aerkit.camera;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Bias-free gyro integration: exact angles for constant and linearly rising rates, the IMU-to-camera rotation and the time shift. */
class GyroIntegratorTest {
    /** The roll angle (about camera +z) of the orientation at t. */
    private static double rollDeg(GyroIntegrator g, double tUs) {
        double[] q = new double[4];
        g.orientationAt(tUs, q);
        double[] r = new double[9];
        GyroIntegrator.relative(new double[]{1, 0, 0, 0}, q, r);
        assertEquals(1, r[8], 1e-9, "a rotation about z only");
        return Math.toDegrees(Math.atan2(r[3], r[0]));
    }

    @Test
    void linearlyRisingRateIsIntegratedExactly() {
        GyroIntegrator g = new GyroIntegrator(null, 0);
        assertFalse(g.hasData());
        // ω(t) = 1000 °/s² · t, sampled every ms: the trapezoid rule is exact, θ = ½ α t²
        for (int k = 0; k <= 300; k++) g.add(k * 1000L, 0, 0, 1000 * k * 1e-3);
        assertTrue(g.hasData());
        assertEquals(0.5 * 1000 * 0.3 * 0.3, rollDeg(g, 300_000), 1e-9);
        // past the last sample the last rate is held: 300 °/s for 10 ms more
        assertEquals(0.5 * 1000 * 0.09 + 3, rollDeg(g, 310_000), 1e-9);
    }

    @Test
    void imuAxesAndTimeShiftAreTakenIntoTheCameraFrame() {
        // the IMU's x axis is the camera's z (R_cam_imu maps IMU x to camera z), and t_imu = t_cam + 2 ms
        double[] rCamImu = {0, 0, -1, 0, 1, 0, 1, 0, 0};
        GyroIntegrator g = new GyroIntegrator(rCamImu, 2000);
        g.add(2000, 90, 0, 0);      // camera time 0
        g.add(102_000, 90, 0, 0);   // camera time 0.1 s
        assertEquals(9, rollDeg(g, 100_000), 1e-9);
        g.add(102_000, 0, 0, 0); // not after the previous sample: ignored and counted
        assertEquals(1, g.ignored());
        double[] s = g.state();
        GyroIntegrator h = new GyroIntegrator(rCamImu, 2000);
        h.restore(s);
        assertEquals(rollDeg(g, 150_000), rollDeg(h, 150_000), 0);
    }
}
