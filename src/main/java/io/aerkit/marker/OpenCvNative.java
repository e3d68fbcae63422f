package io.aerkit.marker;

/**
 * Loads OpenCV's native library (org.openpnp:opencv, which unpacks it for the platform) once per
 * JVM. Everything here that calls OpenCV calls {@link #load()} first.
 */
public final class OpenCvNative {
    private static boolean loaded;

    private OpenCvNative() { }

    /** Loads the native library on the first call; later calls return at once. */
    public static synchronized void load() {
        if (!loaded) {
            nu.pattern.OpenCV.loadLocally();
            loaded = true;
        }
    }
}
