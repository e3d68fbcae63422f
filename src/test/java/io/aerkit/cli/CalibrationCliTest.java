package io.aerkit.cli;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.io.Json;
import io.aerkit.io.calib.CalibrationSpec;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import static io.aerkit.cli.CliTest.cli;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The calibration's sources on the command line and their precedence: --calib, a chain file's
 * calib line, the recording's own (ECD calib.txt); what undistort then passes, checked against
 * the calibration itself; the errors for none, a bad inline value and a bad file.
 */
class CalibrationCliTest {
    @TempDir Path tmp;
    private Path ecd;
    private static final String ECD_CALIB = "199.092366542 198.82882047 132.192071378 110.712660011 -0.368436311798 0.150947243557 "
            + "-0.000296130534385 -0.000759431726241 0.0";
    private static final String INLINE = "210,209,118.5,90.5,-0.2,0.05,0.001,-0.001";
    private static final int W = 240;
    private static final int H = 180;

    /** An ECD folder, 240x180: one event at every 3rd pixel of every 3rd row, and the corners; with calib.txt. */
    @BeforeEach
    void folder() throws Exception {
        ecd = tmp.resolve("rec");
        Files.createDirectories(ecd);
        StringBuilder sb = new StringBuilder();
        long t = 1;
        for (int y = 0; y < H; y += 3) for (int x = 0; x < W; x += 3) sb.append(String.format("%.6f %d %d %d%n", t++ * 1e-6, x, y, (x + y) & 1));
        sb.append(String.format("%.6f %d %d 1%n", t * 1e-6, W - 1, H - 1));
        Files.writeString(ecd.resolve("events.txt"), sb.toString());
        Files.writeString(ecd.resolve("sensor.txt"), W + " " + H + " DAVIS240\n");
        Files.writeString(ecd.resolve("calib.txt"), ECD_CALIB + "\n");
    }

    /** Events of the folder that undistort keeps under {@code c}: rounded undistorted pixel inside the sensor. */
    private static long kept(CameraCalibration c) {
        long n = 0;
        double[] u = new double[2];
        List<int[]> px = new java.util.ArrayList<>();
        for (int y = 0; y < H; y += 3) for (int x = 0; x < W; x += 3) px.add(new int[]{x, y});
        px.add(new int[]{W - 1, H - 1});
        for (int[] p : px) {
            boolean ok = c.undistort(p[0], p[1], u);
            long ux = Math.round(u[0]);
            long uy = Math.round(u[1]);
            if (ok && ux >= 0 && uy >= 0 && ux < W && uy < H) n++;
        }
        return n;
    }

