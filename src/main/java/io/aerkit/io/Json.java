package io.aerkit.io;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.PrettyPrinter;
import com.fasterxml.jackson.core.util.Instantiatable;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.module.SimpleModule;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * JSON for aerkit's files (run summaries, --json output, ground truth), read and written by
 * Jackson. Values written are Map (in iteration order), Collection, arrays of long/int/double,
 * String, Number, Boolean or null; anything else is written as its {@code toString()}.
 * {@link #parse} gives objects as ordered maps, integers as Long (BigInteger beyond), other
 * numbers as Double.
 *
 * <p>Numbers keep the form aerkit has always written, so that scripts read the same values: a
 * Double or Float that is a whole number below 1e15 is written as an integer, others with six
 * significant digits, NaN and infinities as null. The layout ({@link Layout}) is an object member
 * per line and arrays on one line.
 */
public final class Json {
    private static final JsonFactory FACTORY = JsonFactory.builder().build();

    private static final ObjectMapper MAPPER = JsonMapper.builder(FACTORY)
            .enable(DeserializationFeature.USE_LONG_FOR_INTS)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .addModule(new SimpleModule("aerkit-numbers")
                    .addSerializer(Double.class, new DecimalSerializer<>())
                    .addSerializer(Float.class, new DecimalSerializer<>()))
            .build();

    private Json() { }

    /** Pretty: one object member per line, two spaces per level, arrays on one line. */
    public static String write(Object value) {
        try {
            return MAPPER.writer(new Layout(Integer.MAX_VALUE, 0)).writeValueAsString(plain(value));
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write JSON: " + e.getOriginalMessage(), e);
        }
    }

    /** Compact, one line. */
    public static String writeLine(Object value) {
        try {
            return MAPPER.writeValueAsString(plain(value));
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write JSON: " + e.getOriginalMessage(), e);
        }
    }

    /**
     * A streaming generator onto {@code out} (which it does not close) with the given layout: for
     * large files written piece by piece, such as ground truth.
     */
    public static JsonGenerator generator(Writer out, Layout layout) {
        try {
            JsonGenerator g = FACTORY.createGenerator(out);
            g.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
            g.setPrettyPrinter(layout);
            return g;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A number in aerkit's form (see the class comment), for {@link JsonGenerator#writeNumber(String)}; null when not finite. */
    public static String number(double d) {
        if (!Double.isFinite(d)) return null;
        if (d == Math.rint(d) && Math.abs(d) < 1e15) return Long.toString((long) d);
        return String.format(Locale.ROOT, "%.6g", d).replaceAll("(\\.\\d*?)0+(e|$)", "$1$2").replaceAll("\\.(e|$)", "$1");
    }

    /** Parses a JSON text; errors name the line and column. */
    public static Object parse(String text) { return parse(text, "JSON"); }

    /**
     * Parses a JSON text; a syntax error throws IllegalArgumentException with {@code source} (e.g.
     * the file name), the line and column Jackson reports, and its message.
     */
    public static Object parse(String text, String source) {
        try {
            return MAPPER.readValue(text, Object.class);
        } catch (JsonProcessingException e) {
            throw syntaxError(e, source);
        }
    }

    /** Reads and parses a UTF-8 JSON file; syntax errors as {@link #parse(String, String)}, named by the path. */
    public static Object read(Path file) throws IOException {
        return parse(Files.readString(file, StandardCharsets.UTF_8), file.toString());
    }

    private static IllegalArgumentException syntaxError(JsonProcessingException e, String source) {
        JsonLocation at = e.getLocation();
        String where = at == null ? "" : ": line " + at.getLineNr() + ", column " + at.getColumnNr();
        String what = e.getOriginalMessage() == null ? e.getClass().getSimpleName()
                : e.getOriginalMessage().replace('\n', ' ').replaceAll("\\[Source: [^;\\]]*; line: (\\d+), column: (\\d+)]", "line $1, column $2");
        return new IllegalArgumentException(source + where + ": " + what, e);
    }

    /** The value with arrays as lists, keys as strings and unknown types as their text: what Jackson writes as aerkit always has. */
    private static Object plain(Object v) {
        if (v == null || v instanceof String || v instanceof Number || v instanceof Boolean) return v;
        if (v instanceof Map<?, ?> m) {
            Map<String, Object> r = new LinkedHashMap<>();
            for (Map.Entry<?, ?> e : m.entrySet()) r.put(String.valueOf(e.getKey()), plain(e.getValue()));
            return r;
        }
        if (v instanceof Collection<?> c) {
            List<Object> r = new ArrayList<>(c.size());
            for (Object o : c) r.add(plain(o));
            return r;
        }
        if (v instanceof long[] a) return java.util.Arrays.stream(a).boxed().toList();
        if (v instanceof int[] a) return java.util.Arrays.stream(a).boxed().toList();
        if (v instanceof double[] a) return java.util.Arrays.stream(a).boxed().toList();
        return v.toString();
    }

    /** Writes a Double or Float as {@link #number}. */
    private static final class DecimalSerializer<T extends Number> extends JsonSerializer<T> {
        @Override
        public void serialize(T value, JsonGenerator g, SerializerProvider p) throws IOException {
            String s = number(value.doubleValue());
            if (s == null) g.writeNull();
            else g.writeNumber(s);
        }
    }

    /**
     * The layout of aerkit's JSON files: objects nested at most {@code objectLevels} deep put each
     * member on its own line, arrays at most {@code arrayLevels} deep each element; deeper
     * containers stay on one line ({@code "k": v, "k2": [1, 2]}). Levels count every enclosing
     * object and array, the outermost being 1; a line is indented two spaces per level.
     */
    public static final class Layout implements PrettyPrinter, Instantiatable<Layout> {
        private final int objectLevels;
        private final int arrayLevels;
        /** Bit k set when the open container at level k+1 breaks its lines. */
        private long breaks;
        private int level;

        public Layout(int objectLevels, int arrayLevels) {
            this.objectLevels = objectLevels;
            this.arrayLevels = arrayLevels;
        }

        @Override
        public Layout createInstance() { return new Layout(objectLevels, arrayLevels); }

        private void open(JsonGenerator g, char c, int maxLevel) throws IOException {
            g.writeRaw(c);
            level++;
            if (level <= 64) {
                long bit = 1L << (level - 1);
                breaks = level <= maxLevel ? breaks | bit : breaks & ~bit;
            }
        }

        private boolean breaking() { return level >= 1 && level <= 64 && (breaks & (1L << (level - 1))) != 0; }

        private void newline(JsonGenerator g, int indent) throws IOException {
            g.writeRaw('\n');
            for (int i = 0; i < indent; i++) g.writeRaw("  ");
        }

        private void close(JsonGenerator g, char c, int entries) throws IOException {
            if (entries > 0 && breaking()) newline(g, level - 1);
            g.writeRaw(c);
            level--;
        }

        private void first(JsonGenerator g) throws IOException {
            if (breaking()) newline(g, level);
        }

        private void separator(JsonGenerator g) throws IOException {
            g.writeRaw(',');
            if (breaking()) newline(g, level);
            else g.writeRaw(' ');
        }

        @Override public void writeRootValueSeparator(JsonGenerator g) throws IOException { g.writeRaw('\n'); }
        @Override public void writeStartObject(JsonGenerator g) throws IOException { open(g, '{', objectLevels); }
        @Override public void writeEndObject(JsonGenerator g, int entries) throws IOException { close(g, '}', entries); }
        @Override public void beforeObjectEntries(JsonGenerator g) throws IOException { first(g); }
        @Override public void writeObjectEntrySeparator(JsonGenerator g) throws IOException { separator(g); }
        @Override public void writeObjectFieldValueSeparator(JsonGenerator g) throws IOException { g.writeRaw(": "); }
        @Override public void writeStartArray(JsonGenerator g) throws IOException { open(g, '[', arrayLevels); }
        @Override public void writeEndArray(JsonGenerator g, int values) throws IOException { close(g, ']', values); }
        @Override public void beforeArrayValues(JsonGenerator g) throws IOException { first(g); }
        @Override public void writeArrayValueSeparator(JsonGenerator g) throws IOException { separator(g); }
    }
}
