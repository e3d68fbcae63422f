package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameters;

/** Base for scenes: name, description, parameter descriptors and the prepared geometry. */
public abstract class AbstractScene implements Scene {
    private final String name;
    private final String description;
    /** Declare parameters as fields through this, like a filter's. */
    protected final Parameters params;
    /** Set by {@link #prepare}. */
    protected int width;
    protected int height;
    private SensorGeometry geometry;

    protected AbstractScene(String name, String description) {
        this.name = name;
        this.description = description;
        this.params = new Parameters(name);
    }

    @Override public final String name() { return name; }
    @Override public final String description() { return description; }
    @Override public final Parameters parameters() { return params; }

    /** The geometry given to {@link #prepare}. */
    public final SensorGeometry geometry() {
        if (geometry == null) throw new IllegalStateException(name + " was not prepared");
        return geometry;
    }

    @Override
    public final void prepare(SensorGeometry g, long seed) {
        geometry = g;
        width = g.width();
        height = g.height();
        onPrepare(g, seed);
    }

    /** Reads the parameters into plain fields and builds the scene. */
    protected abstract void onPrepare(SensorGeometry g, long seed);

    /** Fills {@code image} with one value. */
    protected static void fill(float[] image, float v) {
        java.util.Arrays.fill(image, v);
    }

    @Override
    public String toString() { return name; }
}
