package io.aerkit.camera;

import io.aerkit.camera.CameraCalibration.Distortion;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The calibration's values, checks and IMU part (its geometry against OpenCV: {@link CameraCalibrationOpenCvTest}). */
class CameraCalibrationTest {
    private static final CameraCalibration C = CameraCalibration.of(250, 251, 173, 130, Distortion.RADTAN,
            new double[]{-0.3, 0.1, 0.001, -0.002}, 346, 260, "test");

    @Test
    void valuesAndCameraMatrix() {
        assertArrayEquals(new double[]{250, 0, 173, 0, 251, 130, 0, 0, 1}, C.cameraMatrix());
        assertArrayEquals(new double[]{-0.3, 0.1, 0.001, -0.002, 0}, C.coefficients(), "k3 of a 4-coefficient radtan is 0");
        assertEquals("fx=250.0000 fy=251.0000 cx=173.0000 cy=130.0000, radtan k1=-0.300000 k2=0.100000 p1=0.00100000 p2=-0.00200000 k3=0.00000,"
                + " 346x260, from test", C.toString());
    }

    /** The distortion of a known point by the formula of the class comment, written out here. */
    @Test
    void radtanByTheFormula() {
        double x = 0.3;
        double y = -0.2;
        double r2 = x * x + y * y;
        double radial = 1 - 0.3 * r2 + 0.1 * r2 * r2;
        double[] out = new double[2];
        C.distortNormalized(x, y, out);
        assertEquals(x * radial + 2 * 0.001 * x * y - 0.002 * (r2 + 2 * x * x), out[0], 1e-15);
        assertEquals(y * radial + 0.001 * (r2 + 2 * y * y) + 2 * -0.002 * x * y, out[1], 1e-15);
    }

    @Test
    void equidistantByTheFormula() {
        CameraCalibration f = CameraCalibration.of(180, 180, 170, 128, Distortion.EQUIDISTANT, new double[]{0.05, -0.01, 0.002, -0.0003}, 0, 0, "");
        double[] out = new double[2];
        f.distortNormalized(0.6, 0.8, out);                  // r = 1
        double th = Math.atan(1);
        double t2 = th * th;
        double thd = th * (1 + 0.05 * t2 - 0.01 * t2 * t2 + 0.002 * t2 * t2 * t2 - 0.0003 * t2 * t2 * t2 * t2);
        assertEquals(0.6 * thd, out[0], 1e-15);
        assertEquals(0.8 * thd, out[1], 1e-15);
    }

    @Test
    void noDistortionIsTheIdentity() {
        CameraCalibration n = CameraCalibration.of(250, 250, 173, 130, Distortion.NONE, null, 0, 0, "");
        double[] out = new double[2];
        assertTrue(n.undistort(12.25, 200.5, out));
        assertArrayEquals(new double[]{12.25, 200.5}, out);
    }

    @Test
    void sizeChecks() {
        C.checkFits(SensorGeometry.DAVIS346);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> C.checkFits(SensorGeometry.DAVIS240));
        assertEquals("the calibration from test is for a 346x260 image, the sensor is 240x180", e.getMessage());
        CameraCalibration unsized = CameraCalibration.of(250, 250, 173, 130, Distortion.NONE, null, 0, 0, "");
        unsized.checkFits(SensorGeometry.DAVIS240);
        assertEquals(240, unsized.withSizeOf(SensorGeometry.DAVIS240).width());
        assertThrows(IllegalArgumentException.class, () -> CameraCalibration.of(250, 250, 173, 130, Distortion.NONE, null, 346, 0, ""));
        assertThrows(IllegalArgumentException.class, () -> CameraCalibration.of(250, 250, 173, 130, Distortion.EQUIDISTANT,
                new double[]{0, 0, 0, 0, 0}, 0, 0, ""), "five coefficients for equidistant");
        assertThrows(IllegalArgumentException.class, () -> CameraCalibration.of(0, 250, 173, 130, Distortion.NONE, null, 0, 0, ""));
    }

    /** A quaternion of 90° about z; the IMU part's checks; equality includes it. */
    @Test
    void imuToCamera() {
        double s = Math.sqrt(0.5);
        double[] r = Rotations.fromQuaternion(s, 0, 0, s);
        double[] expected = {0, -1, 0, 1, 0, 0, 0, 0, 1};
        for (int i = 0; i < 9; i++) assertEquals(expected[i], r[i], 1e-15);
        CameraCalibration withImu = C.withImu(r, -1250.5);
        assertArrayEquals(r, withImu.imuToCamera().orElseThrow());
        assertEquals(-1250.5, withImu.timeshiftCamImuUs());
        assertNotEquals(C, withImu);
        assertFalse(C.imuToCamera().isPresent());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> C.withImu(new double[]{1, 0, 0, 0, 1, 0, 0, 0, -1}, 0));
        assertTrue(e.getMessage().contains("reflection"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> C.withImu(new double[]{1, 0.1, 0, 0, 1, 0, 0, 0, 1}, 0));
        assertEquals(C, C.withSource("elsewhere"), "where it came from is not part of the value");
    }
}
