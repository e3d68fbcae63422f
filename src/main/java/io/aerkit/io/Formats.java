package io.aerkit.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.ServiceLoader;

/** Finds the format of a file from its content and opens readers and writers. */
public final class Formats {
    private static final int HEAD_BYTES = 1 << 16;
    private static volatile List<FormatProvider> providers;

    private Formats() { }

    /** All providers on the class path. */
    public static List<FormatProvider> providers() {
        List<FormatProvider> p = providers;
        if (p == null) {
            List<FormatProvider> l = new ArrayList<>();
            for (FormatProvider f : ServiceLoader.load(FormatProvider.class, Formats.class.getClassLoader())) l.add(f);
            providers = p = List.copyOf(l);
        }
        return p;
    }

    /** The provider called {@code name} (case-insensitive). */
    public static FormatProvider byName(String name) {
        for (FormatProvider f : providers()) if (f.name().equalsIgnoreCase(name)) return f;
        List<String> names = new ArrayList<>();
        for (FormatProvider f : providers()) names.add(f.name());
        throw new IllegalArgumentException("unknown format '" + name + "' (known: " + String.join(", ", names) + ")");
    }

    /** The writable provider for an output path's extension. */
    public static FormatProvider forOutput(Path out) {
        String fn = out.getFileName().toString().toLowerCase(Locale.ROOT);
        for (FormatProvider f : providers()) {
            if (!f.canWrite()) continue;
            for (String ext : f.extensions()) if (fn.endsWith("." + ext)) return f;
        }
        throw new IllegalArgumentException(out + ": cannot tell the output format from the extension; give --format");
    }

    /** Detects the format of {@code path} from its first bytes. */
    public static FormatProvider detect(Path path) throws IOException {
        if (!Files.exists(path)) throw new NoSuchFileException(path.toString(), null, "no such file");
        byte[] head = Files.isDirectory(path) ? new byte[0] : readHead(path);
        FormatProvider best = null;
        int bestScore = 0;
        for (FormatProvider f : providers()) {
            if (!f.canRead()) continue;
            int s = f.probe(path, head);
            if (s > bestScore) { bestScore = s; best = f; }
        }
        if (best == null) {
            if (head.length == 0 && !Files.isDirectory(path)) throw new RecordingFormatException(path, 0, "empty file (0 bytes): no header and no events");
            String aedat = aedatVersion(head);
            if (aedat != null) {
                int end = 9 + aedat.length();
                if (end >= head.length) {
                    throw RecordingFormatException.truncated(path, head.length, "truncated: the file ends inside its first line '#!AER-DAT" + aedat + "'");
                }
                if (aedat.isEmpty()) throw new RecordingFormatException(path, 9, "corrupt header: '#!AER-DAT' without a version");
                throw new RecordingFormatException(path, 9, "AEDAT version '" + aedat + "' is not one aerkit reads (it reads 1.0, 2.0, 3.1 and 4.0)");
            }
            throw new RecordingFormatException(path, 0, "not a recording format aerkit knows (no reader recognises its first bytes)");
        }
        return best;
    }

    public static RecordingReader open(Path path) throws IOException { return open(path, ReadOptions.DEFAULT); }

    public static RecordingReader open(Path path, ReadOptions options) throws IOException {
        return detect(path).openReader(path, options);
    }

    /** The version after a leading "#!AER-DAT" (up to the line end, at most 16 characters), or null. */
    private static String aedatVersion(byte[] head) {
        byte[] magic = "#!AER-DAT".getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        if (head.length < magic.length) return null;
        for (int i = 0; i < magic.length; i++) if (head[i] != magic[i]) return null;
        int end = magic.length;
        while (end < head.length && end < magic.length + 16 && head[end] >= 0x20 && head[end] < 0x7F) end++;
        return new String(head, magic.length, end - magic.length, java.nio.charset.StandardCharsets.US_ASCII);
    }

    private static byte[] readHead(Path path) throws IOException {
        try (InputStream in = Files.newInputStream(path)) {
            return in.readNBytes(HEAD_BYTES);
        }
    }
}
