package io.aerkit.io.text;

import java.io.BufferedOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Buffered ASCII output with number formatting that allocates nothing per value, for the text
 * writers (String.format per event would cost more than the rest of a conversion together).
 */
public final class TextOut implements Closeable {
    private final OutputStream out;
    private final byte[] digits = new byte[24];

    public TextOut(Path file) throws IOException {
        out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16);
    }

    public TextOut text(String s) throws IOException {
        out.write(s.getBytes(StandardCharsets.UTF_8));
        return this;
    }

    public TextOut ch(char c) throws IOException {
        out.write(c);
        return this;
    }

    public TextOut num(long v) throws IOException {
        if (v < 0) {
            out.write('-');
            if (v == Long.MIN_VALUE) return text("9223372036854775808");
            v = -v;
        }
        int i = digits.length;
        do {
            digits[--i] = (byte) ('0' + v % 10);
            v /= 10;
        } while (v != 0);
        out.write(digits, i, digits.length - i);
        return this;
    }

    /** µs as decimal seconds with exactly 6 fraction digits, so the value reads back exactly. */
    public TextOut seconds(long us) throws IOException {
        if (us < 0) {
            out.write('-');
            us = -us;
        }
        num(us / 1_000_000L);
        out.write('.');
        long frac = us % 1_000_000L;
        for (long d = 100_000L; d > 0; d /= 10) out.write((int) ('0' + frac / d % 10));
        return this;
    }

    /** The shortest decimal that reads back as the same double. */
    public TextOut dbl(double v) throws IOException { return text(Double.toString(v)); }

    public TextOut newline() throws IOException {
        out.write('\n');
        return this;
    }

    @Override
    public void close() throws IOException { out.close(); }
}
