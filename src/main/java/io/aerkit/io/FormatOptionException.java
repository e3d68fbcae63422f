package io.aerkit.io;

/**
 * A reader or writer option ({@code aedat2.flipX}, {@code aedat4.lanes}, ...) with a value the
 * format does not take: the caller's mistake, not the file's (the CLI reports it as bad usage).
 */
public class FormatOptionException extends IllegalArgumentException {
    public FormatOptionException(String message) { super(message); }
}
