package io.aerkit.io.prophesee;

import io.aerkit.event.SensorGeometry;
import io.aerkit.io.RecordingFormatException;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * The {@code %} text header that Prophesee RAW (EVT 2.0 / 3.0) and DAT files start with.
 *
 * <p>A header line starts with {@code %}, holds only text and ends with a newline; the header ends
 * at the first line that does not look like that, or after a {@code % end} line. Checking that the
 * line is text (rather than only its first byte, as Metavision does) keeps binary data whose first
 * byte happens to be 0x25 out of the header.
 */
public final class PropheseeHeader {
    /** Headers are small; anything longer than this is not a header. */
    static final int MAX_HEADER_BYTES = 1 << 20;
    private static final int MAX_LINE_BYTES = 1 << 16;

    private final Map<String, String> fields = new LinkedHashMap<>();
    /** Byte offset of the line each key came from, for error messages. */
    private final Map<String, Integer> offsets = new LinkedHashMap<>();
    private final int length;
    private final int lines;
    /** Start of a '%' text line that the end of the parsed bytes cut before its newline, or -1. */
    private int cutLineAt = -1;

    private PropheseeHeader(int length, int lines) {
        this.length = length;
        this.lines = lines;
    }

    /** Header length in bytes (the offset of the first data byte). */
    public int length() { return length; }

    /** Number of header lines. */
    public int lines() { return lines; }

    /**
     * Start of a '%' line of text that runs to the end of the parsed bytes without a newline, or -1.
     * When those bytes are the whole file, the file ends inside its header (it was cut there).
     */
    public int cutLineAt() { return cutLineAt; }

    /** Keys in lower case ({@code evt}, {@code format}, {@code geometry}, {@code t0}, {@code width}, ...) to their values. */
    public Map<String, String> fields() { return fields; }

    public String get(String key) { return fields.get(key); }

    /** Parses the header at the start of {@code head}; a file without one gives an empty header of length 0. */
    public static PropheseeHeader parse(byte[] head, int n) {
        int pos = 0;
        int count = 0;
        Map<String, String> f = new LinkedHashMap<>();
        Map<String, Integer> at = new LinkedHashMap<>();
        int cut = -1;
        while (pos < n && head[pos] == '%') {
            int end = lineEnd(head, pos, n);
            if (end == CUT) cut = pos;
            if (end < 0) break;
            String line = new String(head, pos + 1, end - pos - 1, StandardCharsets.UTF_8).strip();
            int lineAt = pos;
            pos = end + 1;
            count++;
            if (line.equalsIgnoreCase("end")) break;
            int sp = line.indexOf(' ');
            String key = (sp < 0 ? line : line.substring(0, sp)).toLowerCase(Locale.ROOT);
            String value = sp < 0 ? "" : line.substring(sp + 1).strip();
            if (!key.isEmpty() && f.putIfAbsent(key, value) == null) at.put(key, lineAt);
        }
        PropheseeHeader h = new PropheseeHeader(pos, count);
        h.fields.putAll(f);
        h.offsets.putAll(at);
        h.cutLineAt = cut;
        return h;
    }

    /** {@link #lineEnd} of a line of text that the end of the bytes cuts before its newline. */
    private static final int CUT = -2;

    /**
     * Index of the newline ending a text line starting at {@code from}; -1 when it is not a text
     * line, {@link #CUT} when it is printable ASCII up to the end of the bytes. (Only ASCII: the
     * word that holds the type of every defined EVT 2.0 word, and of the EVT 3.0 TIME_HIGH words a
     * stream starts with, is a control or non-ASCII byte, so data cannot pass for a cut header line.)
     */
    private static int lineEnd(byte[] b, int from, int n) {
        int limit = Math.min(n, from + MAX_LINE_BYTES);
        boolean ascii = true;
        for (int i = from + 1; i < limit; i++) {
            int c = b[i] & 0xFF;
            if (c == '\n') return i;
            if (c < 0x20 && c != '\t' && c != '\r') return -1;
            if (c == 0x7F) return -1;
            if (c > 0x7F) ascii = false;
        }
        return limit == n && ascii ? CUT : -1;
    }

