package io.aerkit.io.aedat2;

import io.aerkit.io.FileWindow;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * The {@code #} header of an AEDAT 1.0/2.0 file: lines that start with '#', ended by CR LF (jAER) or
 * LF alone (tonic). It ends at the first line that does not start with '#', or after jAER's
 * {@code #End Of ASCII Header} line. A '#' line holding a NUL byte is taken as the first record
 * (binary data whose first address byte happens to be 0x23), since no text header holds NULs.
 *
 * @param bytes         header length: offset of the first record
 * @param version       the {@code #!AER-DAT} version ("1.0", "2.0"), or null when absent
 * @param aeChip        the {@code # AEChip:} class name, or null
 * @param addressBits   16 or 32 when a "Data format is int16/int32 address" line says so, else 0
 * @param tsOffsetUs    aerkit's {@code # aerkit-TimestampOffsetUs:} (added to every timestamp), else 0
 * @param sensorWidth   aerkit's {@code # aerkit-SensorSize: WxH}, else 0
 * @param sensorHeight  see sensorWidth
 * @param camera        aerkit's {@code # aerkit-Camera:} (the source camera's name), else null
 * @param byAerkit      true when aerkit wrote the file (its {@code # aerkit-TimestampOffsetUs:} line is
 *                      there): only then are aerkit's trigger-type codes in special events decoded
 */
public record Aedat2Header(long bytes, String version, String aeChip, int addressBits, long tsOffsetUs,
                           int sensorWidth, int sensorHeight, String camera, boolean byAerkit) {
    /** Longest header line accepted; jAER's lines are short, so a longer one means a corrupt header. */
    static final int MAX_LINE = 1 << 20;
    public static final String OFFSET_KEY = "# aerkit-TimestampOffsetUs:";
    public static final String SIZE_KEY = "# aerkit-SensorSize:";
    public static final String CAMERA_KEY = "# aerkit-Camera:";

    /** Parses the header from the start of the file; the window is left at the first record. */
    static Aedat2Header parse(Path path, FileWindow win) throws IOException {
        win.seek(0);
        String version = null;
        String chip = null;
        int bits = 0;
        long offset = 0;
        int w = 0;
        int h = 0;
        String camera = null;
        boolean byAerkit = false;
        while (true) {
            long lineStart = win.position();
            if (!win.require(1)) break;
            ByteBuffer b = win.buffer();
            if (b.get(b.position()) != '#') break;
            int len = lineLength(path, win, lineStart);
            if (len < 0) break;
            int p = b.position();
            int textLen = len;
            while (textLen > 0 && (b.get(p + textLen - 1) == '\n' || b.get(p + textLen - 1) == '\r')) textLen--;
            String line = textLen <= 4096 ? new String(b.array(), b.arrayOffset() + p, textLen, StandardCharsets.ISO_8859_1) : "";
            b.position(p + len);
            if (line.startsWith("#!AER-DAT")) {
                if (version == null && lineStart == 0) version = line.substring(9).trim();
            } else if (line.startsWith("# AEChip:")) {
                chip = line.substring(9).trim();
            } else if (line.startsWith("# Data format is int16 address")) {
                bits = 16;
            } else if (line.startsWith("# Data format is int32 address")) {
                bits = 32;
            } else if (line.startsWith(OFFSET_KEY)) {
                offset = parseLong(path, lineStart, line.substring(OFFSET_KEY.length()).trim());
                byAerkit = true;
            } else if (line.startsWith(SIZE_KEY)) {
                String[] wh = line.substring(SIZE_KEY.length()).trim().split("x");
                if (wh.length != 2) throw new RecordingFormatException(path, lineStart, "corrupt header: expected '" + SIZE_KEY + " WxH', got '" + line + "'");
                long lw = parseLong(path, lineStart, wh[0].trim());
                long lh = parseLong(path, lineStart, wh[1].trim());
                if (lw <= 0 || lh <= 0 || lw > 32767 || lh > 32767) {
                    throw new RecordingFormatException(path, lineStart, "corrupt header: impossible sensor size " + lw + "x" + lh);
                }
                w = (int) lw;
                h = (int) lh;
            } else if (line.startsWith(CAMERA_KEY)) {
                camera = line.substring(CAMERA_KEY.length()).trim();
            } else if (line.startsWith("#End Of ASCII Header")) {
                break;
            }
        }
        return new Aedat2Header(win.position(), version, chip, bits, offset, w, h, camera, byAerkit);
    }

    /**
     * Length of the '#' line at the window's position including its line end, or −1 when the line
     * holds a NUL (then it is data, not header). A line of printable text running to the end of
     * the file means the file was cut inside its header: an error.
     */
    private static int lineLength(Path path, FileWindow win, long lineStart) throws IOException {
        int scanned = 0;
        boolean text = true;
        while (true) {
            ByteBuffer b = win.buffer();
            int p = b.position();
            int lim = b.limit();
            for (int i = p + scanned; i < lim; i++) {
                byte c = b.get(i);
                if (c == '\n') return i - p + 1;
                if (c == 0) return -1;
                if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F || c < 0) text = false;
            }
            scanned = lim - p;
            if (scanned >= MAX_LINE) {
                throw new RecordingFormatException(path, lineStart, "corrupt header: a '#' line longer than " + MAX_LINE
                        + " bytes without a line end");
            }
            if (!win.require(scanned + 1)) {
                // binary bytes to the end: a last record that starts with '#' (it is data)
                if (!text) return -1;
                throw RecordingFormatException.truncated(path, lineStart + scanned, "truncated: the file ends inside its '#' header (the line at byte "
                        + lineStart + " has no line end)");
            }
        }
    }

    private static long parseLong(Path path, long at, String s) throws RecordingFormatException {
        try {
            return Long.parseLong(s);
        } catch (NumberFormatException e) {
            throw new RecordingFormatException(path, at, "corrupt header: expected an integer, got '" + s + "'");
        }
    }
}
