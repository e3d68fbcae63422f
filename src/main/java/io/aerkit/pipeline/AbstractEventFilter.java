package io.aerkit.pipeline;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;

import java.util.Optional;

/**
 * Base for filters: name, description, parameters, results, the sensor geometry and a reused
 * output packet. Subclasses declare parameters as fields via {@link #params}, implement
 * {@link #onInitialize}, {@link #filterPacket} and {@link #reset}.
 */
public abstract class AbstractEventFilter implements EventFilter {
    private final String name;
    private final String description;
    protected final Parameters params;
    protected final Results results = new Results();
    private final EventPacket out = new EventPacket(1024);
    private SensorGeometry geometry;
    private CameraCalibration calibration;
    /** Discards other than by the filter's purpose, by reason (see {@link #dropped()}). */
    protected final DropCounts drops = new DropCounts();

    protected AbstractEventFilter(String name, String description) {
        this.name = name;
        this.description = description;
        this.params = new Parameters(name);
    }

    @Override public final String name() { return name; }
    @Override public final String description() { return description; }
    @Override public final Parameters parameters() { return params; }
    @Override public final Results results() { return results; }
    @Override public DropCounts dropped() { return drops; }

    /** The sensor this filter was initialised for. */
    public final SensorGeometry geometry() {
        if (geometry == null) throw new IllegalStateException(name + " was not initialised with a sensor geometry");
        return geometry;
    }

    protected final boolean isInitialized() { return geometry != null; }

    /** Initialises without a calibration: {@code initialize(g, null)}. */
    @Override
    public final void initialize(SensorGeometry g) {
        initialize(g, null);
    }

    /**
     * Keeps the calibration (checked against the sensor's size, and given the sensor's size when it
     * has none) and calls {@link #onInitialize}.
     */
    @Override
    public final void initialize(SensorGeometry g, CameraCalibration c) {
        if (c != null) c.checkFits(g);
        geometry = g;
        calibration = c == null ? null : c.withSizeOf(g);
        onInitialize(g);
    }

    /** The camera's calibration given at initialisation, if any. */
    public final Optional<CameraCalibration> calibration() { return Optional.ofNullable(calibration); }

    /**
     * The camera's calibration, for filters that cannot work without one (call it in
     * {@link #onInitialize}): an {@link IllegalStateException} naming the ways to give one when
     * there is none.
     */
    protected final CameraCalibration requireCalibration() {
        if (calibration == null) throw new IllegalStateException(missingCalibrationMessage(name));
        return calibration;
    }

    /** What a filter that needs a calibration says when it has none. */
    public static String missingCalibrationMessage(String filter) {
        return filter + " needs a camera calibration and has none: give --calib fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] or --calib FILE"
                + " (OpenCV YAML/XML, ROS camera_info YAML, Kalibr camchain.yaml), or a recording that carries one (ECD calib.txt);"
                + " docs/calibration.md";
    }

    /** Allocates per-sensor state; also the place to size maps. */
    protected abstract void onInitialize(SensorGeometry g);

    /** The reused output packet, cleared and with room for {@code capacity} events. */
    protected final EventPacket output(int capacity) {
        out.clear();
        out.ensureCapacity(capacity);
        return out;
    }

    private byte[] keep = new byte[1024];

    /** A reused per-event 0/1 array of at least {@code n} entries, for {@link #select}. */
    protected final byte[] keepMask(int n) {
        if (keep.length < n) keep = new byte[Math.max(n, keep.length * 2)];
        return keep;
    }

    /** The reused output packet holding the events of {@code in} whose mask entry is 1. */
    protected final EventPacket select(EventPacket in, byte[] mask) {
        EventPacket o = output(in.size() + 1);
        o.addSelected(in, mask);
        return o;
    }

    /**
     * Starts a {@link #saveState}: the tag {@code name/version}, then the sensor's width and height,
     * so that restoring into an instance for another sensor fails even when the filter keeps no
     * per-pixel state.
     */
    protected final void writeStateHeader(StateWriter out, int version) {
        SensorGeometry g = geometry();
        out.tag(name + "/" + version).i32(g.width()).i32(g.height());
    }

    /** Reads what {@link #writeStateHeader} wrote; an {@link IllegalStateException} when tag or sensor differ. */
    protected final void readStateHeader(StateReader in, int version) {
        SensorGeometry g = geometry();
        in.expectTag(name + "/" + version);
        int w = in.i32();
        int h = in.i32();
        if (w != g.width() || h != g.height()) {
            throw new IllegalStateException("state of " + name + ": saved for a " + w + "x" + h
                    + " sensor, this instance is initialised for " + g.width() + "x" + g.height());
        }
    }

    @Override
    public String toString() { return name; }
}
