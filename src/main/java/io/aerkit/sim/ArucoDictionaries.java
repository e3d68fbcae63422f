package io.aerkit.sim;

import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * OpenCV's predefined square-marker dictionaries (org.openpnp:opencv 4.9.0-0, pinned because other
 * versions change the dictionaries' correction bits). Names are OpenCV's: {@code DICT_4X4_50},
 * {@code DICT_ARUCO_MIP_36h12}, ...; the {@code DICT_} prefix and case are optional on input, so
 * {@code ARUCO_MIP_36H12} works too. The native library is loaded on first use.
 */
public final class ArucoDictionaries {
    private static boolean loaded;

    private ArucoDictionaries() { }

    /** Loads OpenCV's native library (once). */
    public static synchronized void loadOpenCv() {
        if (!loaded) {
            nu.pattern.OpenCV.loadLocally();
            loaded = true;
        }
    }

    /** OpenCV's names of all predefined dictionaries, e.g. DICT_4X4_50. */
    public static List<String> names() {
        List<String> l = new ArrayList<>();
        for (Field f : Objdetect.class.getFields()) {
            if (f.getName().startsWith("DICT_") && Modifier.isStatic(f.getModifiers()) && f.getType() == int.class) {
                l.add(f.getName());
            }
        }
        return l;
    }

    /** The OpenCV name of {@code name} (case and the DICT_ prefix optional); the error lists the names. */
    public static String canonical(String name) {
        String key = name.trim().toUpperCase(Locale.ROOT);
        if (!key.startsWith("DICT_")) key = "DICT_" + key;
        for (String n : names()) if (n.toUpperCase(Locale.ROOT).equals(key)) return n;
        throw new IllegalArgumentException("unknown marker dictionary '" + name + "' (known: " + String.join(", ", names()) + ")");
    }

    /** The dictionary called {@code name}. */
    public static Dictionary dictionary(String name) {
        loadOpenCv();
        try {
            return Objdetect.getPredefinedDictionary(Objdetect.class.getField(canonical(name)).getInt(null));
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("OpenCV has no field " + name, e);
        }
    }

    /** Number of markers in the dictionary. */
    public static int size(String name) {
        return dictionary(name).get_bytesList().rows();
    }

    /**
     * The marker's cells including a one-cell black border, row-major from the top-left,
     * {@code (bits+2)²} values, true = white; read from OpenCV's own marker image so that the
     * bit conventions are OpenCV's.
     */
    public static boolean[] cells(String name, int id) {
        Dictionary d = dictionary(name);
        int count = d.get_bytesList().rows();
        if (id < 0 || id >= count) {
            throw new IllegalArgumentException("marker id " + id + " outside 0.." + (count - 1) + " of " + canonical(name));
        }
        int side = d.get_markerSize() + 2;
        Mat img = new Mat();
        // one pixel per cell with a one-cell border
        Objdetect.generateImageMarker(d, id, side, img, 1);
        byte[] px = new byte[side * side];
        img.get(0, 0, px);
        img.release();
        boolean[] out = new boolean[side * side];
        for (int i = 0; i < out.length; i++) out[i] = (px[i] & 0xFF) > 127;
        return out;
    }
}