    /** "2.0", "3.0" from {@code % evt} or {@code % format EVTn}, else null. */
    public String evtVersion() {
        String evt = fields.get("evt");
        if (evt != null) {
            String v = evt.strip();
            // "% evt 3" for "% evt 3.0"
            return v.equals("2") || v.equals("3") ? v + ".0" : v;
        }
        String format = fields.get("format");
        if (format != null) {
            String name = format.split(";", 2)[0].strip().toUpperCase(Locale.ROOT);
            if (name.equals("EVT2") || name.equals("EVT21")) return name.equals("EVT2") ? "2.0" : "2.1";
            if (name.equals("EVT3")) return "3.0";
            // another EVT name: returned as it is, so that it is refused by name
            if (name.startsWith("EVT")) return name;
        }
        return null;
    }

    /** The camera plug-in or integrator named in the header, or "". */
    public String camera() {
        String plugin = fields.get("plugin_name");
        if (plugin != null) return plugin;
        String sensor = fields.get("sensor_generation");
        if (sensor != null) return "Prophesee Gen" + sensor;
        return "";
    }

    /** The t0 faery writes (µs; timestamps in the file are relative to it), or null. */
    public Long t0(Path file) throws RecordingFormatException {
        String v = fields.get("t0");
        if (v == null) return null;
        try {
            return Long.parseLong(v.strip());
        } catch (NumberFormatException e) {
            throw new RecordingFormatException(file, offsets.getOrDefault("t0", 0), "corrupt header: '% t0 " + v + "' is not an integer of microseconds");
        }
    }

    /**
     * The sensor size from {@code % geometry WxH}, {@code % format ...;width=W;height=H}, DAT's
     * {@code % Width}/{@code % Height}, or the camera generation; null when none says.
     */
    public SensorGeometry geometry(Path file) throws RecordingFormatException {
        String camera = camera();
        String g = fields.get("geometry");
        if (g != null) {
            String[] wh = g.toLowerCase(Locale.ROOT).split("x");
            if (wh.length != 2) throw corrupt(file, "geometry " + g, "expected WIDTHxHEIGHT");
            return make(file, "geometry " + g, parseDim(file, "geometry " + g, wh[0]), parseDim(file, "geometry " + g, wh[1]), camera);
        }
        String format = fields.get("format");
        if (format != null && format.contains("width=")) {
            int w = -1;
            int h = -1;
            for (String part : format.split(";")) {
                String p = part.strip();
                if (p.startsWith("width=")) w = parseDim(file, "format " + format, p.substring(6));
                if (p.startsWith("height=")) h = parseDim(file, "format " + format, p.substring(7));
            }
            if (w < 0 || h < 0) throw corrupt(file, "format " + format, "expected both width= and height=");
            return make(file, "format " + format, w, h, camera);
        }
        if (fields.containsKey("width") || fields.containsKey("height")) {
            String ws = fields.get("width");
            String hs = fields.get("height");
            if (ws == null || hs == null) throw corrupt(file, ws == null ? "Height " + hs : "Width " + ws, "expected both Width and Height lines");
            return make(file, "Width " + ws, parseDim(file, "Width " + ws, ws), parseDim(file, "Height " + hs, hs), camera);
        }
        return fromGeneration(camera);
    }

    /** Sensor sizes of the Prophesee generations, recognised from the plug-in name. */
    static SensorGeometry fromGeneration(String camera) {
        String c = camera.toLowerCase(Locale.ROOT);
        if (c.contains("gen3")) return new SensorGeometry(640, 480, camera);
        if (c.contains("gen4") || c.contains("imx636") || c.contains("imx646")) return new SensorGeometry(1280, 720, camera);
        if (c.contains("genx320")) return new SensorGeometry(320, 320, camera);
        return null;
    }

    private int parseDim(Path file, String line, String s) throws RecordingFormatException {
        try {
            return Integer.parseInt(s.strip());
        } catch (NumberFormatException e) {
            throw corrupt(file, line, "'" + s.strip() + "' is not an integer");
        }
    }

    private SensorGeometry make(Path file, String line, int w, int h, String camera) throws RecordingFormatException {
        if (w <= 0 || h <= 0 || w > 16384 || h > 16384) throw corrupt(file, line, "impossible sensor size " + w + "x" + h);
        return new SensorGeometry(w, h, camera);
    }

    /** An error at the header line of {@code line}'s key (its first word). */
    private RecordingFormatException corrupt(Path file, String line, String problem) {
        int sp = line.indexOf(' ');
        String key = (sp < 0 ? line : line.substring(0, sp)).toLowerCase(Locale.ROOT);
        return new RecordingFormatException(file, offsets.getOrDefault(key, 0), "corrupt header line '% " + line + "': " + problem);
    }
}
