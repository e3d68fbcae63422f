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

    /** Appends {@code v} with three decimals, without String.format (locale-free and cheap: this runs for every row). */
    public static void appendFixed3(double v, StringBuilder out) {
        long milli = Math.round(v * 1000);
        if (milli < 0) {
            out.append('-');
            milli = -milli;
        }
        out.append(milli / 1000).append('.');
        long frac = milli % 1000;
        if (frac < 100) out.append('0');
        if (frac < 10) out.append('0');
        out.append(frac);
    }
}
