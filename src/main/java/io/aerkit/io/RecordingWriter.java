package io.aerkit.io;

import io.aerkit.event.Batch;

import java.io.IOException;

/** Writes batches to a file; {@link #close()} completes the file (tables, footers). Not thread-safe. */
public interface RecordingWriter extends AutoCloseable {
    void write(Batch batch) throws IOException;

    @Override
    void close() throws IOException;
}
