package io.aerkit.pipeline;

import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * One tunable parameter of a filter (or a scene): name, type, default, allowed range, unit and a
 * one-line description. The CLI ({@code --set filter.param=value}) and the viewer build their
 * controls from these descriptors, so an algorithm never knows about either.
 *
 * <p>Threading: values are volatile; any thread may set them, and a filter reads them once per
 * packet, so a change takes effect at the next packet. Invalid values are refused with an
 * {@link IllegalArgumentException} naming the parameter and the allowed range.
 */
public abstract class Parameter {
    /** The kinds of value a parameter holds. */
    public enum Type { INT, LONG, DOUBLE, BOOLEAN, CHOICE, STRING }

    private final String name;
    private final String unit;
    private final String description;
    private String owner = "";
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();

    protected Parameter(String name, String unit, String description) {
        if (name == null || !name.matches("[a-zA-Z][a-zA-Z0-9_]*")) {
            throw new IllegalArgumentException("bad parameter name '" + name + "'");
        }
        this.name = name;
        this.unit = unit == null ? "" : unit;
        this.description = description == null ? "" : description;
    }

    public final String name() { return name; }
    public final String unit() { return unit; }
    public final String description() { return description; }
    /** Name of the filter or scene that owns it, used in error messages. */
    public final String owner() { return owner; }
    final void setOwner(String owner) { this.owner = owner; }
    /** owner.name, as written on the command line. */
    public final String qualifiedName() { return owner.isEmpty() ? name : owner + "." + name; }

    public abstract Type type();
    /** The current value as text (parseable by {@link #setFromString}). */
    public abstract String valueAsString();
    public abstract String defaultAsString();
    /** Human-readable range, e.g. "0..1000000" or "ON|OFF|BOTH"; empty for free text. */
    public abstract String rangeAsString();
    /** Parses and sets a value; throws IllegalArgumentException naming the parameter and range. */
    public abstract void setFromString(String text);
    /** Sets the default value back. */
    public abstract void reset();

    private volatile boolean structural;

    /**
     * True when the parameter shapes the filter's state (a patch size, a buffer's capacity): a new
     * value takes effect at the next {@link EventFilter#reset} (or {@code initialize}), not at the
     * next packet. Other parameters take effect at the next packet.
     */
    public final boolean structural() { return structural; }

    /** Marks the parameter structural (see {@link #structural()}); returns it, for chaining at declaration. */
    @SuppressWarnings("unchecked")
    public final <P extends Parameter> P takesEffectAtReset() { structural = true; return (P) this; }

    /** Called after every change of value (from the thread that changed it). */
    public final void addChangeListener(Runnable r) { listeners.add(r); }

    protected final void fireChanged() {
        for (Runnable r : listeners) r.run();
    }

