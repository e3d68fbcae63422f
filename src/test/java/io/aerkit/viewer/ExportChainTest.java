package io.aerkit.viewer;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.CameraCalibration.Distortion;
import io.aerkit.io.calib.CalibrationSpec;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.*;

/** The viewer's Export Chain writes the calibration the chain runs with, so the file replays it. */
class ExportChainTest {
    @TempDir Path dir;

    @Test
    void aRadtanCalibrationIsWrittenInlineAndReadBackExactly() throws IOException {
        FilterRegistry r = FilterRegistry.discover();
        FilterChain chain = r.chain("undistort,refractory", List.of("refractory.periodUs=777"));
        CameraCalibration cal = CameraCalibration.of(301.25, 299.5, 172.125, 129.875, Distortion.RADTAN,
                new double[]{-0.31, 0.11, 1e-3, -2e-4, 0.0123}, 346, 260, "davis.yaml");
        Path f = dir.resolve("chain.txt");
        assertNull(ViewerFrame.exportChain(chain, cal, f));
        String text = Files.readString(f);
        String spec = ChainFile.options(text, f.toString()).get("calib");
        assertNotNull(spec, text);
        CameraCalibration back = CalibrationSpec.parse(spec, dir);
        assertEquals(cal.fx(), back.fx());
        assertEquals(cal.fy(), back.fy());
        assertEquals(cal.cx(), back.cx());
        assertEquals(cal.cy(), back.cy());
        assertEquals(Distortion.RADTAN, back.distortion());
        assertArrayEquals(cal.coefficients(), back.coefficients());
        FilterChain again = ChainFile.parse(text, f.toString(), r);
        assertEquals("777", again.stages().get(1).filter().parameters().values().get("periodUs"));
    }

    @Test
    void withoutDistortionFourValuesAndWithoutCalibrationNoLine() throws IOException {
        FilterChain chain = FilterRegistry.discover().chain("refractory", List.of());
        Path f = dir.resolve("a.txt");
        assertNull(ViewerFrame.exportChain(chain, CameraCalibration.of(200, 200, 64, 64, Distortion.NONE, new double[0], 0, 0, "--calib"), f));
        assertEquals("200.0,200.0,64.0,64.0", ChainFile.options(Files.readString(f), f.toString()).get("calib"));
        Path g = dir.resolve("b.txt");
        assertNull(ViewerFrame.exportChain(chain, null, g));
        assertFalse(ChainFile.options(Files.readString(g), g.toString()).containsKey("calib"));
    }

    @Test
    void aCalibrationOnlyAFileHoldsIsNamedInTheWarningAndNotWrittenWrongly() throws IOException {
        FilterChain chain = FilterRegistry.discover().chain("refractory", List.of());
        CameraCalibration fisheye = CameraCalibration.of(200, 200, 64, 64, Distortion.EQUIDISTANT, new double[]{0.1, 0.01, 0, 0}, 128, 128, "kalibr.yaml");
        Path f = dir.resolve("c.txt");
        String warning = ViewerFrame.exportChain(chain, fisheye, f);
        assertNotNull(warning);
        assertTrue(warning.contains("kalibr.yaml") && warning.contains("EQUIDISTANT"), warning);
        assertFalse(ChainFile.options(Files.readString(f), f.toString()).containsKey("calib"));
    }
}