    @SuppressWarnings("unchecked")
    private Map<String, Object> summary(Path out) throws Exception {
        return (Map<String, Object>) Json.read(out.resolve("summary.json"));
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> stage(Map<String, Object> s, int i) {
        return (Map<String, Object>) ((List<Object>) s.get("filters")).get(i);
    }

    @Test
    @SuppressWarnings("unchecked")
    void theRecordingsCalibrationApplies() throws Exception {
        Path out = tmp.resolve("out");
        CliTest.Out r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--out", out.toString(), "-q");
        assertEquals(0, r.code(), r.err());
        Map<String, Object> s = summary(out);
        Map<String, Object> cal = (Map<String, Object>) s.get("calibration");
        assertTrue(cal.get("source").toString().endsWith("calib.txt (ECD calib.txt)"), cal.toString());
        assertEquals(199.092366542, ((Number) cal.get("fx")).doubleValue());
        assertEquals(W, ((Number) cal.get("width")).intValue(), "the size of a calibration without one is the sensor's");
        long expected = kept(CalibrationSpec.inline("199.092366542,198.82882047,132.192071378,110.712660011,-0.368436311798,"
                + "0.150947243557,-0.000296130534385,-0.000759431726241,0.0"));
        Map<String, Object> st = stage(s, 0);
        assertEquals(expected, ((Number) st.get("events_out")).longValue());
        long in = ((Number) st.get("events_in")).longValue();
        assertEquals(in - expected, ((Number) ((Map<String, Object>) st.get("dropped")).get("undistorted_outside")).longValue());
    }

    @Test
    @SuppressWarnings("unchecked")
    void calibOptionComesBeforeTheRecordings() throws Exception {
        Path out = tmp.resolve("out");
        CliTest.Out r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--calib", INLINE, "--out", out.toString(), "-q");
        assertEquals(0, r.code(), r.err());
        Map<String, Object> s = summary(out);
        assertEquals("--calib", ((Map<String, Object>) s.get("calibration")).get("source"));
        assertEquals(kept(CalibrationSpec.inline(INLINE)), ((Number) stage(s, 0).get("events_out")).longValue());
    }

    /** A chain file's calib line (a path relative to the chain file) applies; --calib overrides it. */
    @Test
    @SuppressWarnings("unchecked")
    void chainFileCarriesTheCalibration() throws Exception {
        Files.createDirectories(tmp.resolve("cfg"));
        Files.writeString(tmp.resolve("cfg/cam.yaml"), "cam0:\n  camera_model: pinhole\n  intrinsics: [205.0, 204.0, 120.5, 88.5]\n"
                + "  distortion_model: radtan\n  distortion_coeffs: [-0.25, 0.07, 0.0005, -0.0002]\n  resolution: [240, 180]\n");
        Path chain = tmp.resolve("cfg/u.chain");
        Files.writeString(chain, "# aerkit chain\ncalib = cam.yaml\n\n[undistort]\nenabled = true\n");
        Path out = tmp.resolve("out");
        CliTest.Out r = cli("run", "-i", ecd.toString(), "--chain-file", chain.toString(), "--out", out.toString(), "-q");
        assertEquals(0, r.code(), r.err());
        Map<String, Object> s = summary(out);
        assertTrue(((Map<String, Object>) s.get("calibration")).get("source").toString().endsWith("cam.yaml (Kalibr camchain)"));
        assertEquals(kept(CalibrationSpec.inline("205,204,120.5,88.5,-0.25,0.07,0.0005,-0.0002")),
                ((Number) stage(s, 0).get("events_out")).longValue());
        Path out2 = tmp.resolve("out2");
        r = cli("run", "-i", ecd.toString(), "--chain-file", chain.toString(), "--calib", INLINE, "--out", out2.toString(), "-q");
        assertEquals(0, r.code(), r.err());
        assertEquals("--calib", ((Map<String, Object>) summary(out2).get("calibration")).get("source"));
    }

    /** Batch replay (a directory of inputs) gives every input the calibration. */
    @Test
    @SuppressWarnings("unchecked")
    void batchReplayCarriesTheCalibration() throws Exception {
        Path all = tmp.resolve("all");
        Files.createDirectories(all);
        for (String n : new String[]{"a", "b"}) {
            Path d = all.resolve(n);
            Files.createDirectories(d);
            Files.copy(ecd.resolve("events.txt"), d.resolve("events.txt"));
            Files.copy(ecd.resolve("sensor.txt"), d.resolve("sensor.txt"));
        }
        Path out = tmp.resolve("out");
        CliTest.Out r = cli("run", all.toString(), "--chain", "undistort", "--calib", INLINE, "--out", out.toString(), "-q", "--jobs", "2");
        assertEquals(0, r.code(), r.err() + r.out());
        for (String n : new String[]{"a", "b"}) {
            Map<String, Object> s = summary(out.resolve(n));
            assertEquals("--calib", ((Map<String, Object>) s.get("calibration")).get("source"), n);
            assertEquals(kept(CalibrationSpec.inline(INLINE)), ((Number) stage(s, 0).get("events_out")).longValue(), n);
        }
    }

    @Test
    void withoutAnyCalibrationUndistortSaysHowToGiveOne() throws Exception {
        Files.delete(ecd.resolve("calib.txt"));
        CliTest.Out r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--out", tmp.resolve("out").toString(), "-q");
        assertEquals(1, r.code());
        assertTrue(r.err().contains("undistort needs a camera calibration and has none: give --calib"), r.err());
        assertTrue(r.err().contains("calib.txt"), r.err());
    }

    @Test
    void badValuesAndFiles() throws Exception {
        CliTest.Out r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--calib", "210,209,118.5", "--out", tmp.resolve("o").toString());
        assertEquals(2, r.code(), "a malformed inline value is bad usage");
        assertTrue(r.err().contains("expected fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]"), r.err());
        Path bad = tmp.resolve("bad.yaml");
        Files.writeString(bad, "image_width: 240\nimage_height: 180\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1]\n");
        r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--calib", bad.toString(), "--out", tmp.resolve("o").toString());
        assertEquals(1, r.code());
        assertTrue(r.err().contains(bad + ": line 6: camera_matrix: 3x3 declared, but data holds 5 values"), r.err());
        r = cli("run", "-i", ecd.toString(), "--chain", "undistort", "--calib", "src/test/resources/calib/opencv-davis346.yaml",
                "--out", tmp.resolve("o").toString(), "-q");
        assertEquals(1, r.code());
        assertTrue(r.err().contains("is for a 346x260 image, the sensor is 240x180"), r.err());
    }

    @Test
    @SuppressWarnings("unchecked")
    void infoShowsTheCalibration() throws Exception {
        CliTest.Out r = cli("info", ecd.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        Map<String, Object> m = (Map<String, Object>) Json.parse(r.out());
        Map<String, Object> cal = (Map<String, Object>) m.get("calibration");
        assertEquals("radtan", cal.get("model"));
        assertEquals(List.of(-0.368436311798, 0.150947243557, -0.000296130534385, -0.000759431726241, 0.0), cal.get("coefficients"));
        r = cli("info", ecd.toString());
        assertTrue(r.out().contains("calib:     fx=199.0924 fy=198.8288 cx=132.1921 cy=110.7127, radtan k1=-0.368436"), r.out());
        r = cli("info", ecd.toString(), "--calib", INLINE);
        assertTrue(r.out().contains("calib:     fx=210.0000 fy=209.0000 cx=118.5000 cy=90.5000, radtan"), r.out());
        assertTrue(r.out().contains("from --calib"), r.out());
    }

    @Test
    void benchTakesTheCalibration() {
        CliTest.Out r = cli("bench", "filter", "undistort", "--input", ecd.toString(), "--calib", INLINE,
                "--warmup", "0", "--runs", "1", "--min-events", "1000", "--json");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("\"filter\":\"undistort\""), r.out());
    }
}
