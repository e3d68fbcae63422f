package io.aerkit.io.aedat4;

import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Path;

/**
 * Faults of a memory mapping: a file that shrinks while it is read makes copies from its mapping
 * fault. The JVM leaves such a fault pending (an InternalError at some later safepoint;
 * {@link FileBytes#surfaceFaults}), so the copies of a part cannot be trusted one by one: after a
 * part, {@link #checkNotShrunk} compares the file's size with how far the part read, and a part
 * with a fault is not used at all ({@link #changed}).
 */
final class MappingFaults {
    private MappingFaults() { }

    /**
     * After copies from the mapping up to file offset {@code end}: a copy can only have faulted
     * (and read garbage, its InternalError left pending) if the file has since become shorter than
     * that, so only then is the pending fault made to surface, and an InternalError is thrown
     * either way. One {@code fstat} per part otherwise; nothing when not {@code mapped}.
     */
    static void checkNotShrunk(FileChannel channel, boolean mapped, long end) throws IOException {
        if (!mapped) return;
        long size = channel.size();
        if (size >= end) return;
        FileBytes.surfaceFaults();
        throw new InternalError("the file is now " + size + " bytes long");
    }

    /** The error of a part a fault in the mapping made unusable (the file shrank while it was read). */
    static RecordingFormatException changed(Path path, Part part, InternalError e) {
        return new RecordingFormatException(path, part.offsets[0], "the file changed while it was read (" + e.getMessage() + ")");
    }
}
