package io.aerkit.io;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;

import java.io.IOException;

/** Writes batches to a file; {@link #close()} completes the file (tables, footers). Not thread-safe. */
public interface RecordingWriter extends AutoCloseable {
    void write(Batch batch) throws IOException;

    /**
     * What the format could not hold and was therefore not written, by kind (e.g. "triggers" for
     * a text format); empty for formats that keep everything.
     */
    default DropCounts skipped() { return new DropCounts(); }

    /**
     * What was written, but changed to fit the format, by kind (e.g. "imu_clamped": IMU samples
     * with a value beyond AEDAT 2.0's int16 range, written at the range's end); empty for formats
     * that hold every value as given.
     */
    default DropCounts adjusted() { return new DropCounts(); }

    @Override
    void close() throws IOException;
}
