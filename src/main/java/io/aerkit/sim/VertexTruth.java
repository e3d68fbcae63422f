package io.aerkit.sim;

/** A scene with tracked corner points (e.g. the star's tips and inner corners). */
public interface VertexTruth {
    /** Number of vertices; stable over time. */
    int vertexCount();

    /** Exact vertex positions at {@code tUs} as x0, y0, x1, y1, ... (pixel coordinates). A new array each call. */
    double[] verticesAt(double tUs);
}
