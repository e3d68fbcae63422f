package io.aerkit.pipeline;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;

/**
 * A per-event filter, in the spirit of jAER's {@code filterPacket(in) → out}.
 *
 * <p>Life cycle: construct (cheap: plug-in discovery instantiates every filter to read its name),
 * {@link #initialize} with the sensor geometry (allocate maps here), then {@link #filterPacket}
 * for each packet in time order, {@link #finish} at the end of the stream. {@link #reset} returns
 * the filter to the state right after {@code initialize}, keeping parameter values.
 *
 * <p>Contract: {@code filterPacket} returns the events the filter passes, either {@code in}
 * itself or an output packet the filter owns and reuses; the returned packet is valid until the
 * next call. The input is not modified. Results go out through {@link #results()}, never to
 * standard output. Frames and IMU samples are delivered, interleaved in time order with the
 * events, to filters that ask for them.
 *
 * <p>Threading: a filter instance is used by one thread at a time; its parameters may be changed
 * from any thread and take effect at the next packet.
 *
 * <p>Plug-ins: implement this interface (usually by extending {@link AbstractEventFilter}), give
 * the class a public no-argument constructor and list it in
 * {@code META-INF/services/io.aerkit.pipeline.EventFilter}; see docs/plugins.md.
 */
public interface EventFilter {
    /** The registry name, lower-case, unique, e.g. "refractory". */
    String name();

    /** One line saying what the filter does. */
    String description();

    /** The filter's parameter descriptors (live: setting a value changes the filter). */
    Parameters parameters();

    /** The filter's result publishers. */
    Results results();

    /** Prepares the filter for a sensor; called before the first packet and when the sensor changes. */
    void initialize(SensorGeometry geometry);

    /**
     * Prepares the filter for a sensor and the camera's calibration ({@code null} when none is
     * known: no {@code --calib} and none in the recording). The chain calls this one; the default
     * ignores the calibration and calls {@link #initialize(SensorGeometry)}, so filters that do not
     * need the camera's geometry implement only that. A filter that needs a calibration and gets
     * none throws here (see {@link AbstractEventFilter#requireCalibration()}).
     */
    default void initialize(SensorGeometry geometry, CameraCalibration calibration) { initialize(geometry); }

    /** Filters one packet (events sorted by time) and returns the events passed. */
    EventPacket filterPacket(EventPacket in);

    /** Clears all state, as right after {@link #initialize}. */
    void reset();

    /**
     * Events this filter discarded for reasons other than its purpose (e.g. coordinates outside the
     * sensor), by reason; the chain's in/out counts cover the rest.
     */
    default io.aerkit.event.DropCounts dropped() { return new io.aerkit.event.DropCounts(); }

    /** End of the stream: emit pending results. */
    default void finish() { }

    /** True when the filter wants APS frames through {@link #acceptFrame}. */
    default boolean wantsFrames() { return false; }

    default void acceptFrame(Frame frame) { }

    /**
     * True when the filter cannot work without APS frames (a frame-seeded tracker): a replay of a
     * recording that delivered none is an error naming what the filter needs (the default: false).
     */
    default boolean needsFrames() { return false; }

    /** True when the filter wants IMU samples through {@link #acceptImu}. */
    default boolean wantsImu() { return false; }

    /** Sample {@code index} of {@code imu}; every event before it has been filtered already. */
    default void acceptImu(ImuPacket imu, int index) { }

    /**
     * False (the default) when every event this filter passes is one of its input events with every
     * field unchanged, in input order (a subsequence); true when it moves, re-times or makes events
     * (an undistortion, a crop that shifts coordinates). The conformance suite checks the former.
     */
    default boolean changesEvents() { return false; }

    /**
     * Writes the filter's whole state (everything {@link #reset} clears; not its parameters) so that
     * {@link #restoreState} on a fresh instance, initialised for the same sensor and with the same
     * parameter values, continues exactly as this one would: the same events passed and the same
     * results. Called between packets. Start with {@link StateWriter#tag} (name and layout version).
     * The checkpoints of a distributed job and the viewer's seek rely on it.
     */
    default void saveState(StateWriter out) {
        throw new UnsupportedOperationException(name() + " cannot save its state");
    }

    /** Reads what {@link #saveState} wrote, on an initialised instance; see there. */
    default void restoreState(StateReader in) {
        throw new UnsupportedOperationException(name() + " cannot restore its state");
    }

    /**
     * A generator scene on which this filter produces results, as {@code aerkit simulate} names it
     * (e.g. "rotating-bar"); the conformance suite runs every filter with result kinds on it, so that
     * none of its comparisons is vacuous. Empty: the suite's default scene.
     */
    default String exampleScene() { return ""; }
}
