package io.aerkit.marker;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeMap;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Every predefined dictionary against OpenCV itself: the bit matrices against the marker images
 * OpenCV draws, the look-up against rotated OpenCV images with bit errors, and against OpenCV's
 * own {@code Dictionary.identify} on the same matrices.
 */
class MarkerDictionaryTest {
    /** Pixels per cell of the sampled marker images. */
    private static final int CELL_PX = 8;

    @BeforeAll
    static void load() { OpenCvNative.load(); }

    static List<String> names() { return MarkerDictionary.names(); }

    @Test
    void namesAreEveryOpenCvPredefinedDictionary() throws Exception {
        Map<String, Integer> fields = new TreeMap<>();
        for (Field f : Objdetect.class.getFields()) {
            if (f.getName().startsWith("DICT_") && Modifier.isStatic(f.getModifiers()) && f.getType() == int.class) {
                fields.put(f.getName(), f.getInt(null));
            }
        }
        assertEquals(22, fields.size(), "OpenCV 4.9 has 22 predefined dictionaries: " + fields.keySet());
        assertEquals(fields.keySet(), new java.util.TreeSet<>(MarkerDictionary.names()));
        for (String n : MarkerDictionary.names()) {
            assertEquals(fields.get(n), MarkerDictionary.byName(n).openCvId(), n);
        }
    }

    @Test
    void sizesAreOpenCvs() {
        int[][] expected = { // marker size, markers
            {4, 50}, {4, 100}, {4, 250}, {4, 1000}, {5, 50}, {5, 100}, {5, 250}, {5, 1000},
            {6, 50}, {6, 100}, {6, 250}, {6, 1000}, {7, 50}, {7, 100}, {7, 250}, {7, 1000},
            {5, 1024}, {4, 30}, {5, 35}, {6, 2320}, {6, 587}, {6, 250},
        };
        List<String> names = MarkerDictionary.names();
        for (int k = 0; k < names.size(); k++) {
            MarkerDictionary d = MarkerDictionary.byName(names.get(k));
            Dictionary cv = Objdetect.getPredefinedDictionary(d.openCvId());
            assertEquals(expected[k][0], d.markerSize(), names.get(k));
            assertEquals(expected[k][1], d.size(), names.get(k));
            assertEquals(cv.get_markerSize(), d.markerSize(), names.get(k));
            assertEquals(cv.get_maxCorrectionBits(), d.maxCorrectionBits(), names.get(k));
            assertEquals(names.get(k), d.name());
        }
    }

    @ParameterizedTest
    @MethodSource("names")
    void bitMatricesAreWhatOpenCvDraws(String name) {
        MarkerDictionary d = MarkerDictionary.byName(name);
        Dictionary cv = Objdetect.getPredefinedDictionary(d.openCvId());
        int n = d.markerSize();
        for (int id = 0; id < d.size(); id++) {
            boolean[] drawn = sampleCells(cv, id, n + 2, CELL_PX);
            assertArrayEquals(drawn, d.cellsWithBorder(id, 1), name + " id " + id + ": cell centres of OpenCV's marker image");
            // one pixel per cell, as the marker scene read it before the tables moved here
            assertArrayEquals(sampleCells(cv, id, n + 2, 1), d.cellsWithBorder(id, 1), name + " id " + id + ": 1 px per cell");
            assertArrayEquals(MarkerBorder.inner(drawn, n, 1), d.bits(id), name + " id " + id);
            assertArrayEquals(sampleCells(cv, id, n + 4, CELL_PX), d.cellsWithBorder(id, 2), name + " id " + id + ": 2-cell border");
        }
    }

