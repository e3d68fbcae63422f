package io.aerkit.pipeline;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.ServiceConfigurationError;
import java.util.ServiceLoader;
import java.util.TreeMap;
import java.util.function.Supplier;

/**
 * The filters found on the class path with {@link ServiceLoader}: every jar that lists classes in
 * {@code META-INF/services/io.aerkit.pipeline.EventFilter} adds filters to the CLI and viewer.
 */
public final class FilterRegistry {
    /** What the registry knows of one filter without keeping an instance. */
    public record Entry(String name, String description, Class<? extends EventFilter> type,
                        Supplier<? extends EventFilter> factory) {
        public EventFilter create() { return factory.get(); }
    }

    private final Map<String, Entry> entries = new TreeMap<>();
    private final List<String> problems = new ArrayList<>();

    /** Discovers filters with the context class loader. */
    public static FilterRegistry discover() {
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        return discover(cl != null ? cl : FilterRegistry.class.getClassLoader());
    }

    public static FilterRegistry discover(ClassLoader loader) {
        FilterRegistry r = new FilterRegistry();
        ServiceLoader<EventFilter> sl = ServiceLoader.load(EventFilter.class, loader);
        for (ServiceLoader.Provider<EventFilter> p : (Iterable<ServiceLoader.Provider<EventFilter>>) sl.stream()::iterator) {
            try {
                EventFilter probe = p.get();
                r.register(new Entry(probe.name(), probe.description(), p.type(), p::get));
            } catch (ServiceConfigurationError | RuntimeException e) {
                r.problems.add(p.type().getName() + ": " + e.getMessage());
            }
        }
        return r;
    }

    /** Registers a filter by hand (tests, embedding applications). */
    public void register(Entry e) {
        Entry old = entries.putIfAbsent(e.name(), e);
        if (old != null && old.type() != e.type()) {
            problems.add("two filters are named '" + e.name() + "': " + old.type().getName() + " and " + e.type().getName());
        }
    }

    public List<Entry> entries() { return new ArrayList<>(entries.values()); }

    public List<String> names() { return new ArrayList<>(entries.keySet()); }

    /** Plug-ins that could not be loaded, with the reason. */
    public List<String> problems() { return List.copyOf(problems); }

    /** A new instance of the filter called {@code name}; the error lists the known names. */
    public EventFilter create(String name) {
        Entry e = entries.get(name);
        if (e == null) {
            throw new IllegalArgumentException("no filter named '" + name + "' (known: " + String.join(", ", entries.keySet()) + ")");
        }
        return e.create();
    }

    /**
     * Builds a chain from "a,b,c" and applies settings "label.param=value" (label is the stage
     * label: the filter name, or name-2 for a repeated filter).
     */
    public FilterChain chain(String spec, List<String> settings) {
        FilterChain chain = new FilterChain();
        if (spec != null && !spec.isBlank()) {
            for (String n : spec.split(",")) {
                if (!n.isBlank()) chain.add(create(n.trim()));
            }
        }
        if (settings != null) for (String s : settings) applySetting(chain, s);
        return chain;
    }

    /** Applies one "label.param=value" setting to a chain. */
    public static void applySetting(FilterChain chain, String setting) {
        int eq = setting.indexOf('=');
        int dot = eq < 0 ? -1 : setting.lastIndexOf('.', eq);
        if (eq < 0 || dot <= 0) {
            throw new IllegalArgumentException("setting '" + setting + "' is not of the form filter.param=value");
        }
        String label = setting.substring(0, dot).trim();
        String param = setting.substring(dot + 1, eq).trim();
        String value = setting.substring(eq + 1).trim();
        for (FilterChain.Stage s : chain.stages()) {
            if (s.label().equals(label)) {
                s.filter().parameters().set(param, value);
                return;
            }
        }
        List<String> labels = new ArrayList<>();
        for (FilterChain.Stage s : chain.stages()) labels.add(s.label());
        throw new IllegalArgumentException("setting '" + setting + "': no filter '" + label + "' in the chain (" + String.join(",", labels) + ")");
    }
}
