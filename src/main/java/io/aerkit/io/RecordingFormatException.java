package io.aerkit.io;

import java.io.IOException;
import java.nio.file.Path;

/**
 * A file that cannot be read as its format says: the message names the file, the byte offset (or
 * line) and what was expected. The only exception type readers throw for bad content. Its
 * {@link #kind()} tells a file cut short ({@link Kind#TRUNCATED}: every complete record before it
 * was delivered) and a file whose index alone is missing ({@link Kind#INDEX_UNREADABLE}: nothing
 * was lost) from other damage.
 */
public class RecordingFormatException extends IOException {
    /** What is wrong with the file. */
    public enum Kind {
        /** Content that is not what the format says. */
        DAMAGED,
        /** The file ends inside a record, packet, line or header: a recording cut short. */
        TRUNCATED,
        /** Every record was read, but the file's index (AEDAT 4.0's data table) is missing or unreadable. */
        INDEX_UNREADABLE
    }

    private final transient Path file;
    /** How the message names the source: the file's path, or a stream's address. */
    private final String name;
    private final long offset;
    private final long line;
    private final Kind kind;
    private final String problem;

    /** @param offset byte offset of the problem, or -1 when unknown */
    public RecordingFormatException(Path file, long offset, String problem) {
        this(file, offset, problem, null);
    }

    public RecordingFormatException(Path file, long offset, String problem, Throwable cause) {
        this(file, offset, -1, Kind.DAMAGED, problem, cause);
    }

    /** @param line 1-based line for text formats, else -1 (then the message names the byte offset, when known) */
    protected RecordingFormatException(Path file, long offset, long line, Kind kind, String problem, Throwable cause) {
        this(file, String.valueOf(file), offset, line, kind, problem, cause);
    }

    private RecordingFormatException(Path file, String name, long offset, long line, Kind kind, String problem, Throwable cause) {
        super(name + (line >= 0 ? ": line " + line : offset >= 0 ? ": byte " + offset : "") + ": " + problem, cause);
        this.name = name;
        this.file = file;
        this.offset = offset;
        this.line = line;
        this.kind = kind;
        this.problem = problem;
    }

    /** For text formats: a line number instead of a byte offset. */
    public static RecordingFormatException atLine(Path file, long line, String problem) {
        return new RecordingFormatException(file, -1, line, Kind.DAMAGED, problem, null) { };
    }

    /** The file ends inside what starts at {@code offset}: everything before it was complete. */
    public static RecordingFormatException truncated(Path file, long offset, String problem) {
        return new RecordingFormatException(file, offset, -1, Kind.TRUNCATED, problem, null);
    }

    /** A text file ends inside line {@code line}, which starts at byte {@code offset}. */
    public static RecordingFormatException truncatedAtLine(Path file, long line, long offset, String problem) {
        return new RecordingFormatException(file, offset, line, Kind.TRUNCATED, problem, null);
    }

    /** The same error, known to be a file cut short at its offset. */
    public static RecordingFormatException truncated(RecordingFormatException e) {
        return new RecordingFormatException(e.file, e.name, e.offset, e.line, Kind.TRUNCATED, e.problem, e.getCause());
    }

    /**
     * Bad content on a live stream ({@code tcp://HOST:PORT}, {@code unix:/path}): the message names
     * the stream as given, the byte offset in what its current connection sent, and the problem.
     * {@link #file()} is then the stream's name as a path (only for identification).
     */
    public static RecordingFormatException ofStream(String stream, long offset, Kind kind, String problem, Throwable cause) {
        return new RecordingFormatException(Path.of(stream), stream, offset, -1, kind, problem, cause);
    }

    /** How the message names the source: a file's path, or a live stream's address. */
    public String source() { return name; }

    /** An error of the given kind at a byte offset, with the exception that revealed it (may be null). */
    public static RecordingFormatException of(Path file, long offset, Kind kind, String problem, Throwable cause) {
        return new RecordingFormatException(file, offset, -1, kind, problem, cause);
    }

    /** Every record was read; the index at {@code offset} is missing or unreadable. */
    public static RecordingFormatException indexUnreadable(Path file, long offset, String problem) {
        return new RecordingFormatException(file, offset, -1, Kind.INDEX_UNREADABLE, problem, null);
    }

    public Path file() { return file; }

    /** Byte offset of the problem (for a line, of the line's start when known), or -1. */
    public long offset() { return offset; }

    /** 1-based line of the problem in a text file, or -1. */
    public long line() { return line; }

    public Kind kind() { return kind; }

    /** The problem without the file and position the message starts with. */
    public String problem() { return problem; }

    /** "truncated: the file ends 3 bytes into an 8-byte record": the words of a cut record, singular or plural, "a" or "an". */
    public static String endsInto(long left, int size, String what) {
        String n = Integer.toString(size);
        boolean an = n.startsWith("8") || n.equals("11") || n.equals("18");
        return "truncated: the file ends " + left + (left == 1 ? " byte" : " bytes") + " into " + (an ? "an " : "a ") + n + "-byte " + what;
    }
}
