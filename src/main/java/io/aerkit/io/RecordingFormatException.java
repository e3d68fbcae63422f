package io.aerkit.io;

import java.io.IOException;
import java.nio.file.Path;

/**
 * A file that cannot be read as its format says: the message names the file, the byte offset (or
 * line) and what was expected. The only exception type readers throw for bad content.
 */
public class RecordingFormatException extends IOException {
    private final transient Path file;
    private final long offset;

    /** @param offset byte offset of the problem, or -1 when unknown */
    public RecordingFormatException(Path file, long offset, String problem) {
        this(file, offset, problem, null);
    }

    public RecordingFormatException(Path file, long offset, String problem, Throwable cause) {
        super(file + (offset >= 0 ? ": byte " + offset : "") + ": " + problem, cause);
        this.file = file;
        this.offset = offset;
    }

    /** For text formats: a line number instead of a byte offset. */
    public static RecordingFormatException atLine(Path file, long line, String problem) {
        return new RecordingFormatException(file, -1, "line " + line + ": " + problem) { };
    }

    public Path file() { return file; }

    public long offset() { return offset; }

    /** "truncated: the file ends 3 bytes into an 8-byte record": the words of a cut record, singular or plural, "a" or "an". */
    public static String endsInto(long left, int size, String what) {
        String n = Integer.toString(size);
        boolean an = n.startsWith("8") || n.equals("11") || n.equals("18");
        return "truncated: the file ends " + left + (left == 1 ? " byte" : " bytes") + " into " + (an ? "an " : "a ") + n + "-byte " + what;
    }
}
