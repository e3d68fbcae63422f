package io.aerkit.io.calib;

import java.io.IOException;
import java.nio.file.Path;

/** A calibration file that cannot be read: the message names the file, the line (when known) and the problem. */
public final class CalibrationFileException extends IOException {
    private final transient Path file;
    private final int line;

    /** @param line 1-based, or -1 when unknown */
    public CalibrationFileException(Path file, int line, String problem, Throwable cause) {
        super(file + (line > 0 ? ": line " + line : "") + ": " + problem, cause);
        this.file = file;
        this.line = line;
    }

    public CalibrationFileException(Path file, int line, String problem) { this(file, line, problem, null); }

    public Path file() { return file; }

    /** 1-based line of the problem, -1 when unknown. */
    public int line() { return line; }
}
