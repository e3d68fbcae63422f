package io.aerkit.io.text;

import io.aerkit.io.RecordingFormatException;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Reads a text file line by line from a byte buffer and parses numbers in place, for the text
 * readers (CSV, Event Camera Dataset). Hand-written instead of BufferedReader + String.split +
 * Double.parseDouble because those allocate several objects per event line and are an order of
 * magnitude slower; timestamps are also parsed exactly (decimal seconds to integer µs) rather than
 * through a double. Lines may end in LF or CRLF; a last line without a newline counts.
 *
 * <p>Errors name the file and the line: {@link #error(String)}.
 */
public final class LineScanner implements Closeable {
    /** Lines longer than this are not event data; refusing them bounds memory on corrupt input. */
    static final int MAX_LINE = 1 << 16;

    private final Path path;
    private final FileChannel channel;
    private final byte[] buf;
    private final ByteBuffer wrap;
    private int fill;
    private int lineStart;
    private int lineEnd;
    private int next;
    private long line;
    private long fileOffsetOfBuf;
    private boolean eof;
    /** Parse cursor within the current line. */
    private int pos;
    /** Fields parsed on the current line (the first has no separator before it). */
    private int fields;
    /** The current line is the file's last and has no line end: the file may have been cut inside it. */
    private boolean unterminated;

    public LineScanner(Path path) throws IOException {
        this(path, 1 << 20);
    }

    public LineScanner(Path path, int bufferBytes) throws IOException {
        this.path = path;
        this.channel = FileChannel.open(path, StandardOpenOption.READ);
        this.buf = new byte[Math.max(bufferBytes, 2 * MAX_LINE)];
        this.wrap = ByteBuffer.wrap(buf);
    }

    public Path path() { return path; }

    /** 1-based number of the current line. */
    public long lineNumber() { return line; }

    /** File offset of the start of the next line (for seek indexes). */
    public long nextLineOffset() { return fileOffsetOfBuf + next; }

    /** Continues at a file offset with the given number of lines before it. */
    public void reposition(long offset, long linesBefore) {
        fileOffsetOfBuf = offset;
        fill = next = lineStart = lineEnd = pos = 0;
        line = linesBefore;
        eof = false;
    }

    /** Advances to the next line; false at the end of the file. */
    public boolean next() throws IOException {
        while (true) {
            for (int i = next; i < fill; i++) {
                if (buf[i] == '\n') {
                    setLine(next, i, i + 1);
                    unterminated = false;
                    return true;
                }
            }
            if (fill - next > MAX_LINE) throw error("a line longer than " + MAX_LINE + " bytes (not a text recording?)");
            if (eof) {
                if (next >= fill) return false;
                setLine(next, fill, fill);
                unterminated = true;
                return true;
            }
            refill();
        }
    }

    private void setLine(int start, int end, int after) {
        lineStart = start;
        lineEnd = end > start && buf[end - 1] == '\r' ? end - 1 : end;
        next = after;
        pos = start;
        fields = 0;
        line++;
    }

    private void refill() throws IOException {
        int keep = fill - next;
        System.arraycopy(buf, next, buf, 0, keep);
        fileOffsetOfBuf += next;
        lineStart -= next;
        lineEnd -= next;
        next = 0;
        fill = keep;
        wrap.clear().position(fill);
        int r = channel.read(wrap, fileOffsetOfBuf + fill);
        if (r < 0) eof = true;
        else fill += r;
    }

    /** The first non-blank byte of the current line, or -1 for a blank line. */
    public int firstChar() {
        for (int i = lineStart; i < lineEnd; i++) if (buf[i] != ' ' && buf[i] != '\t') return buf[i];
        return -1;
    }

    /** True when the current line is empty or blank. */
    public boolean isBlank() {
        for (int i = lineStart; i < lineEnd; i++) if (buf[i] != ' ' && buf[i] != '\t') return false;
        return true;
    }

    /** True when the current line starts with {@code c} (after leading blanks). */
    public boolean startsWith(char c) {
        int i = lineStart;
        while (i < lineEnd && (buf[i] == ' ' || buf[i] == '\t')) i++;
        return i < lineEnd && buf[i] == c;
    }

    /** The current line as a string (for headers and error messages). */
    public String text() { return new String(buf, lineStart, lineEnd - lineStart, StandardCharsets.UTF_8); }

    /** Skips blanks and one separator ({@code sep}, or none when sep is ' '). */
    private void skipSeparator(char sep) throws RecordingFormatException {
        while (pos < lineEnd && (buf[pos] == ' ' || buf[pos] == '\t')) pos++;
        if (sep != ' ' && fields++ > 0) {
            if (pos >= lineEnd || buf[pos] != sep) throw error("expected '" + sep + "' at column " + (pos - lineStart + 1));
            pos++;
            while (pos < lineEnd && (buf[pos] == ' ' || buf[pos] == '\t')) pos++;
        }
    }

    /** Parses the next field as a decimal integer, after separator {@code sep} (' ' for blanks). */
    public long nextLong(char sep, String what) throws RecordingFormatException {
        skipSeparator(sep);
        int start = pos;
        boolean neg = pos < lineEnd && buf[pos] == '-';
        if (neg) pos++;
        long v = 0;
        int digits = 0;
        while (pos < lineEnd && buf[pos] >= '0' && buf[pos] <= '9') {
            if (digits++ >= 18) throw error(what + " has too many digits");
            v = v * 10 + (buf[pos++] - '0');
        }
        if (digits == 0) throw expected(what, start);
        if (pos < lineEnd && buf[pos] != ' ' && buf[pos] != '\t' && buf[pos] != ',') throw expected(what, start);
        return neg ? -v : v;
    }

    /**
     * Parses decimal seconds ({@code 12.345678901}) exactly into µs, rounding digits below the
     * µs to the nearest (half up); exponent notation goes through BigDecimal.
     */
    public long nextSecondsAsMicros(char sep, String what) throws RecordingFormatException {
        skipSeparator(sep);
        int start = pos;
        boolean neg = pos < lineEnd && buf[pos] == '-';
        if (neg) pos++;
        long sec = 0;
        int digits = 0;
        while (pos < lineEnd && buf[pos] >= '0' && buf[pos] <= '9') {
            // more than 12 digits are beyond 10^12 s unless an exponent follows (decided below)
            if (digits++ < 12) sec = sec * 10 + (buf[pos] - '0');
            pos++;
        }
        long us = 0;
        int frac = 0;
        boolean roundUp = false;
        if (pos < lineEnd && buf[pos] == '.') {
            pos++;
            while (pos < lineEnd && buf[pos] >= '0' && buf[pos] <= '9') {
                int d = buf[pos++] - '0';
                if (frac < 6) us = us * 10 + d;
                else if (frac == 6) roundUp = d >= 5;
                frac++;
            }
        }
        if (digits == 0 && frac == 0) throw expected(what, start);
        for (int f = frac; f < 6; f++) us *= 10;
        if (pos < lineEnd && (buf[pos] == 'e' || buf[pos] == 'E')) return exponent(start, what);
        if (pos < lineEnd && buf[pos] != ' ' && buf[pos] != '\t' && buf[pos] != ',') throw expected(what, start);
        if (digits > 12) throw error(what + " is beyond 10^12 s");
        long v = sec * 1_000_000L + us + (roundUp ? 1 : 0);
        return neg ? -v : v;
    }

    private long exponent(int start, String what) throws RecordingFormatException {
        while (pos < lineEnd && buf[pos] != ' ' && buf[pos] != '\t' && buf[pos] != ',') pos++;
        String s = new String(buf, start, pos - start, StandardCharsets.US_ASCII);
        try {
            return new java.math.BigDecimal(s).movePointRight(6).setScale(0, java.math.RoundingMode.HALF_UP).longValueExact();
        } catch (ArithmeticException | NumberFormatException e) {
            throw error(what + " '" + s + "' is not a number of seconds");
        }
    }

    /** Parses the next field as a double (IMU, calibration and pose files: few lines). */
    public double nextDouble(char sep, String what) throws RecordingFormatException {
        skipSeparator(sep);
        int start = pos;
        while (pos < lineEnd && buf[pos] != ' ' && buf[pos] != '\t' && buf[pos] != ',') pos++;
        if (pos == start) throw expected(what, start);
        String s = new String(buf, start, pos - start, StandardCharsets.US_ASCII);
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            throw error("expected " + what + ", found '" + s + "'");
        }
    }

    /** True when only blanks are left on the line. */
    public boolean atEnd() {
        while (pos < lineEnd && (buf[pos] == ' ' || buf[pos] == '\t')) pos++;
        return pos >= lineEnd;
    }

    /** The rest of the line after blanks (a path in images.txt). */
    public String rest() {
        atEnd();
        return new String(buf, pos, lineEnd - pos, StandardCharsets.UTF_8).strip();
    }

    /** Fails unless the line is used up. */
    public void expectEnd(String layout) throws RecordingFormatException {
        if (!atEnd()) throw error("unexpected text after the fields '" + layout + "': '" + rest() + "'");
    }

    private RecordingFormatException expected(String what, int start) {
        int end = start;
        while (end < lineEnd && buf[end] != ' ' && buf[end] != '\t' && buf[end] != ',') end++;
        String found = end > start ? "'" + new String(buf, start, end - start, StandardCharsets.UTF_8) + "'" : "the end of the line";
        if (end == start && unterminated) {
            // fields missing on a last line without a line end: the file was cut inside this line
            return RecordingFormatException.truncatedAtLine(path, line, fileOffsetOfBuf + lineStart, "expected " + what + ", found " + found);
        }
        return error("expected " + what + ", found " + found);
    }

    /** An error at the current line of this file. */
    public RecordingFormatException error(String problem) {
        return RecordingFormatException.atLine(path, line, problem);
    }

    @Override
    public void close() throws IOException { channel.close(); }
}
