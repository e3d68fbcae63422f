package io.aerkit.viewer;

import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Path;

/** Opens readers for the viewer: {@link Sources} (formats and generator scenes) unless a test supplies its own. */
@FunctionalInterface
public interface Opener {
    RecordingReader open(Path file, ReadOptions options) throws IOException;

    /** The length when the source knows it without reading (generated streams), else −1. */
    default long knownDurationUs(Path file) { return -1; }

    /** True for a live stream: no duration, no seeking, played as it arrives. */
    default boolean isLive(Path file) { return false; }
}
