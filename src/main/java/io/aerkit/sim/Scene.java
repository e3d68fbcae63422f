package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameters;

/**
 * A synthetic scene: what the sensor sees as a function of time, with its exact ground truth.
 *
 * <p>Life cycle: set parameters through {@link #parameters()} (the same descriptors as a filter's,
 * so the CLI's {@code --set param=value} works), then {@link #prepare} freezes them for a sensor
 * geometry and seed; after that {@link #render} is a pure function of time, so the simulator may
 * render any instant in any order (events, then frames centred on a later timestamp).
 *
 * <p>Coordinates: continuous pixel coordinates with pixel centres at integers; pixel (x, y) covers
 * [x−½, x+½] × [y−½, y+½], x right, y down, the same frame as event coordinates. Intensities are
 * linear irradiance, white ≈ 1.
 *
 * <p>Ground truth is offered by implementing the truth interfaces: {@link EdgeTruth} (true edges
 * as segments), {@link MotionTruth} (rigid motion), {@link VertexTruth}, {@link MarkerTruth};
 * per-event labels through {@link #hasLabels()} and {@link #label(int)}. Not thread-safe.
 */
public interface Scene {
    /** Name on the command line, e.g. {@code rotating-bar}. */
    String name();

    /** One line for {@code aerkit simulate --list}. */
    String description();

    /** The scene's parameters; changes take effect at the next {@link #prepare}. */
    Parameters parameters();

    /** Sensor the scene is designed for (DAVIS240 unless said otherwise). */
    default SensorGeometry defaultGeometry() { return SensorGeometry.DAVIS240; }

    /** Reads the parameters and builds the scene for this sensor; textures are drawn from {@code seed}. */
    void prepare(SensorGeometry geometry, long seed);

    /**
     * Writes the exact pixel-area average of the linear intensity at time {@code tUs} into
     * {@code image} (row-major, {@code width × height}); every pixel is overwritten.
     */
    void render(double tUs, float[] image);

    /**
     * An upper bound of the image-plane speed (px/s) of any visible point at time {@code tUs}; the
     * simulator picks its sampling step from it so that nothing moves more than a fraction of a
     * pixel between samples.
     */
    double maxSpeedPxPerS(double tUs);

    /**
     * IMU reading at {@code tUs} in the camera frame (x right, y down, z forward): {@code out[0..2]}
     * specific force in g, {@code out[3..5]} angular velocity in °/s. The default is a camera at rest
     * and level: gravity reads 1 g upwards, (0, −1, 0), no rotation.
     */
    default void imu(double tUs, double[] out) {
        out[0] = 0; out[1] = -1; out[2] = 0;
        out[3] = 0; out[4] = 0; out[5] = 0;
    }

    /** What the labels mean, label 0 first (written to the truth JSON); the default: background, object. */
    default java.util.List<String> labelMeanings() { return java.util.List.of("background", "object"); }

    /** True when the scene labels events (e.g. object versus background). */
    default boolean hasLabels() { return false; }

    /**
     * Prepares {@link #label} for the events fired between {@code t0Us} and {@code t1Us} (two
     * consecutive samples). Called only when {@link #hasLabels()}.
     */
    default void labelInterval(double t0Us, double t1Us) { }

    /**
     * Label of events at pixel index {@code y*width+x} in the interval given to the latest
     * {@link #labelInterval} (0 background; scenes document other values).
     */
    default int label(int pixel) { return 0; }
}
