package io.aerkit.marker;

import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * A square binary marker dictionary, read from OpenCV's own dictionary bytes (org.openpnp:opencv
 * 4.9.0-0, pinned because other versions change the dictionaries' correction bits): every OpenCV
 * predefined dictionary under OpenCV's name ({@code DICT_4X4_50} … {@code DICT_7X7_1000},
 * {@code DICT_ARUCO_ORIGINAL}, {@code DICT_APRILTAG_16h5/25h9/36h10/36h11},
 * {@code DICT_ARUCO_MIP_36h12}).
 *
 * <p>Bit matrices are {@code markerSize²} values, row-major from the marker's top-left,
 * {@code true} = white (OpenCV's bit 1). {@link #identify} is OpenCV's
 * {@code Dictionary::identify}: ids are tried in order, for each the smallest Hamming distance
 * over the four rotations OpenCV stores, and the first id within the tolerance wins. Rotation
 * {@code r} means the matrix looked up is the marker turned {@code r} quarter turns
 * counter-clockwise (OpenCV's convention: its detector then rotates the candidate's corners by
 * {@code r} to put the marker's top-left first).
 *
 * <p>Instances are immutable and shared ({@link #byName} caches them); safe from any thread.
 */
public final class MarkerDictionary {
    /** OpenCV's predefined dictionaries, in OpenCV's enum order. */
    private static final String[] NAMES = {
        "DICT_4X4_50", "DICT_4X4_100", "DICT_4X4_250", "DICT_4X4_1000",
        "DICT_5X5_50", "DICT_5X5_100", "DICT_5X5_250", "DICT_5X5_1000",
        "DICT_6X6_50", "DICT_6X6_100", "DICT_6X6_250", "DICT_6X6_1000",
        "DICT_7X7_50", "DICT_7X7_100", "DICT_7X7_250", "DICT_7X7_1000",
        "DICT_ARUCO_ORIGINAL",
        "DICT_APRILTAG_16h5", "DICT_APRILTAG_25h9", "DICT_APRILTAG_36h10", "DICT_APRILTAG_36h11",
        "DICT_ARUCO_MIP_36h12",
    };
    private static final int[] OPENCV_IDS = {
        Objdetect.DICT_4X4_50, Objdetect.DICT_4X4_100, Objdetect.DICT_4X4_250, Objdetect.DICT_4X4_1000,
        Objdetect.DICT_5X5_50, Objdetect.DICT_5X5_100, Objdetect.DICT_5X5_250, Objdetect.DICT_5X5_1000,
        Objdetect.DICT_6X6_50, Objdetect.DICT_6X6_100, Objdetect.DICT_6X6_250, Objdetect.DICT_6X6_1000,
        Objdetect.DICT_7X7_50, Objdetect.DICT_7X7_100, Objdetect.DICT_7X7_250, Objdetect.DICT_7X7_1000,
        Objdetect.DICT_ARUCO_ORIGINAL,
        Objdetect.DICT_APRILTAG_16h5, Objdetect.DICT_APRILTAG_25h9, Objdetect.DICT_APRILTAG_36h10, Objdetect.DICT_APRILTAG_36h11,
        Objdetect.DICT_ARUCO_MIP_36h12,
    };
    private static final Map<String, MarkerDictionary> CACHE = new ConcurrentHashMap<>();

    private final String name;
    private final int openCvId;
    private final int markerSize;
    private final int maxCorrectionBits;
    private final int count;
    private final int nBits;
    /** 64-bit words per matrix. */
    private final int words;
    /** Packed matrices: {@code codes[((id·4) + rotation)·words + w]}, bit i of the matrix at word i/64, bit i%64. */
    private final long[] codes;
    /** {@link #minimumDistance}, computed on first use; -1 before. */
    private volatile int minimumDistance = -1;

    private MarkerDictionary(String name, int openCvId, int markerSize, int maxCorrectionBits, int count, long[] codes) {
        this.name = name;
        this.openCvId = openCvId;
        this.markerSize = markerSize;
        this.maxCorrectionBits = maxCorrectionBits;
        this.count = count;
        this.nBits = markerSize * markerSize;
        this.words = (nBits + 63) >>> 6;
        this.codes = codes;
    }

    /** OpenCV's names of all predefined dictionaries, in OpenCV's order. */
    public static List<String> names() { return List.of(NAMES); }

    /**
     * OpenCV's name for {@code name}: case and the {@code DICT_} prefix are optional, so
     * {@code aruco_mip_36h12} gives {@code DICT_ARUCO_MIP_36h12}; the error lists the known names.
     */
    public static String canonicalName(String name) {
        String key = name.trim().toUpperCase(Locale.ROOT);
        if (!key.startsWith("DICT_")) key = "DICT_" + key;
        for (String n : NAMES) if (n.toUpperCase(Locale.ROOT).equals(key)) return n;
        throw new IllegalArgumentException("unknown marker dictionary '" + name + "' (known: " + String.join(", ", NAMES) + ")");
    }

    /** The predefined dictionary called {@code name} (see {@link #canonicalName}), read from OpenCV once. */
    public static MarkerDictionary byName(String name) {
        String canonical = canonicalName(name);
        return CACHE.computeIfAbsent(canonical, MarkerDictionary::load);
    }

    /**
     * A comma-separated list of dictionary names, e.g. {@code "DICT_4X4_50, DICT_ARUCO_ORIGINAL"},
     * in the order given. An empty entry or a dictionary named twice is an error.
     */
    public static List<MarkerDictionary> parseList(String list) {
        List<MarkerDictionary> out = new ArrayList<>();
        Set<String> seen = new HashSet<>();
        String[] parts = list.split(",", -1);
        for (int i = 0; i < parts.length; i++) {
            if (parts[i].isBlank()) {
                throw new IllegalArgumentException("empty dictionary name at entry " + (i + 1) + " of '" + list
                        + "' (known: " + String.join(", ", NAMES) + ")");
            }
            MarkerDictionary d = byName(parts[i]);
            if (!seen.add(d.name)) {
                throw new IllegalArgumentException("dictionary " + d.name + " named twice in '" + list + "'");
            }
            out.add(d);
        }
        return List.copyOf(out);
    }

    private static MarkerDictionary load(String canonical) {
        int k = List.of(NAMES).indexOf(canonical);
        OpenCvNative.load();
        Dictionary d = Objdetect.getPredefinedDictionary(OPENCV_IDS[k]);
        Mat bytesList = d.get_bytesList();
        int n = d.get_markerSize();
        int rows = bytesList.rows();
        int nBytes = (n * n + 7) / 8;
        if (bytesList.cols() != nBytes || bytesList.channels() != 4) {
            throw new IllegalStateException(canonical + ": OpenCV's byte list is " + bytesList.cols() + "×" + bytesList.channels()
                    + " bytes per marker, expected " + nBytes + "×4 for " + n + "×" + n + " bits");
        }
        byte[] bytes = new byte[rows * nBytes * 4];
        bytesList.get(0, 0, bytes);
        bytesList.release();
        return fromOpenCvBytes(canonical, OPENCV_IDS[k], n, d.get_maxCorrectionBits(), rows, bytes);
    }

    /**
     * A dictionary from bytes laid out as OpenCV's {@code bytesList}: per marker four blocks (one per
     * rotation) of {@code ceil(n²/8)} bytes; bits row-major, most significant first, the last byte
     * holding the remaining bits in its low positions.
     */
    static MarkerDictionary fromOpenCvBytes(String name, int openCvId, int markerSize, int maxCorrectionBits, int count, byte[] bytes) {
        int nBits = markerSize * markerSize;
        int nBytes = (nBits + 7) / 8;
        int words = (nBits + 63) >>> 6;
        if (bytes.length != count * 4 * nBytes) {
            throw new IllegalArgumentException(name + ": " + bytes.length + " bytes for " + count + " markers of " + nBits + " bits");
        }
        long[] codes = new long[count * 4 * words];
        for (int id = 0; id < count; id++) {
            for (int r = 0; r < 4; r++) {
                int base = (id * 4 + r) * nBytes;
                int out = (id * 4 + r) * words;
                for (int i = 0; i < nBits; i++) {
                    int b = i >>> 3;
                    int inByte = Math.min(8, nBits - 8 * b);
                    int shift = inByte - 1 - (i & 7);
                    if (((bytes[base + b] >>> shift) & 1) != 0) codes[out + (i >>> 6)] |= 1L << (i & 63);
                }
            }
        }
        return new MarkerDictionary(name, openCvId, markerSize, maxCorrectionBits, count, codes);
    }

    /** OpenCV's name, e.g. {@code DICT_4X4_50}. */
    public String name() { return name; }

    /** OpenCV's {@code PredefinedDictionaryType} value ({@code Objdetect.DICT_…}), for OpenCV's own detector. */
    public int openCvId() { return openCvId; }

    /** Data cells per side, without the border. */
    public int markerSize() { return markerSize; }

    /** OpenCV's {@code maxCorrectionBits}: the bit errors the dictionary's spacing can correct. */
    public int maxCorrectionBits() { return maxCorrectionBits; }

    /** Number of markers; ids are {@code 0..size()-1}. */
    public int size() { return count; }

    /**
     * The smallest Hamming distance between two different ids, over all their rotations (computed
     * on the first call, O(size²)). Look-ups with up to {@link #correctableBits} errors can never
     * return a wrong id.
     */
    public int minimumDistance() {
        int d = minimumDistance;
        if (d < 0) {
            d = nBits + 1;
            for (int i = 0; i < count; i++) {
                int a = i * 4 * words;
                for (int j = i + 1; j < count; j++) {
                    for (int r = 0; r < 4; r++) {
                        int b = (j * 4 + r) * words;
                        int h = 0;
                        for (int w = 0; w < words; w++) h += Long.bitCount(codes[a + w] ^ codes[b + w]);
                        if (h < d) d = h;
                    }
                }
            }
            minimumDistance = d;
        }
        return d;
    }

    /**
     * The bit errors a look-up corrects without ever returning a wrong id:
     * {@code (minimumDistance() - 1) / 2}. OpenCV's {@link #maxCorrectionBits} is sometimes more
     * (DICT_ARUCO_MIP_36h12: 12 against 5 here) and sometimes less (the AprilTag families: 0).
     */
    public int correctableBits() { return Math.max(0, (minimumDistance() - 1) / 2); }

    /**
     * The smallest Hamming distance between {@code id} and itself turned one, two or three quarter
     * turns: 0 for a marker whose rotation cannot be told (one in DICT_ARUCO_ORIGINAL).
     */
    public int rotationDistance(int id) {
        checkId(id);
        int base = id * 4 * words;
        int d = nBits + 1;
        for (int r = 1; r < 4; r++) {
            int h = 0;
            for (int w = 0; w < words; w++) h += Long.bitCount(codes[base + w] ^ codes[base + r * words + w]);
            d = Math.min(d, h);
        }
        return d;
    }

    /**
     * OpenCV's tolerance for an {@code errorCorrectionRate} (ArucoDetector's parameter, default 0.6):
     * {@code floor(maxCorrectionBits · rate)}.
     */
    public int maxErrorsForRate(double errorCorrectionRate) {
        if (!(errorCorrectionRate >= 0)) throw new IllegalArgumentException("error correction rate " + errorCorrectionRate + " below 0");
        return (int) (maxCorrectionBits * errorCorrectionRate);
    }

    /** The bit matrix of {@code id}, row-major, true = white (a new array). */
    public boolean[] bits(int id) {
        checkId(id);
        boolean[] out = new boolean[nBits];
        int base = id * 4 * words;
        for (int i = 0; i < nBits; i++) out[i] = (codes[base + (i >>> 6)] >>> (i & 63) & 1) != 0;
        return out;
    }

    /**
     * The cells of {@code id} with a black border {@code borderBits} wide, row-major,
     * {@code (markerSize + 2·borderBits)²} values, true = white: what OpenCV's
     * {@code generateImageMarker} draws at one pixel per cell.
     */
    public boolean[] cellsWithBorder(int id, int borderBits) {
        if (borderBits < 1) throw new IllegalArgumentException("border of " + borderBits + " cells: at least 1");
        boolean[] inner = bits(id);
        int side = markerSize + 2 * borderBits;
        boolean[] out = new boolean[side * side];
        for (int r = 0; r < markerSize; r++) {
            System.arraycopy(inner, r * markerSize, out, (r + borderBits) * side + borderBits, markerSize);
        }
        return out;
    }

    /** Hamming distance between {@code bits} and {@code id} turned {@code rotation} quarter turns counter-clockwise. */
    public int distance(boolean[] bits, int id, int rotation) {
        checkId(id);
        if (rotation < 0 || rotation > 3) throw new IllegalArgumentException("rotation " + rotation + " outside 0..3");
        long[] packed = pack(bits);
        int base = (id * 4 + rotation) * words;
        int d = 0;
        for (int w = 0; w < words; w++) d += Long.bitCount(packed[w] ^ codes[base + w]);
        return d;
    }

    /** The smallest Hamming distance between {@code bits} and {@code id} over the four rotations. */
    public int distance(boolean[] bits, int id) {
        int best = Integer.MAX_VALUE;
        for (int r = 0; r < 4; r++) best = Math.min(best, distance(bits, id, r));
        return best;
    }

    /**
     * OpenCV's {@code Dictionary::identify}: the first id (in id order) whose best rotation lies
     * within {@code maxErrors} bit errors of {@code bits} ({@code markerSize²} values, row-major,
     * true = white). Returns {@code id·4 + rotation} (see {@link #idOf}, {@link #rotationOf}),
     * or -1 when no id is that close. Tolerances above {@link #maxCorrectionBits} are allowed but
     * may then return a wrong id, as in OpenCV. Allocates nothing for markers up to 8×8.
     */
    public int identify(boolean[] bits, int maxErrors) {
        if (maxErrors < 0) throw new IllegalArgumentException("tolerated bit errors " + maxErrors + " below 0");
        if (words == 1) {
            long c = pack1(bits);
            for (int id = 0, base = 0; id < count; id++, base += 4) {
                int best = Integer.MAX_VALUE;
                int bestR = -1;
                for (int r = 0; r < 4; r++) {
                    int d = Long.bitCount(c ^ codes[base + r]);
                    if (d < best) { best = d; bestR = r; }
                }
                if (best <= maxErrors) return id * 4 + bestR;
            }
            return -1;
        }
        long[] c = pack(bits);
        for (int id = 0; id < count; id++) {
            int best = Integer.MAX_VALUE;
            int bestR = -1;
            for (int r = 0; r < 4; r++) {
                int base = (id * 4 + r) * words;
                int d = 0;
                for (int w = 0; w < words; w++) d += Long.bitCount(c[w] ^ codes[base + w]);
                if (d < best) { best = d; bestR = r; }
            }
            if (best <= maxErrors) return id * 4 + bestR;
        }
        return -1;
    }

    /** The id in a result of {@link #identify} (not -1). */
    public static int idOf(int identified) { return identified >> 2; }

    /** The rotation (0..3 quarter turns counter-clockwise) in a result of {@link #identify} (not -1). */
    public static int rotationOf(int identified) { return identified & 3; }

    private long pack1(boolean[] bits) {
        checkBits(bits);
        long c = 0;
        for (int i = 0; i < nBits; i++) if (bits[i]) c |= 1L << i;
        return c;
    }

    private long[] pack(boolean[] bits) {
        checkBits(bits);
        long[] c = new long[words];
        for (int i = 0; i < nBits; i++) if (bits[i]) c[i >>> 6] |= 1L << (i & 63);
        return c;
    }

    private void checkBits(boolean[] bits) {
        if (bits.length != nBits) {
            throw new IllegalArgumentException(bits.length + " bits given, " + name + " markers have " + markerSize + "×" + markerSize + " = " + nBits);
        }
    }

    private void checkId(int id) {
        if (id < 0 || id >= count) throw new IllegalArgumentException("marker id " + id + " outside 0.." + (count - 1) + " of " + name);
    }

    @Override
    public String toString() { return name; }
}
