package io.aerkit.io.calib;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.CameraCalibration.Distortion;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Every calibration source parsed from files laid out as the tools write them (src/test/resources/calib),
 * the values checked against the files' text, and bad files named with their line.
 */
class CalibrationFilesTest {
    @TempDir Path dir;

    private static final double[] DAVIS_K = {-0.362, 0.161, 0.00021, -0.00034, -0.031};

    static Path resource(String name) {
        try {
            return Path.of(CalibrationFilesTest.class.getResource("/calib/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private static void assertIntrinsics(CameraCalibration c, double fx, double fy, double cx, double cy, Distortion d, double[] k, int w, int h) {
        assertEquals(fx, c.fx());
        assertEquals(fy, c.fy());
        assertEquals(cx, c.cx());
        assertEquals(cy, c.cy());
        assertEquals(d, c.distortion());
        assertArrayEquals(k, c.coefficients());
        assertEquals(w, c.width());
        assertEquals(h, c.height());
    }

    @Test
    void openCvYamlWithOpencvMatrixTags() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("opencv-davis346.yaml"));
        assertIntrinsics(c, 320.5, 319.8, 171.2, 131.9, Distortion.RADTAN, DAVIS_K, 346, 260);
        assertTrue(c.source().endsWith("opencv-davis346.yaml (OpenCV YAML)"), c.source());
        assertTrue(c.imuToCamera().isEmpty());
    }

    /** DV's calibration writes OpenCV XML with the camera one element down; the same values as the YAML. */
    @Test
    void openCvXmlAsDvWritesIt() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("opencv-dv-davis346.xml"));
        assertIntrinsics(c, 320.5, 319.8, 171.2, 131.9, Distortion.RADTAN, DAVIS_K, 346, 260);
        assertEquals(CalibrationFiles.read(resource("opencv-davis346.yaml")), c);
        assertTrue(c.source().endsWith("(OpenCV XML)"), c.source());
    }

    @Test
    void rosCameraInfoPlumbBob() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("ros-camera-info.yaml"));
        assertIntrinsics(c, 320.5, 319.8, 171.2, 131.9, Distortion.RADTAN, DAVIS_K, 346, 260);
        assertTrue(c.source().endsWith("(ROS camera_info)"), c.source());
    }

    @Test
    void rosCameraInfoEquidistant() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("ros-camera-info-equidistant.yaml"));
        assertIntrinsics(c, 180.3, 180.1, 170.4, 128.8, Distortion.EQUIDISTANT, new double[]{-0.021, 0.012, -0.0052, 0.0011}, 346, 260);
    }

    /** Kalibr's radtan coefficients are k1 k2 r1 r2 (= OpenCV's k1 k2 p1 p2), without k3. */
    @Test
    void kalibrCamchain() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("kalibr-camchain.yaml"));
        assertIntrinsics(c, 122.41873201045582, 121.90322014417853, 63.12490810936614, 64.71162551087432, Distortion.RADTAN,
                new double[]{-0.28341218093726133, 0.09427001562372146, -0.0011044873519270117, 0.0007213941181004384, 0}, 128, 128);
        assertTrue(c.imuToCamera().isEmpty());
        assertEquals(0.0, c.timeshiftCamImuUs());
    }

    /** T_cam_imu's rotation is R_cam_imu; timeshift_cam_imu in seconds becomes µs with Kalibr's sign (t_imu = t_cam + shift). */
    @Test
    void kalibrCamchainImucam() throws IOException {
        CameraCalibration c = CalibrationFiles.read(resource("kalibr-camchain-imucam.yaml"));
        assertIntrinsics(c, 180.3, 180.1, 170.4, 128.8, Distortion.EQUIDISTANT, new double[]{-0.021, 0.012, -0.0052, 0.0011}, 346, 260);
        assertArrayEquals(new double[]{
                0.9999659753411541, 0.004286996242020372, 0.007047682117929108,
                0.004199881791766825, -0.9999151698612427, 0.012329398780854149,
                0.007099940348317019, -0.012299379845465603, -0.9998991529661716}, c.imuToCamera().orElseThrow());
        assertEquals(2314.5081713152, c.timeshiftCamImuUs(), 1e-9);
        assertTrue(c.source().endsWith("(Kalibr camchain-imucam)"), c.source());
    }

    /** ECD's calib.txt (fx fy cx cy k1 k2 p1 p2 k3), read with the recording; its size is the sensor's. */
    @Test
    void ecdCalibTxtComesWithTheRecording() throws IOException {
        Files.writeString(dir.resolve("events.txt"), "0.000001 10 20 1\n0.000002 11 21 0\n");
        Files.writeString(dir.resolve("calib.txt"), "199.092366542 198.82882047 132.192071378 110.712660011 -0.368436311798 "
                + "0.150947243557 -0.000296130534385 -0.000759431726241 0.0\n");
        try (RecordingReader r = Formats.open(dir)) {
            CameraCalibration c = r.calibration().orElseThrow();
            assertIntrinsics(c, 199.092366542, 198.82882047, 132.192071378, 110.712660011, Distortion.RADTAN,
                    new double[]{-0.368436311798, 0.150947243557, -0.000296130534385, -0.000759431726241, 0.0}, 0, 0);
            assertTrue(c.source().endsWith("calib.txt (ECD calib.txt)"), c.source());
        }
        Files.writeString(dir.resolve("calib.txt"), "199.1 198.8 -132.2 1e999\n");
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(dir).close());
        assertTrue(e.getMessage().contains("calib.txt: line 1"), e.getMessage());
    }

    @Test
    void aRecordingWithoutCalibrationHasNone() throws IOException {
        Files.writeString(dir.resolve("events.txt"), "0.000001 10 20 1\n");
        try (RecordingReader r = Formats.open(dir)) {
            assertTrue(r.calibration().isEmpty());
        }
    }

    @Test
    void inlineForms() throws IOException {
        CameraCalibration four = CalibrationSpec.parse("250,251,173,130");
        assertIntrinsics(four, 250, 251, 173, 130, Distortion.NONE, new double[0], 0, 0);
        CameraCalibration eight = CalibrationSpec.parse("250, 251, 173, 130, -0.3, 0.1, 0.001, -0.002");
        assertIntrinsics(eight, 250, 251, 173, 130, Distortion.RADTAN, new double[]{-0.3, 0.1, 0.001, -0.002, 0}, 0, 0);
        CameraCalibration nine = CalibrationSpec.parse("250,251,173,130,-0.3,0.1,0.001,-0.002,0.05");
        assertArrayEquals(new double[]{-0.3, 0.1, 0.001, -0.002, 0.05}, nine.coefficients());
        assertEquals("--calib", nine.source());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CalibrationSpec.parse("250,251,173,130,-0.3"));
        assertEquals("--calib '250,251,173,130,-0.3': expected fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] (4, 8 or 9 values), got 5 values", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> CalibrationSpec.parse("250,-251,173,130"));
        assertTrue(e.getMessage().contains("focal lengths must be positive"), e.getMessage());
        assertEquals(CalibrationFiles.read(resource("kalibr-camchain.yaml")),
                CalibrationSpec.parse(resource("kalibr-camchain.yaml").toString()), "a path is read as a file");
    }

    // ---- bad files: file, line, problem ----------------------------------------------------------

    private CalibrationFileException bad(String name, String text) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, text);
        CalibrationFileException e = assertThrows(CalibrationFileException.class, () -> CalibrationFiles.read(f));
        assertTrue(e.getMessage().startsWith(f.toString() + ": "), e.getMessage());
        return e;
    }

    @Test
    void badYamlSyntaxNamesTheLine() throws IOException {
        CalibrationFileException e = bad("broken.yaml", "image_width: 346\nimage_height: 260\ncamera_matrix:\n  rows: 3\n  data: [1, 2\n  cols: 3\n");
        assertTrue(e.line() >= 5 && e.line() <= 7, e.getMessage());
        assertTrue(e.getMessage().contains("not valid YAML"), e.getMessage());
    }

    @Test
    void aMatrixWithTooFewValuesNamesItsDataLine() throws IOException {
        CalibrationFileException e = bad("short.yaml", "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                + "   data: [ 320.5, 0., 171.2, 0., 319.8, 131.9, 0., 0. ]\n");
        assertEquals(7, e.line(), e.getMessage());
        assertTrue(e.getMessage().endsWith("camera_matrix: 3x3 declared, but data holds 8 values"), e.getMessage());
    }

    @Test
    void anUnknownDistortionModelNamesItsLine() throws IOException {
        CalibrationFileException e = bad("model.yaml", "image_width: 346\nimage_height: 260\ncamera_name: x\ncamera_matrix:\n  rows: 3\n"
                + "  cols: 3\n  data: [250, 0, 173, 0, 250, 130, 0, 0, 1]\ndistortion_model: double_sphere\ndistortion_coefficients:\n"
                + "  rows: 1\n  cols: 4\n  data: [0, 0, 0, 0]\n");
        assertEquals(8, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("distortion_model 'double_sphere' is not supported"), e.getMessage());
    }

    @Test
    void aNumberThatIsNotOneNamesItsLine() throws IOException {
        CalibrationFileException e = bad("nan.yaml", "cam0:\n  camera_model: pinhole\n  intrinsics: [180.3, 180.1, 170.4, 128.8]\n"
                + "  distortion_model: radtan\n  distortion_coeffs: [-0.2, 0.05, x1, 0]\n  resolution: [346, 260]\n");
        assertEquals(5, e.line(), e.getMessage());
        assertTrue(e.getMessage().endsWith("distortion_coeffs: 'x1' is not a finite number"), e.getMessage());
    }

    @Test
    void kalibrWithThreeIntrinsicsNamesTheLine() throws IOException {
        CalibrationFileException e = bad("three.yaml", "cam0:\n  camera_model: pinhole\n  intrinsics: [180.3, 180.1, 170.4]\n  resolution: [346, 260]\n");
        assertEquals(3, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("intrinsics: expected [fu, fv, pu, pv], got 3 values"), e.getMessage());
    }

    @Test
    void aTransformThatIsNotARotationNamesItsLine() throws IOException {
        CalibrationFileException e = bad("skew.yaml", "cam0:\n  T_cam_imu:\n  - [1.0, 0.1, 0.0, 0.0]\n  - [0.0, 1.0, 0.0, 0.0]\n"
                + "  - [0.0, 0.0, 1.0, 0.0]\n  - [0.0, 0.0, 0.0, 1.0]\n  camera_model: pinhole\n  intrinsics: [180.3, 180.1, 170.4, 128.8]\n"
                + "  distortion_model: none\n  resolution: [346, 260]\n  timeshift_cam_imu: 0.001\n");
        assertEquals(3, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("T_cam_imu: not a rotation"), e.getMessage());
    }

    @Test
    void badXmlNamesTheLine() throws IOException {
        CalibrationFileException e = bad("broken.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<camera_matrix type_id=\"opencv-matrix\">\n"
                + "  <rows>3</rows>\n  <cols>3</cols>\n  <data>1 0 0 0 1 0 0 0 1</dat>\n</camera_matrix>\n</opencv_storage>\n");
        assertEquals(6, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("not valid XML"), e.getMessage());
    }

    @Test
    void aFileOfAnotherKindSaysWhatWasExpected() throws IOException {
        CalibrationFileException e = bad("other.yaml", "name: not a calibration\nvalues: [1, 2, 3]\n");
        assertTrue(e.getMessage().contains("not a calibration file aerkit knows: expected camera_matrix"), e.getMessage());
    }

    @Test
    void rationalTermsThatAreNotZeroAreRefused() throws IOException {
        CalibrationFileException e = bad("rational.yaml", "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                + "   data: [ 320.5, 0., 171.2, 0., 319.8, 131.9, 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n"
                + "   rows: 8\n   cols: 1\n   dt: d\n   data: [ -0.3, 0.1, 0., 0., 0., 0.02, 0., 0. ]\n");
        assertEquals(7, e.line(), e.getMessage());
        assertTrue(e.getMessage().contains("distortion_coefficients[5] = 0.02"), e.getMessage());
    }
}
