package io.aerkit.io.aedat2;

import io.aerkit.io.FileWindow;

import java.io.IOException;
import java.nio.ByteBuffer;

/**
 * Decides between 6-byte (AEDAT 1.0) and 8-byte (2.0) records when the header says neither: under
 * the right record size the timestamps of the first records rise; under the wrong one they jump
 * about. Ties go to 1.0, jAER's reading of a file without a version line.
 */
final class RecordSizeGuess {
    private static final int SAMPLE = 4096;

    private RecordSizeGuess() { }

    static int guess(FileWindow win, long firstRecord) throws IOException {
        long body = win.size() - firstRecord;
        if (body <= 0) return 6;
        int n = (int) Math.min(body, 8L * SAMPLE);
        return guess(win.readAt(firstRecord, n), body);
    }

    /** The same decision from the first bytes of the body and the body's length. */
    static int guess(ByteBuffer b, long body) {
        long s6 = decreases(b, 6) * 2L + (body % 6 != 0 ? SAMPLE : 0);
        long s8 = decreases(b, 8) * 2L + (body % 8 != 0 ? SAMPLE : 0);
        return s8 < s6 ? 8 : 6;
    }

    /** How often the timestamp of {@code rb}-byte records falls from one record to the next. */
    static int decreases(ByteBuffer b, int rb) {
        int d = 0;
        long last = Long.MIN_VALUE;
        for (int p = 0; p + rb <= b.limit(); p += rb) {
            long t = b.getInt(p + rb - 4) & 0xFFFFFFFFL;
            if (t < last) d++;
            last = t;
        }
        return d;
    }
}
