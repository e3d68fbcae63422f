package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.RecordingReader;

import java.nio.file.Path;

/**
 * A simulation seen as a {@link RecordingReader}, so anything that replays recordings (the filter
 * chain, the viewer, tests) can run on a synthetic stream without a file. {@link #path()} is
 * {@code sim:SCENE}; {@link #format()} is {@code SIM}. The simulator must not be started again
 * while this reader is in use. {@link #dropped()} is empty: nothing of the stream is lost on the way;
 * the events the sensor model itself suppresses (refractory period) are counted in
 * {@code simulator().dropped()}.
 */
public final class SimulatedRecording implements RecordingReader {
    private final Simulator sim;
    private final DropCounts none = new DropCounts();

    /** Starts {@code sim} for {@code durationUs} on {@code g} (null: the scene's default). */
    public SimulatedRecording(Simulator sim, SensorGeometry g, long durationUs) {
        this.sim = sim;
        sim.start(g, durationUs);
    }

    public Simulator simulator() { return sim; }

    @Override public Path path() { return Path.of("sim:" + sim.scene().name()); }
    @Override public String format() { return "SIM"; }
    @Override public SensorGeometry geometry() { return sim.geometry(); }
    @Override public boolean read(Batch into) { return sim.next(into); }
    @Override public DropCounts dropped() { return none; }
    @Override public void close() { }
}
