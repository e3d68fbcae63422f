package io.aerkit.sim;

/** A scene showing one square fiducial marker. */
public interface MarkerTruth {
    /** OpenCV name of the dictionary, e.g. DICT_4X4_50. */
    String dictionary();

    /** Marker id within the dictionary. */
    int markerId();

    /**
     * The marker's outer corners (black border included) at {@code tUs}, in OpenCV's order:
     * top-left, top-right, bottom-right, bottom-left of the marker image, as x0, y0, ... x3, y3.
     */
    double[] cornersAt(double tUs);

    /** True when the whole marker (all four corners) lies inside the sensor at {@code tUs}. */
    boolean fullyVisibleAt(double tUs);
}
