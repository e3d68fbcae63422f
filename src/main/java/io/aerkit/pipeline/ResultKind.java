package io.aerkit.pipeline;

import java.util.Objects;

/**
 * The kind of a result: its type, the fixed file name it is written to by {@code aerkit run}, the
 * CSV (or text) header, and how one result becomes lines of that file.
 *
 * @param name     short name, e.g. "segments"
 * @param fileName fixed output file name, e.g. "segments.csv"
 * @param header   first line of the file (without newline), or empty for none
 * @param type     the result class
 * @param rows     appends one result as zero or more complete lines (each ending in '\n')
 */
public record ResultKind<R extends Result>(String name, String fileName, String header, Class<R> type,
                                           RowWriter<? super R> rows) {
    public ResultKind {
        Objects.requireNonNull(name);
        Objects.requireNonNull(fileName);
        Objects.requireNonNull(type);
        Objects.requireNonNull(rows);
        if (header == null) header = "";
    }

    /** Turns a result into text lines. */
    @FunctionalInterface
    public interface RowWriter<R> {
        void append(R result, StringBuilder out);
    }

    /** Appends {@code r} (which must be of this kind's type) as lines. */
    public void appendRows(Result r, StringBuilder out) {
        rows.append(type.cast(r), out);
    }

    /** Appends {@code v} with three decimals, see {@link #appendFixed}. */
    public static void appendFixed3(double v, StringBuilder out) { appendFixed(v, 3, out); }

    /**
     * Appends {@code v} with {@code digits} decimals (1 to 9), without String.format (locale-free
     * and cheap: this runs for every row of the result files).
     */
    public static void appendFixed(double v, int digits, StringBuilder out) {
        long scale = 10;
        for (int k = 1; k < digits; k++) scale *= 10;
        long r = Math.round(v * scale);
        if (r < 0) {
            out.append('-');
            r = -r;
        }
        out.append(r / scale).append('.');
        long frac = r % scale;
        for (long p = scale / 10; p > 1 && frac < p; p /= 10) out.append('0');
        out.append(frac);
    }
}
