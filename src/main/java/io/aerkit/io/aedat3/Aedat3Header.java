package io.aerkit.io.aedat3;

import io.aerkit.io.FileWindow;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * The text header of an AEDAT 3.1 file: {@code #} lines from {@code #!AER-DAT3.1} to
 * {@code #!END-HEADER}. Only the first {@code #Source <id>: <description>} line is kept (re-logged
 * sources are {@code #-Source} lines).
 *
 * @param bytes  offset of the first packet
 * @param source the first source's description (e.g. DAVIS346B), or "" when absent
 */
record Aedat3Header(long bytes, String source) {
    static final String MAGIC = "#!AER-DAT3.1";
    private static final int MAX_LINE = 1 << 16;
    private static final int MAX_HEADER = 1 << 24;

    static Aedat3Header parse(Path path, FileWindow win) throws IOException {
        win.seek(0);
        String source = "";
        boolean first = true;
        while (true) {
            long at = win.position();
            if (at > MAX_HEADER) throw new RecordingFormatException(path, at, "corrupt header: no #!END-HEADER line in the first " + MAX_HEADER + " bytes");
            if (!win.require(1)) throw new RecordingFormatException(path, at, "corrupt header: the file ends before the #!END-HEADER line");
            ByteBuffer b = win.buffer();
            if (b.get(b.position()) != '#') {
                throw new RecordingFormatException(path, at, first ? "not AEDAT 3.1: the file does not start with " + MAGIC
                        : "corrupt header: a header line must start with '#' before #!END-HEADER");
            }
            String line = readLine(path, win, at);
            if (first) {
                if (line.startsWith("#!AER-DAT3.0")) throw new RecordingFormatException(path, 0, "AEDAT 3.0 is not supported (only 3.1)");
                if (!line.equals(MAGIC)) throw new RecordingFormatException(path, 0, "not AEDAT 3.1: the first line is '" + clip(line) + "', expected " + MAGIC);
                first = false;
            } else if (line.equals("#!END-HEADER")) {
                return new Aedat3Header(win.position(), source);
            } else if (line.startsWith("#Source ") && source.isEmpty()) {
                int colon = line.indexOf(':');
                if (colon > 0) source = line.substring(colon + 1).trim();
            }
        }
    }

    /** One line without its CR LF / LF; the window moves past it. */
    private static String readLine(Path path, FileWindow win, long at) throws IOException {
        int scanned = 0;
        while (true) {
            ByteBuffer b = win.buffer();
            int p = b.position();
            for (int i = p + scanned; i < b.limit(); i++) {
                if (b.get(i) == '\n') {
                    int end = i;
                    if (end > p && b.get(end - 1) == '\r') end--;
                    String s = new String(b.array(), b.arrayOffset() + p, end - p, StandardCharsets.ISO_8859_1);
                    b.position(i + 1);
                    return s;
                }
            }
            scanned = b.limit() - p;
            if (scanned >= MAX_LINE) throw new RecordingFormatException(path, at, "corrupt header: a line longer than " + MAX_LINE + " bytes");
            if (!win.require(scanned + 1)) throw new RecordingFormatException(path, at, "corrupt header: the file ends inside a header line");
        }
    }

    private static String clip(String s) { return s.length() > 40 ? s.substring(0, 40) + "..." : s; }
}