    @ParameterizedTest
    @MethodSource("names")
    void identifiesEveryIdInFourRotationsUpToTheTolerance(String name) {
        MarkerDictionary d = MarkerDictionary.byName(name);
        Dictionary cv = Objdetect.getPredefinedDictionary(d.openCvId());
        int n = d.markerSize();
        int tol = d.correctableBits();
        assertEquals(bruteForceMinimumDistance(d), d.minimumDistance(), name);
        Dictionary cvTol = withTolerance(cv, tol);
        SplittableRandom rnd = new SplittableRandom(name.hashCode());
        for (int id = 0; id < d.size(); id++) {
            Mat img = new Mat();
            Objdetect.generateImageMarker(cv, id, n + 2, img, 1);
            for (int r = 0; r < 4; r++) {
                boolean[] cells = cellsOf(img, n + 2);
                String what = name + " id " + id + " turned " + r + "× counter-clockwise";
                assertEquals(0, MarkerBorder.errors(cells, n, 1), what + ": border");
                for (int k = 0; k <= tol + 1; k++) {
                    boolean[] bits = MarkerBorder.inner(cells, n, 1);
                    flip(bits, k, rnd);
                    int found = d.identify(bits, tol);
                    if (k <= tol) {
                        assertTrue(found >= 0, what + " with " + k + " bit errors, tolerance " + tol + ": not found");
                        assertEquals(id, MarkerDictionary.idOf(found), what + " with " + k + " bit errors, tolerance " + tol);
                        assertEquals(k, d.distance(bits, id, r), what + ": distance in its rotation");
                        assertEquals(k, d.distance(bits, id, MarkerDictionary.rotationOf(found)), what + ": distance in the rotation found");
                        // the rotation is unique unless the marker nearly repeats itself when turned
                        if (d.rotationDistance(id) > 2 * k) assertEquals(r, MarkerDictionary.rotationOf(found), what + ": rotation");
                    } else {
                        assertTrue(found == -1 || MarkerDictionary.idOf(found) != id, what + " with " + k + " errors: beyond the tolerance");
                    }
                    if (k == 0 || k >= tol) { // OpenCV's scan is slow through JNI: the ends of the range
                        assertEquals(openCvIdentify(cvTol, bits, n), found, what + ", " + k + " errors: OpenCV's identify");
                        // OpenCV's own maxCorrectionBits as the tolerance: the same answer as OpenCV
                        assertEquals(openCvIdentify(cv, bits, n), d.identify(bits, d.maxCorrectionBits()),
                                what + ", " + k + " errors, tolerance maxCorrectionBits: OpenCV's identify");
                    }
                    // exact match: any error rejects the id
                    int exact = d.identify(bits, 0);
                    if (k == 0) assertEquals(id, MarkerDictionary.idOf(exact), what);
                    else assertTrue(exact == -1 || MarkerDictionary.idOf(exact) != id, what + ": exact look-up with " + k + " errors");
                }
                Mat turned = new Mat();
                Core.rotate(img, turned, Core.ROTATE_90_COUNTERCLOCKWISE);
                img.release();
                img = turned;
            }
            img.release();
        }
    }

    @Test
    void correctableBitsOfThePredefinedDictionaries() {
        // OpenCV's maxCorrectionBits promise more than the spacing gives for MIP_36h12, nothing for AprilTag
        assertEquals(12, MarkerDictionary.byName("DICT_ARUCO_MIP_36h12").maxCorrectionBits());
        assertEquals(12, MarkerDictionary.byName("DICT_ARUCO_MIP_36h12").minimumDistance());
        assertEquals(5, MarkerDictionary.byName("DICT_ARUCO_MIP_36h12").correctableBits());
        assertEquals(0, MarkerDictionary.byName("DICT_APRILTAG_36h11").maxCorrectionBits());
        assertEquals(5, MarkerDictionary.byName("DICT_APRILTAG_36h11").correctableBits());
        // original ArUco: two ids one bit apart, and one marker the same when turned half round
        MarkerDictionary orig = MarkerDictionary.byName("DICT_ARUCO_ORIGINAL");
        assertEquals(1, orig.minimumDistance());
        int symmetric = 0;
        for (int id = 0; id < orig.size(); id++) if (orig.rotationDistance(id) == 0) symmetric++;
        assertEquals(1, symmetric);
        assertEquals(0, orig.rotationDistance(1023));
        for (String name : MarkerDictionary.names()) {
            MarkerDictionary d = MarkerDictionary.byName(name);
            if (!name.equals("DICT_ARUCO_MIP_36h12")) assertTrue(d.correctableBits() >= d.maxCorrectionBits(), name);
        }
    }

    /** The minimum distance the slow way: bit matrices turned in the test, distances counted bit by bit. */
    private static int bruteForceMinimumDistance(MarkerDictionary d) {
        int n = d.markerSize();
        int count = d.size();
        boolean[][] bits = new boolean[count][];
        for (int i = 0; i < count; i++) bits[i] = d.bits(i);
        int best = n * n + 1;
        for (int j = 0; j < count; j++) {
            boolean[] t = bits[j];
            for (int r = 0; r < 4; r++) {
                for (int i = 0; i < j; i++) {
                    int h = 0;
                    for (int b = 0; b < t.length; b++) if (bits[i][b] != t[b]) h++;
                    best = Math.min(best, h);
                }
                boolean[] u = new boolean[t.length];
                for (int row = 0; row < n; row++) for (int col = 0; col < n; col++) u[row * n + col] = t[col * n + n - 1 - row];
                t = u;
            }
        }
        return best;
    }

