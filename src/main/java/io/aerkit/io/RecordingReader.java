package io.aerkit.io;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;

import io.aerkit.event.DropCounts;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;

/**
 * Streams a recording in constant memory, batch by batch, in time order.
 *
 * <p>{@link #read(Batch)} clears the batch and fills it with the next span (cut by count or by
 * time as the {@link ReadOptions} say); it returns false at the end. A truncated or corrupt file
 * first yields every complete event before the damage, then throws a
 * {@link RecordingFormatException} naming the file, the byte offset and the problem. Records the
 * reader discards are counted in {@link #dropped()}, never lost silently.
 *
 * <p>Not thread-safe.
 */
public interface RecordingReader extends AutoCloseable {
    Path path();

    /** Format name as {@code aerkit info} reports it: AEDAT1.0, AEDAT2.0, AEDAT3.1, AEDAT4.0, ECD, EVT2, EVT3, DAT, CSV, ROSBAG1, ROSBAG2, HDF5. */
    String format();

    /** Sensor size and camera name (from the header, or the format's default). */
    SensorGeometry geometry();

    /** Fills {@code into} with the next batch; false when the recording is exhausted. */
    boolean read(Batch into) throws IOException;

    /**
     * The camera's calibration the recording carries (ECD's calib.txt, the first CameraInfo of a ROS
     * bag), if any. {@code --calib} takes precedence over it.
     */
    default Optional<CameraCalibration> calibration() { return Optional.empty(); }

    /** What was discarded so far, by reason. */
    DropCounts dropped();

    /**
     * Records kept but changed so far to fit the reader's policy, by reason (for example
     * {@code time_clamped}: a timestamp older than its predecessor's, returned with the
     * predecessor's time). Empty for readers that change nothing.
     */
    default DropCounts adjusted() { return new DropCounts(); }

    /** True when {@link #seek} is supported. */
    default boolean canSeek() { return false; }

    /**
     * Positions the reader so that the next batch starts with the first data at or after
     * {@code timeUs}.
     */
    default void seek(long timeUs) throws IOException {
        throw new UnsupportedOperationException(format() + " reader cannot seek");
    }

    @Override
    void close() throws IOException;
}
