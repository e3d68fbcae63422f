package io.aerkit.pipeline;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/**
 * A filter chain as plain text: the filters in order, each with its enabled flag and its
 * parameter values. Written by the viewer (export, settings) and read by {@code aerkit run
 * --chain-file} and {@code aerkit view --chain-file}.
 *
 * <pre>
 * # aerkit chain
 * [refractory]
 * enabled = true
 * periodUs = 1000
 *
 * [ba]
 * enabled = false
 * dtUs = 10000
 * </pre>
 *
 * A section header names a filter of the registry; the lines below it set {@code enabled} or a
 * parameter of that filter. Blank lines and lines starting with '#' are ignored. Parameters not
 * listed keep their defaults, so a file written by an older build still loads.
 *
 * <p>Lines before the first section are options of the whole chain, read by {@link #options}:
 * today {@code calib = VALUE}, the camera calibration as {@code --calib} takes it (inline, or a
 * file, relative to the chain file's folder), which {@code --calib} overrides.
 */
public final class ChainFile {
    private ChainFile() { }

    /** The options a chain file may set before its first section. */
    public static final List<String> OPTIONS = List.of("calib");

    /**
     * The options of the whole chain: the {@code name = value} lines before the first section.
     * An unknown name is an error with the line.
     */
    public static Map<String, String> options(String text, String source) {
        Map<String, String> out = new java.util.LinkedHashMap<>();
        List<String> lines = text.lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            if (line.isEmpty() || line.startsWith("#")) continue;
            if (line.startsWith("[")) break;
            int eq = line.indexOf('=');
            String key = eq > 0 ? line.substring(0, eq).strip() : line;
            if (eq <= 0 || !OPTIONS.contains(key)) {
                throw new IllegalArgumentException(source + ", line " + (i + 1) + ": before the first [filter] section only "
                        + OPTIONS + " may be set, got '" + line + "'");
            }
            out.put(key, unescape(line.substring(eq + 1).strip()));
        }
        return out;
    }

    /** The chain as chain-file text. */
    public static String format(FilterChain chain) {
        return format(chain, Map.of());
    }

    /** The chain as chain-file text, with options of the whole chain (e.g. {@code calib}) before the first section. */
    public static String format(FilterChain chain, Map<String, String> options) {
        StringBuilder sb = new StringBuilder("# aerkit chain\n");
        for (Map.Entry<String, String> e : options.entrySet()) {
            if (!OPTIONS.contains(e.getKey())) throw new IllegalArgumentException("not a chain option: " + e.getKey() + " (" + OPTIONS + ")");
            sb.append(e.getKey()).append(" = ").append(escape(e.getValue())).append('\n');
        }
        for (FilterChain.Stage s : chain.stages()) {
            sb.append('\n').append('[').append(s.filter().name()).append("]\n");
            sb.append("enabled = ").append(s.enabled()).append('\n');
            for (Map.Entry<String, String> e : s.filter().parameters().values().entrySet()) {
                sb.append(e.getKey()).append(" = ").append(escape(e.getValue())).append('\n');
            }
        }
        return sb.toString();
    }

    public static void write(FilterChain chain, Path file) throws IOException {
        Files.writeString(file, format(chain), StandardCharsets.UTF_8);
    }

    /** Reads a chain file into a new chain. */
    public static FilterChain read(Path file, FilterRegistry registry) throws IOException {
        return parse(Files.readString(file, StandardCharsets.UTF_8), file.toString(), registry);
    }

    /**
     * Parses chain-file text; {@code source} names the text in errors, which also give the line
     * number and the problem.
     */
    public static FilterChain parse(String text, String source, FilterRegistry registry) {
        FilterChain chain = new FilterChain();
        FilterChain.Stage current = null;
        List<String> lines = text.lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            String where = source + ", line " + (i + 1) + ": ";
            if (line.isEmpty() || line.startsWith("#")) continue;
            if (line.startsWith("[")) {
                if (!line.endsWith("]") || line.length() < 3) throw new IllegalArgumentException(where + "bad section header '" + line + "'");
                String name = line.substring(1, line.length() - 1).strip();
                try {
                    current = chain.add(registry.create(name));
                } catch (IllegalArgumentException e) {
                    throw new IllegalArgumentException(where + e.getMessage(), e);
                }
                continue;
            }
            int eq = line.indexOf('=');
            if (eq <= 0) throw new IllegalArgumentException(where + "expected 'name = value' or '[filter]', got '" + line + "'");
            String key = line.substring(0, eq).strip();
            if (current == null) {
                if (OPTIONS.contains(key)) continue; // an option of the whole chain: see options()
                throw new IllegalArgumentException(where + "a setting before the first [filter] section (only " + OPTIONS + " may stand there)");
            }
            String value = unescape(line.substring(eq + 1).strip());
            try {
                if (key.equals("enabled")) current.setEnabled(parseBool(value, key));
                else current.filter().parameters().set(key, value);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(where + e.getMessage(), e);
            }
        }
        return chain;
    }

    private static boolean parseBool(String v, String key) {
        if (v.equalsIgnoreCase("true")) return true;
        if (v.equalsIgnoreCase("false")) return false;
        throw new IllegalArgumentException(key + ": expected true or false, got '" + v + "'");
    }

    /** String parameters may hold anything; newlines and backslashes are escaped to keep one line per value. */
    private static String escape(String v) {
        return v.replace("\\", "\\\\").replace("\n", "\\n").replace("\r", "\\r");
    }

    private static String unescape(String v) {
        if (v.indexOf('\\') < 0) return v;
        StringBuilder sb = new StringBuilder(v.length());
        for (int i = 0; i < v.length(); i++) {
            char c = v.charAt(i);
            if (c == '\\' && i + 1 < v.length()) {
                char n = v.charAt(++i);
                sb.append(n == 'n' ? '\n' : n == 'r' ? '\r' : n);
            } else {
                sb.append(c);
            }
        }
        return sb.toString();
    }
}
