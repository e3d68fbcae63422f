package io.aerkit.io.ecd;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The Event Camera Dataset layout: a folder holding events.txt (also recognised when given the
 * events.txt file itself); writes such a folder.
 */
public final class EcdFormat implements FormatProvider {
    @Override public String name() { return "ECD"; }

    @Override public boolean canWrite() { return true; }

    @Override
    public int probe(Path path, byte[] head) {
        if (Files.isDirectory(path)) return Files.isRegularFile(path.resolve("events.txt")) ? 100 : 0;
        Path name = path.getFileName();
        if (name == null || !name.toString().equals("events.txt")) return 0;
        return looksLikeEventLine(head) ? 90 : 0;
    }

    /** The first non-comment line is "number int int int" separated by blanks. */
    static boolean looksLikeEventLine(byte[] head) {
        String text = new String(head, 0, Math.min(head.length, 4096), StandardCharsets.US_ASCII);
        for (String line : text.split("\n")) {
            String l = line.strip();
            if (l.isEmpty() || l.startsWith("#")) continue;
            return l.matches("-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?\\s+[0-9]+\\s+[0-9]+\\s+-?[01]");
        }
        return false;
    }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        Path dir = Files.isDirectory(path) ? path : path.toAbsolutePath().getParent();
        return new EcdReader(dir, options);
    }

    @Override
    public RecordingWriter openWriter(Path path, WriteOptions options) throws IOException {
        return new EcdWriter(path, options);
    }
}