    @ParameterizedTest
    @MethodSource("names")
    void randomMatricesLookUpAsInOpenCv(String name) {
        MarkerDictionary d = MarkerDictionary.byName(name);
        Dictionary cv = Objdetect.getPredefinedDictionary(d.openCvId());
        int n = d.markerSize();
        SplittableRandom rnd = new SplittableRandom(7 + name.hashCode());
        Dictionary[] cvTol = new Dictionary[d.maxCorrectionBits() + 1];
        for (int t = 0; t < cvTol.length; t++) cvTol[t] = withTolerance(cv, t);
        int agreedFound = 0;
        for (int trial = 0; trial < 400; trial++) {
            boolean[] bits = new boolean[n * n];
            for (int i = 0; i < bits.length; i++) bits[i] = rnd.nextBoolean();
            int tol = rnd.nextInt(d.maxCorrectionBits() + 1);
            int found = d.identify(bits, tol);
            assertEquals(openCvIdentify(cvTol[tol], bits, n), found, name + " random matrix " + trial + ", tolerance " + tol);
            if (found >= 0) agreedFound++;
            int id = rnd.nextInt(d.size());
            assertEquals(cv.getDistanceToId(toMat(bits, n), id, true), d.distance(bits, id), name + " distance to " + id);
            assertEquals(cv.getDistanceToId(toMat(bits, n), id, false), d.distance(bits, id, 0), name + " distance to " + id + ", rotation 0");
        }
        assertTrue(agreedFound < 400, name + ": random matrices cannot all be markers");
    }

    @Test
    void blackBorderCheckAsOpenCvs() {
        for (String name : MarkerDictionary.names()) {
            MarkerDictionary d = MarkerDictionary.byName(name);
            int n = d.markerSize();
            int side = n + 2;
            boolean[] cells = d.cellsWithBorder(d.size() - 1, 1);
            assertEquals(0, MarkerBorder.errors(cells, n, 1), name);
            assertTrue(MarkerBorder.isBlack(cells, n, 1, 0), name);
            // the border ring in clockwise order from the top-left
            List<Integer> ring = new ArrayList<>();
            for (int x = 0; x < side; x++) ring.add(x);
            for (int y = 1; y < side; y++) ring.add(y * side + side - 1);
            for (int x = side - 2; x >= 0; x--) ring.add((side - 1) * side + x);
            for (int y = side - 2; y >= 1; y--) ring.add(y * side);
            assertEquals(4 * (side - 1), ring.size());
            boolean[] one = cells.clone();
            one[ring.get(2 * side / 3)] = true;
            assertEquals(1, MarkerBorder.errors(one, n, 1), name);
            assertTrue(!MarkerBorder.isBlack(one, n, 1, 0), name + ": a white border cell fails the strict check");
            int allowed = MarkerBorder.maxErrors(n, MarkerBorder.DEFAULT_MAX_ERRONEOUS_RATE);
            assertEquals((int) (n * n * 0.35), allowed);
            boolean[] many = cells.clone();
            for (int k = 0; k < allowed; k++) many[ring.get(k)] = true;
            assertEquals(allowed, MarkerBorder.errors(many, n, 1), name + ": distinct ring cells");
            assertTrue(MarkerBorder.isBlack(many, n, 1, MarkerBorder.DEFAULT_MAX_ERRONEOUS_RATE), name + ": " + allowed + " white cells tolerated");
            for (int c : ring) {
                if (!many[c]) { many[c] = true; break; }
            }
            assertTrue(!MarkerBorder.isBlack(many, n, 1, MarkerBorder.DEFAULT_MAX_ERRONEOUS_RATE), name + ": " + (allowed + 1) + " white cells rejected");
            // white data cells never count
            boolean[] inner = new boolean[side * side];
            for (int r = 1; r < side - 1; r++) for (int c = 1; c < side - 1; c++) inner[r * side + c] = true;
            assertEquals(0, MarkerBorder.errors(inner, n, 1), name);
        }
        boolean[] two = MarkerDictionary.byName("DICT_4X4_50").cellsWithBorder(3, 2);
        assertEquals(0, MarkerBorder.errors(two, 4, 2));
        two[1 * 8 + 4] = true; // second ring, top side
        assertEquals(1, MarkerBorder.errors(two, 4, 2));
        assertThrows(IllegalArgumentException.class, () -> MarkerBorder.errors(new boolean[35], 4, 1));
    }

