package io.aerkit.pipeline;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The ordered parameter descriptors of one filter or scene. Factory methods create, register and
 * return a parameter, so an owner declares them as fields:
 * <pre>{@code private final IntParam periodUs = params.intParam("periodUs", 1000, 0, 10_000_000, "µs", "...");}</pre>
 */
public final class Parameters {
    private final String owner;
    private final Map<String, Parameter> byName = new LinkedHashMap<>();

    public Parameters(String owner) { this.owner = owner; }

    public String owner() { return owner; }

    public <P extends Parameter> P add(P p) {
        if (byName.containsKey(p.name())) throw new IllegalArgumentException(owner + ": duplicate parameter " + p.name());
        p.setOwner(owner);
        byName.put(p.name(), p);
        return p;
    }

    public Parameter.IntParam intParam(String name, int def, int min, int max, String unit, String description) {
        return add(new Parameter.IntParam(name, def, min, max, unit, description));
    }

    public Parameter.LongParam longParam(String name, long def, long min, long max, String unit, String description) {
        return add(new Parameter.LongParam(name, def, min, max, unit, description));
    }

    public Parameter.DoubleParam doubleParam(String name, double def, double min, double max, String unit, String description) {
        return add(new Parameter.DoubleParam(name, def, min, max, unit, description));
    }

    public Parameter.BoolParam boolParam(String name, boolean def, String description) {
        return add(new Parameter.BoolParam(name, def, description));
    }

    public Parameter.ChoiceParam choiceParam(String name, String def, List<String> choices, String description) {
        return add(new Parameter.ChoiceParam(name, def, choices, description));
    }

    public Parameter.StringParam stringParam(String name, String def, String description) {
        return add(new Parameter.StringParam(name, def, description));
    }

    public List<Parameter> list() { return Collections.unmodifiableList(new ArrayList<>(byName.values())); }

    /** The parameter called {@code name}; the error lists the known names. */
    public Parameter get(String name) {
        Parameter p = byName.get(name);
        if (p == null) {
            throw new IllegalArgumentException(owner + " has no parameter '" + name + "' (known: "
                    + String.join(", ", byName.keySet()) + ")");
        }
        return p;
    }

    public void set(String name, String value) { get(name).setFromString(value); }

    /** Sets every parameter back to its default. */
    public void resetAll() { for (Parameter p : byName.values()) p.reset(); }

    /** name → current value, in declaration order. */
    public Map<String, String> values() {
        Map<String, String> m = new LinkedHashMap<>();
        for (Parameter p : byName.values()) m.put(p.name(), p.valueAsString());
        return m;
    }
}
