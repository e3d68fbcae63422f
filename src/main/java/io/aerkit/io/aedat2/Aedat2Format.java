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
     * 6 or 8 when {@code head} looks like AEDAT 1.0 or 2.0, else 0. A '#' text start without a
     * version line is 1.0 unless a data-format line says int32 (the reader then checks the body).
     */
    static int versionGuess(Path path, byte[] head) {
        if (head.length == 0 || head[0] != '#') return 0;
        if (startsWith(head, "#!AER-DAT1.0")) return 6;
        if (startsWith(head, "#!AER-DAT2.0")) return 8;
        if (startsWith(head, "#!")) return 0;   // AEDAT 3.x/4.0 and other versioned formats
        String s = new String(head, 0, Math.min(head.length, 8192), StandardCharsets.ISO_8859_1);
        if (s.contains("Data format is int32 address")) return 8;
        if (s.contains("Data format is int16 address")) return 6;
        return bodyGuess(path, head);
    }

    /** Header end within the head, then the reader's record-size test on the records there. */
    private static int bodyGuess(Path path, byte[] head) {
        int p = 0;
        while (p < head.length && head[p] == '#') {
            while (p < head.length && head[p] != '\n') p++;
            p++;
        }
        if (p >= head.length) return 6;
        long body;
        try {
            body = Files.size(path) - p;
        } catch (IOException e) {
            body = head.length - p;
        }
        return RecordSizeGuess.guess(ByteBuffer.wrap(head, p, head.length - p).slice().order(ByteOrder.BIG_ENDIAN), body);
    }

    static int score(byte[] head) {
        if (startsWith(head, "#!AER-DAT")) return 100;
        String s = new String(head, 0, Math.min(head.length, 8192), StandardCharsets.ISO_8859_1);
        // an unversioned '#' file: fairly sure only when jAER's own wording is there
        return s.contains("raw AE data file") || s.contains("Data format is int") ? 70 : 10;
    }

    private static boolean startsWith(byte[] head, String magic) {
        if (head.length < magic.length()) return false;
        for (int i = 0; i < magic.length(); i++) if (head[i] != magic.charAt(i)) return false;
        return true;
    }
}