    @Test
    void namesAndListsWithClearErrors() {
        assertEquals("DICT_ARUCO_MIP_36h12", MarkerDictionary.byName("aruco_mip_36H12").name());
        assertEquals("DICT_APRILTAG_36h11", MarkerDictionary.byName(" DICT_APRILTAG_36H11 ").name());
        List<MarkerDictionary> l = MarkerDictionary.parseList("DICT_4X4_50, ARUCO_ORIGINAL,DICT_APRILTAG_25h9");
        assertEquals(List.of("DICT_4X4_50", "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_25h9"), l.stream().map(MarkerDictionary::name).toList());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> MarkerDictionary.byName("DICT_9X9_1"));
        assertTrue(e.getMessage().contains("'DICT_9X9_1'") && e.getMessage().contains(String.join(", ", MarkerDictionary.names())), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> MarkerDictionary.parseList("DICT_4X4_50,,DICT_5X5_50"));
        assertTrue(e.getMessage().contains("entry 2"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> MarkerDictionary.parseList("DICT_4X4_50,4x4_50"));
        assertTrue(e.getMessage().contains("DICT_4X4_50 named twice"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> MarkerDictionary.parseList("DICT_4X4_50,DICT_4X4_51"));
        assertTrue(e.getMessage().contains("'DICT_4X4_51'"), e.getMessage());
        MarkerDictionary d = MarkerDictionary.byName("DICT_4X4_50");
        e = assertThrows(IllegalArgumentException.class, () -> d.bits(50));
        assertTrue(e.getMessage().contains("0..49"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> d.identify(new boolean[25], 0));
        assertTrue(e.getMessage().contains("16"), e.getMessage());
        assertEquals(d.maxCorrectionBits() * 6 / 10, d.maxErrorsForRate(0.6));
    }

    /** Cell centres of OpenCV's image of {@code id}, {@code cells} per side (the border included). */
    private static boolean[] sampleCells(Dictionary cv, int id, int cells, int cellPx) {
        Mat img = new Mat();
        int border = (cells - cv.get_markerSize()) / 2;
        Objdetect.generateImageMarker(cv, id, cells * cellPx, img, border);
        byte[] px = new byte[cells * cells * cellPx * cellPx];
        img.get(0, 0, px);
        img.release();
        boolean[] out = new boolean[cells * cells];
        int w = cells * cellPx;
        for (int r = 0; r < cells; r++) {
            for (int c = 0; c < cells; c++) {
                out[r * cells + c] = (px[(r * cellPx + cellPx / 2) * w + c * cellPx + cellPx / 2] & 0xFF) > 127;
            }
        }
        return out;
    }

    private static boolean[] cellsOf(Mat img, int side) {
        byte[] px = new byte[side * side];
        img.get(0, 0, px);
        boolean[] out = new boolean[px.length];
        for (int i = 0; i < px.length; i++) out[i] = (px[i] & 0xFF) > 127;
        return out;
    }

    /** Flips {@code k} distinct bits. */
    private static void flip(boolean[] bits, int k, SplittableRandom rnd) {
        boolean[] done = new boolean[bits.length];
        for (int f = 0; f < k; f++) {
            int i;
            do { i = rnd.nextInt(bits.length); } while (done[i]);
            done[i] = true;
            bits[i] = !bits[i];
        }
    }

    private static Mat toMat(boolean[] bits, int n) {
        Mat m = new Mat(n, n, CvType.CV_8UC1);
        byte[] b = new byte[n * n];
        for (int i = 0; i < b.length; i++) b[i] = (byte) (bits[i] ? 1 : 0);
        m.put(0, 0, b);
        return m;
    }

    /** A copy of OpenCV's dictionary whose maxCorrectionBits is {@code tol}. */
    private static Dictionary withTolerance(Dictionary cv, int tol) {
        Mat bytes = cv.get_bytesList();
        Dictionary d = new Dictionary(bytes, cv.get_markerSize(), tol);
        bytes.release();
        return d;
    }

    /**
     * OpenCV's identify with the tolerance of {@code withTol} (see {@link #withTolerance}) at the
     * correction rate 1, as id·4 + rotation or -1.
     */
    private static int openCvIdentify(Dictionary withTol, boolean[] bits, int n) {
        int[] idx = new int[1];
        int[] rot = new int[1];
        Mat m = toMat(bits, n);
        boolean ok = withTol.identify(m, idx, rot, 1.0);
        m.release();
        return ok ? idx[0] * 4 + rot[0] : -1;
    }
}
