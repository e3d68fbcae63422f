package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.marker.MarkerDictionary;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.objdetect.ArucoDetector;
import org.opencv.objdetect.Objdetect;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Rendered markers decode with OpenCV's ArucoDetector to the stated id, at the truth corners. */
class MarkerSceneTest {
    @Test
    void renderedMarkersDecodeToTheirId() {
        check("DICT_4X4_50", 7, "horizontal", 0);
        check("ARUCO_MIP_36H12", 3, "vertical", 0);
        check("DICT_6X6_250", 200, "diagonal", 12.5);
        check("dict_apriltag_36h11", 42, "horizontal", -20);
    }

    private static void check(String dict, int id, String motion, double rotationDeg) {
        Scene s = Scenes.create("marker");
        s.parameters().set("dictionary", dict);
        s.parameters().set("id", Integer.toString(id));
        s.parameters().set("motion", motion);
        s.parameters().set("rotationDeg", Double.toString(rotationDeg));
        s.parameters().set("startOutside", "false");
        s.parameters().set("sizePx", "72");
        SensorGeometry g = s.defaultGeometry();
        assertEquals(SensorGeometry.DVS128, g);
        s.prepare(g, 1);
        double t = 13_000; // 3.9 px from the centre at the default 300 px/s
        float[] img = new float[g.pixels()];
        s.render(t, img);
        byte[] px = new byte[img.length];
        for (int i = 0; i < img.length; i++) px[i] = (byte) Math.round(255 * Math.min(1, img[i]));
        Mat m = new Mat(g.height(), g.width(), CvType.CV_8UC1);
        m.put(0, 0, px);
        ArucoDetector det = new ArucoDetector(Objdetect.getPredefinedDictionary(MarkerDictionary.byName(dict).openCvId()));
        List<Mat> corners = new ArrayList<>();
        Mat ids = new Mat();
        det.detectMarkers(m, corners, ids);
        assertEquals(1, ids.rows(), dict + ": one marker detected");
        MarkerTruth truth = (MarkerTruth) s;
        assertEquals(id, (int) ids.get(0, 0)[0], dict + ": decoded id");
        assertEquals(MarkerDictionary.canonicalName(dict), truth.dictionary());
        assertTrue(truth.fullyVisibleAt(t));
        double[] c = truth.cornersAt(t);
        float[] found = new float[8];
        corners.get(0).get(0, 0, found);
        for (int k = 0; k < 8; k++) {
            assertEquals(c[k], found[k], 1.0, dict + ": corner coordinate " + k + " (OpenCV order TL, TR, BR, BL)");
        }
    }

    @Test
    void passEntersIsFullyVisibleAndLeaves() {
        Scene s = Scenes.create("marker");
        s.prepare(s.defaultGeometry(), 1);
        MarkerTruth truth = (MarkerTruth) s;
        assertFalse(truth.fullyVisibleAt(0), "starts outside");
        // 128 + 64·√2 + 2 px ≈ 220 px for a full pass: at 300 px/s centred after ~0.37 s
        double centred = (128 / 2.0 + 32 * Math.sqrt(2) + 1) / 300 * 1e6;
        assertTrue(truth.fullyVisibleAt(centred));
        double[] c = truth.cornersAt(centred);
        assertEquals(63.5 - 32, c[0], 1e-6);
        assertEquals(63.5 - 32, c[1], 1e-6);
    }

    @Test
    void unknownDictionaryAndIdAreClearErrors() {
        Scene s = Scenes.create("marker");
        s.parameters().set("dictionary", "DICT_9X9_1");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> s.prepare(s.defaultGeometry(), 1));
        assertTrue(e.getMessage().contains("DICT_4X4_50"), e.getMessage());
        s.parameters().set("dictionary", "DICT_4X4_50");
        s.parameters().set("id", "50");
        e = assertThrows(IllegalArgumentException.class, () -> s.prepare(s.defaultGeometry(), 1));
        assertTrue(e.getMessage().contains("0..49"), e.getMessage());
    }
}