    protected final IllegalArgumentException invalid(String text) {
        String range = rangeAsString();
        return new IllegalArgumentException(qualifiedName() + ": invalid value '" + text + "'"
                + (range.isEmpty() ? "" : ", allowed " + range + (unit.isEmpty() ? "" : " " + unit)));
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%s = %s %s (default %s, range %s): %s", qualifiedName(), valueAsString(),
                unit, defaultAsString(), rangeAsString(), description);
    }

    // ---- concrete kinds ----

    /** An int in [min, max]. */
    public static final class IntParam extends Parameter {
        private final int def, min, max;
        private volatile int value;

        public IntParam(String name, int def, int min, int max, String unit, String description) {
            super(name, unit, description);
            if (min > max || def < min || def > max) throw new IllegalArgumentException(name + ": default outside range");
            this.def = def; this.min = min; this.max = max; this.value = def;
        }

        public int get() { return value; }
        public int min() { return min; }
        public int max() { return max; }
        public int defaultValue() { return def; }

        public void set(int v) {
            if (v < min || v > max) throw invalid(Integer.toString(v));
            value = v;
            fireChanged();
        }

        @Override public Type type() { return Type.INT; }
        @Override public String valueAsString() { return Integer.toString(value); }
        @Override public String defaultAsString() { return Integer.toString(def); }
        @Override public String rangeAsString() { return min + ".." + max; }
        @Override public void reset() { set(def); }

        @Override
        public void setFromString(String text) {
            int v;
            try { v = Integer.parseInt(text.trim()); } catch (NumberFormatException e) { throw invalid(text); }
            set(v);
        }
    }

    /** A long in [min, max] (times in µs, counts). */
    public static final class LongParam extends Parameter {
        private final long def, min, max;
        private volatile long value;

        public LongParam(String name, long def, long min, long max, String unit, String description) {
            super(name, unit, description);
            if (min > max || def < min || def > max) throw new IllegalArgumentException(name + ": default outside range");
            this.def = def; this.min = min; this.max = max; this.value = def;
        }

        public long get() { return value; }
        public long min() { return min; }
        public long max() { return max; }
        public long defaultValue() { return def; }

        public void set(long v) {
            if (v < min || v > max) throw invalid(Long.toString(v));
            value = v;
            fireChanged();
        }

        @Override public Type type() { return Type.LONG; }
        @Override public String valueAsString() { return Long.toString(value); }
        @Override public String defaultAsString() { return Long.toString(def); }
        @Override public String rangeAsString() { return min + ".." + max; }
        @Override public void reset() { set(def); }

        @Override
        public void setFromString(String text) {
            long v;
            try { v = Long.parseLong(text.trim()); } catch (NumberFormatException e) { throw invalid(text); }
            set(v);
        }
    }

    /** A finite double in [min, max]. */
    public static final class DoubleParam extends Parameter {
        private final double def, min, max;
        private volatile double value;

        public DoubleParam(String name, double def, double min, double max, String unit, String description) {
            super(name, unit, description);
            if (!(min <= max) || def < min || def > max) throw new IllegalArgumentException(name + ": default outside range");
            this.def = def; this.min = min; this.max = max; this.value = def;
        }

        public double get() { return value; }
        public double min() { return min; }
        public double max() { return max; }
        public double defaultValue() { return def; }

        public void set(double v) {
            if (!(v >= min && v <= max)) throw invalid(Double.toString(v));
            value = v;
            fireChanged();
        }

        @Override public Type type() { return Type.DOUBLE; }
        @Override public String valueAsString() { return fmt(value); }
        @Override public String defaultAsString() { return fmt(def); }
        @Override public String rangeAsString() { return fmt(min) + ".." + fmt(max); }
        @Override public void reset() { set(def); }

        private static String fmt(double d) {
            return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
        }

        @Override
        public void setFromString(String text) {
            double v;
            try { v = Double.parseDouble(text.trim()); } catch (NumberFormatException e) { throw invalid(text); }
            set(v);
        }
    }

    /** true or false. */
    public static final class BoolParam extends Parameter {
        private final boolean def;
        private volatile boolean value;

        public BoolParam(String name, boolean def, String description) {
            super(name, "", description);
            this.def = def; this.value = def;
        }

        public boolean get() { return value; }
        public void set(boolean v) { value = v; fireChanged(); }

        @Override public Type type() { return Type.BOOLEAN; }
        @Override public String valueAsString() { return Boolean.toString(value); }
        @Override public String defaultAsString() { return Boolean.toString(def); }
        @Override public String rangeAsString() { return "true|false"; }
        @Override public void reset() { set(def); }

        @Override
        public void setFromString(String text) {
            String s = text.trim().toLowerCase(Locale.ROOT);
            if (s.equals("true") || s.equals("1") || s.equals("yes")) set(true);
            else if (s.equals("false") || s.equals("0") || s.equals("no")) set(false);
            else throw invalid(text);
        }
    }

    /** One of a fixed list of names (case-insensitive on input). */
    public static final class ChoiceParam extends Parameter {
        private final List<String> choices;
        private final String def;
        private volatile String value;

        public ChoiceParam(String name, String def, List<String> choices, String description) {
            super(name, "", description);
            this.choices = List.copyOf(choices);
            if (!this.choices.contains(def)) throw new IllegalArgumentException(name + ": default not a choice");
            this.def = def; this.value = def;
        }

        public String get() { return value; }
        public List<String> choices() { return choices; }

        public void set(String v) {
            for (String c : choices) {
                if (c.equalsIgnoreCase(v.trim())) { value = c; fireChanged(); return; }
            }
            throw invalid(v);
        }

        @Override public Type type() { return Type.CHOICE; }
        @Override public String valueAsString() { return value; }
        @Override public String defaultAsString() { return def; }
        @Override public String rangeAsString() { return String.join("|", choices); }
        @Override public void reset() { set(def); }
        @Override public void setFromString(String text) { set(text); }
    }

    /** Free text. */
    public static final class StringParam extends Parameter {
        private final String def;
        private volatile String value;
        private volatile java.util.List<String> examples = java.util.List.of();

        public StringParam(String name, String def, String description) {
            super(name, "", description);
            this.def = def; this.value = def;
        }

        public String get() { return value; }
        public void set(String v) { value = v; fireChanged(); }

        @Override public Type type() { return Type.STRING; }
        @Override public String valueAsString() { return value; }
        @Override public String defaultAsString() { return def; }
        @Override public String rangeAsString() { return ""; }
        @Override public void reset() { set(def); }
        @Override public void setFromString(String text) { set(text); }

        /**
         * Declares other valid values (e.g. other dictionary names), so that tools that must pick a
         * different value (the conformance suite's parameter checks) can; returns this parameter.
         */
        public StringParam withExamples(String... values) { examples = java.util.List.of(values); return this; }

        /** The other valid values declared by {@link #withExamples}, possibly none. */
        public java.util.List<String> examples() { return examples; }
    }
}
