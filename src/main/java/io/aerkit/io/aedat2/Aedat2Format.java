package io.aerkit.io.aedat2;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * AEDAT 2.0 (jAER): reads and writes. Conventions come from {@link Aedat2Options#from} (format options)
 * (defaults: jAER's, top-left origin).
 */
public class Aedat2Format implements FormatProvider {
    @Override public String name() { return "AEDAT2.0"; }
    @Override public List<String> extensions() { return List.of("aedat", "aedat2"); }
    @Override public boolean canWrite() { return true; }

    @Override
    public int probe(Path path, byte[] head) { return versionGuess(path, head) == 8 ? score(head) : 0; }

    @Override
    public java.util.List<String> optionKeys() { return java.util.List.of("aedat2.flipX", "aedat2.flipY", "aedat2.swapXY", "aedat2.onBit", "aedat2.chip"); }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new Aedat2Reader(path, options, Aedat2Options.from(options.formatOptions()));
    }

    @Override
    public RecordingWriter openWriter(Path path, WriteOptions options) throws IOException {
        return new Aedat2Writer(path, options, Aedat2Options.from(options.formatOptions()), null);
    }

    /**
     * 6 or 8 when {@code head} looks like AEDAT 1.0 or 2.0, else 0. A file claims to be jAER's by
     * its version line or, without one, by jAER's own header wording ("raw AE data file", "Data
     * format is int16/int32 address"). A '#' text start with neither is taken only when its header
     * lines are plain text and the records after them decode to non-decreasing timestamps: a note
     * file, a script or a ROS bag ({@code #ROSBAG}) that merely starts with '#' is no recording.
     */
    static int versionGuess(Path path, byte[] head) {
        if (head.length == 0 || head[0] != '#') return 0;
        if (startsWith(head, "#!AER-DAT1.0")) return 6;
        if (startsWith(head, "#!AER-DAT2.0")) return 8;
        if (startsWith(head, "#!")) return 0;   // AEDAT 3.x/4.0, scripts and other versioned formats
        if (startsWith(head, "#ROSBAG")) return 0;
        String s = headerLines(head);
        if (s.contains("Data format is int32 address")) return 8;
        if (s.contains("Data format is int16 address")) return 6;
        boolean jaerWording = s.contains("raw AE data file");
        return bodyGuess(path, head, jaerWording);
    }

    /** The leading lines that start with '#' (within the first 8 KiB): where jAER's wording must stand. */
    private static String headerLines(byte[] head) {
        int n = Math.min(head.length, 8192);
        int p = 0;
        while (p < n && head[p] == '#') {
            while (p < n && head[p] != '\n') p++;
            p++;
        }
        return new String(head, 0, Math.min(p, n), StandardCharsets.ISO_8859_1);
    }

    /** Records a file without jAER's wording must show in its first bytes before it is claimed. */
    static final int MIN_PLAUSIBLE_RECORDS = 16;

    /**
     * Header end within the head, then the reader's record-size test on the records there. Without
     * jAER's wording the header must be text lines and the first records must decode to times that
     * do not decrease (at most one decrease in 16, a wrap or a reset), else 0.
     */
    private static int bodyGuess(Path path, byte[] head, boolean jaerWording) {
        int p = 0;
        while (p < head.length && head[p] == '#') {
            int lineStart = p;
            while (p < head.length && head[p] != '\n') {
                int c = head[p] & 0xFF;
                if (!jaerWording && c < 0x20 && c != '\t' && c != '\r') return 0;   // a binary line: no jAER header
                p++;
            }
            if (p >= head.length && !jaerWording && p - lineStart > 4096) return 0;
            p++;
        }
        if (p >= head.length) return jaerWording ? 6 : 0;
        long body;
        try {
            body = Files.size(path) - p;
        } catch (IOException e) {
            body = head.length - p;
        }
        ByteBuffer b = ByteBuffer.wrap(head, p, head.length - p).slice().order(ByteOrder.BIG_ENDIAN);
        int size = RecordSizeGuess.guess(b, body);
        if (jaerWording) return size;
        int records = b.limit() / size;
        if (records < MIN_PLAUSIBLE_RECORDS) return 0;
        int n = Math.min(records, 4096);
        int decreases = RecordSizeGuess.decreases(b.limit(n * size), size);
        return decreases * 16 <= n ? size : 0;
    }

    static int score(byte[] head) {
        if (startsWith(head, "#!AER-DAT")) return 100;
        String s = headerLines(head);
        // an unversioned '#' file: fairly sure only when jAER's own wording is there
        return s.contains("raw AE data file") || s.contains("Data format is int") ? 70 : 10;
    }

    private static boolean startsWith(byte[] head, String magic) {
        if (head.length < magic.length()) return false;
        for (int i = 0; i < magic.length(); i++) if (head[i] != magic.charAt(i)) return false;
        return true;
    }
}
