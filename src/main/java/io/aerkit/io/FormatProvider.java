package io.aerkit.io;

import java.io.IOException;
import java.nio.file.Path;

/**
 * One file format. Providers are found with {@link java.util.ServiceLoader}
 * ({@code META-INF/services/io.aerkit.io.FormatProvider}); {@link Formats} asks each to
 * {@link #probe} a file's first bytes, so formats are detected from content, not extensions.
 */
public interface FormatProvider {
    /** The name {@code aerkit info} reports (AEDAT4.0, EVT2, ...). */
    String name();

    /**
     * File extensions (lower-case, no dot) the format's files usually have: used to choose a writer
     * for an output path, and by batch replay to tell an unreadable recording from an unrelated file.
     */
    default java.util.List<String> extensions() { return java.util.List.of(); }

    /**
     * How sure the provider is that a file starting with {@code head} (up to 64 KiB; fewer when the
     * file is shorter) is in its format: 0 no, 1..100 more and more sure.
     * {@code path} may be a directory (Event Camera Dataset folders).
     */
    int probe(Path path, byte[] head);

    /** The format-option keys this format understands ({@link ReadOptions#formatOptions}), e.g. "aedat2.flipX". */
    default java.util.List<String> optionKeys() { return java.util.List.of(); }

    default boolean canRead() { return true; }

    default boolean canWrite() { return false; }

    RecordingReader openReader(Path path, ReadOptions options) throws IOException;

    default RecordingWriter openWriter(Path path, WriteOptions options) throws IOException {
        throw new UnsupportedOperationException("aerkit cannot write " + name());
    }
}
