package io.aerkit.pipeline;

import io.aerkit.event.SensorGeometry;

import java.util.List;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * The conformance checks of a filter's state ({@link EventFilter#saveState}/{@link
 * EventFilter#restoreState}) and of parameter changes while it runs; the rest of the contract is in
 * {@link FilterConformance}.
 */
public final class StateConformance {
    private StateConformance() { }

    /** Packet sizes of these checks. */
    private static final int[] SIZES = {700, 13};

    /** The cut points of the state check: after the first event, a third and two thirds in. */
    static int[] cutPoints(int n) {
        return java.util.stream.IntStream.of(Math.min(1, n), n / 3, 2 * n / 3 + 1).map(c -> Math.min(c, n)).distinct().sorted().toArray();
    }

    /**
     * Save, restore into a fresh instance (same sensor, same parameter values), continue: at each cut
     * point the passed events and results, before and after the cut together, equal those of the
     * uninterrupted run (fed in the same pieces). At the middle cut also: saving changes nothing (the
     * saved instance continues as the uninterrupted run), the state restores into that used instance
     * after it finished, and restoring into an instance for another sensor is refused with an
     * {@link IllegalStateException}. Every restore must read every byte ({@link StateReader#end}).
     */
    public static void stateSaveRestore(Supplier<? extends EventFilter> factory, ConformanceStream s) {
        int n = s.size();
        int[] cuts = cutPoints(n);
        SensorGeometry g = s.geometry();
        String name = factory.get().name();
        FilterRunner ref = feedPieces(new FilterRunner(FilterRunner.fresh(factory, null, g)), s, cuts, 0, cuts.length + 1).finish();
        FilterConformance.Run expected = ref.toRun();
        for (int k = 0; k < cuts.length; k++) {
            String where = name + " on " + s.name() + ", cut point " + (k + 1) + " of " + cuts.length + " (after event " + cuts[k]
                    + " of " + n + (cuts[k] > 0 ? ", t=" + s.events().t(cuts[k] - 1) + " µs" : "") + ")";
            EventFilter a = FilterRunner.fresh(factory, null, g);
            FilterRunner r = feedPieces(new FilterRunner(a), s, cuts, 0, k + 1);
            byte[] state = save(a, where);
            EventFilter b = FilterRunner.fresh(factory, a, g);
            restore(b, state, where + ", into a fresh instance");
            feedPieces(r.attach(b), s, cuts, k + 1, cuts.length + 1).finish();
            FilterConformance.assertSame(expected, r.toRun(), where + ": save, restore into a fresh instance and continue"
                    + " differs from the uninterrupted run");
            if (k != cuts.length / 2) continue;

            FilterRunner self = feedPieces(new FilterRunner(FilterRunner.fresh(factory, null, g)), s, cuts, 0, k + 1);
            EventFilter c = self.filter();
            byte[] again = save(c, where);
            if (!java.util.Arrays.equals(state, again)) fail(where + ": two instances fed the same events saved different states");
            feedPieces(self, s, cuts, k + 1, cuts.length + 1).finish();
            FilterConformance.assertSame(expected, self.toRun(), where + ": saving the state changed what the filter does next");

            FilterRunner used = feedPieces(new FilterRunner(FilterRunner.fresh(factory, null, g)), s, cuts, 0, k + 1);
            restore(c, state, where + ", into the instance that saved it, after it finished the stream");
            feedPieces(used.attach(c), s, cuts, k + 1, cuts.length + 1).finish();
            FilterConformance.assertSame(expected, used.toRun(), where + ": restoring into a used instance and continuing"
                    + " differs from the uninterrupted run");

            SensorGeometry other = g.width() == 128 && g.height() == 128 ? SensorGeometry.DAVIS240 : SensorGeometry.DVS128;
            EventFilter d = FilterRunner.fresh(factory, a, other);
            assertThrows(IllegalStateException.class, () -> d.restoreState(new StateReader(state, name)),
                    where + ": a state saved for a " + g.width() + "x" + g.height() + " sensor must not restore into an instance"
                            + " initialised for " + other.width() + "x" + other.height());
        }
    }

    /**
     * Feeds pieces {@code [from, to)} of the stream, piece k being the events from cut k-1 (0 for the
     * first) to cut k (the stream's end for the last, k = cuts.length).
     */
    private static FilterRunner feedPieces(FilterRunner r, ConformanceStream s, int[] cuts, int from, int to) {
        for (int k = from; k < to; k++) {
            int a = k == 0 ? 0 : cuts[k - 1];
            int b = k == cuts.length ? s.size() : cuts[k];
            r.feed(s, a, b, SIZES);
        }
        return r;
    }

    static byte[] save(EventFilter f, String where) {
        StateWriter w = new StateWriter();
        try {
            f.saveState(w);
        } catch (RuntimeException e) {
            fail(where + ": saveState threw " + e, e);
        }
        return w.toByteArray();
    }

    static void restore(EventFilter f, byte[] state, String where) {
        StateReader r = new StateReader(state, f.name());
        try {
            f.restoreState(r);
        } catch (RuntimeException e) {
            fail(where + ": restoreState threw " + e, e);
        }
        try {
            r.end();
        } catch (IllegalStateException e) {
            fail(where + ": restoreState did not read all that saveState wrote: " + e.getMessage());
        }
    }

    /** The parameters of a filter, by name. */
    public static List<Parameter> parameters(Supplier<? extends EventFilter> factory) {
        return factory.get().parameters().list();
    }

    /**
     * Other valid values of {@code p}, the likeliest to show first: the boolean toggled, the other
     * choices, or numbers inside the range (half the current value, double, the bounds, the middle,
     * a neighbour; 32 first for a zero that usually means "off" or "to the edge").
     */
    static List<String> otherValues(Parameter p) {
        String cur = p.valueAsString();
        java.util.LinkedHashSet<String> out = new java.util.LinkedHashSet<>();
        switch (p.type()) {
            case BOOLEAN -> out.add(Boolean.toString(!Boolean.parseBoolean(cur)));
            case CHOICE -> {
                List<String> c = ((Parameter.ChoiceParam) p).choices();
                for (int k = 1; k < c.size(); k++) out.add(c.get((c.indexOf(cur) + k) % c.size()));
            }
            case INT -> {
                Parameter.IntParam q = (Parameter.IntParam) p;
                for (long v : candidates(q.get(), q.min(), q.max())) out.add(Long.toString(v));
            }
            case LONG -> {
                Parameter.LongParam q = (Parameter.LongParam) p;
                for (long v : candidates(q.get(), q.min(), q.max())) out.add(Long.toString(v));
            }
            case DOUBLE -> {
                Parameter.DoubleParam q = (Parameter.DoubleParam) p;
                double d = q.get();
                for (double v : new double[]{d == 0 ? 32 : d / 2, d * 2, q.min(), q.max(), (q.min() + q.max()) / 2}) {
                    if (v >= q.min() && v <= q.max() && v != d) out.add(Double.toString(v));
                }
            }
            default -> {
                for (String v : ((Parameter.StringParam) p).examples()) if (!v.equals(cur)) out.add(v);
                if (out.isEmpty()) org.junit.jupiter.api.Assumptions.abort(p.qualifiedName()
                        + " is free text without examples: the suite cannot choose another valid value");
            }
        }
        if (out.isEmpty()) throw new IllegalArgumentException(p.qualifiedName() + ": its range holds one value only");
        return new java.util.ArrayList<>(out);
    }

    private static long[] candidates(long d, long min, long max) {
        long[] c = d == 0 ? new long[]{32, 1, max} : new long[]{d / 2, d * 2, min, max, min + (max - min) / 2, d + 1, d - 1};
        return java.util.Arrays.stream(c).filter(v -> v >= min && v <= max && v != d).toArray();
    }

    private static final java.util.Map<String, String> CHOSEN = new java.util.concurrent.ConcurrentHashMap<>();
    private static final java.util.Map<String, FilterConformance.Run> DEFAULT_RUNS = new java.util.concurrent.ConcurrentHashMap<>();

    /**
     * The value the parameter checks change {@code param} to: the first of {@link #otherValues} (at
     * most four tried) with which the whole stream gives other events or results than the defaults,
     * so that the checks compare a change that shows; the first value when none does (noted on
     * standard output: the checks then still catch errors and lingering state, not a missed effect).
     */
    static String chosenValue(Supplier<? extends EventFilter> factory, ConformanceStream s, String param) {
        EventFilter probe = factory.get();
        return CHOSEN.computeIfAbsent(probe.name() + "|" + s.name() + "|" + param, key -> {
            List<String> values = otherValues(probe.parameters().get(param));
            FilterConformance.Run base = DEFAULT_RUNS.computeIfAbsent(probe.name() + "|" + s.name(),
                    k -> new FilterRunner(FilterRunner.fresh(factory, null, s.geometry())).all(s, SIZES).toRun());
            for (String v : values.subList(0, Math.min(4, values.size()))) {
                EventFilter f = factory.get();
                f.parameters().set(param, v);
                ConformanceStream.initialize(f, s.geometry());
                FilterConformance.Run r = new FilterRunner(f).all(s, SIZES).toRun();
                if (!r.passed().contentEquals(base.passed()) || !r.results().equals(base.results())) return v;
            }
            System.out.println("conformance note: " + probe.name() + "." + param + ": none of " + values.subList(0, Math.min(4, values.size()))
                    + " changes what the filter does on " + s.name() + "; its parameter checks test only for errors and lingering state");
            return values.get(0);
        });
    }

    /**
     * {@code param} changed to another valid value between two packets (mid-stream) raises no error,
     * now or while the run continues; then {@link EventFilter#reset} gives exactly the behaviour
     * (events passed, results) of a fresh instance constructed with the new values. Structural
     * parameters ({@link Parameter#structural()}) are held to this too: this is where they take effect.
     */
    public static void parameterChangedThenReset(Supplier<? extends EventFilter> factory, ConformanceStream s, String param) {
        SensorGeometry g = s.geometry();
        EventFilter a = FilterRunner.fresh(factory, null, g);
        Parameter p = a.parameters().get(param);
        String from = p.valueAsString();
        String to = chosenValue(factory, s, param);
        String what = p.qualifiedName() + " changed from " + from + " to " + to + " between packets (at event " + s.size() / 2
                + " of " + s.name() + ")";
        FilterRunner r = new FilterRunner(a).feed(s, 0, s.size() / 2, SIZES);
        try {
            p.setFromString(to);
            r.feed(s, s.size() / 2, s.size(), SIZES).finish();
        } catch (RuntimeException e) {
            fail(what + ": threw " + e, e);
        }
        a.reset();
        FilterConformance.Run afterReset = new FilterRunner(a).all(s, SIZES).toRun();
        FilterConformance.Run fresh = new FilterRunner(FilterRunner.fresh(factory, a, g)).all(s, SIZES).toRun();
        FilterConformance.assertSame(fresh, afterReset, what + ", then reset: differs from a fresh instance constructed with "
                + to + (p.structural() ? " (a structural parameter takes effect at reset)" : ""));
    }

    /**
     * A non-structural {@code param} changed between packets takes effect at the next packet and
     * nothing of the old value lingers: the run from that packet on equals that of a fresh instance
     * constructed with the new value into which the state at the change was restored (so this check
     * relies on {@link EventFilter#saveState}).
     */
    public static void parameterTakesEffectAtNextPacket(Supplier<? extends EventFilter> factory, ConformanceStream s, String param) {
        SensorGeometry g = s.geometry();
        int cut = s.size() / 2;
        EventFilter a = FilterRunner.fresh(factory, null, g);
        Parameter p = a.parameters().get(param);
        String to = chosenValue(factory, s, param);
        String what = p.qualifiedName() + " changed from " + p.valueAsString() + " to " + to + " between packets (at event " + cut
                + " of " + s.name() + ")";
        FilterRunner changed = new FilterRunner(a).feed(s, 0, cut, SIZES);
        byte[] state = save(a, what);
        p.setFromString(to);
        changed.feed(s, cut, s.size(), SIZES).finish();
        EventFilter b = FilterRunner.fresh(factory, a, g);
        restore(b, state, what + ": restoring the state at the change into a fresh instance with the new value");
        FilterRunner reference = new FilterRunner(FilterRunner.fresh(factory, null, g)).feed(s, 0, cut, SIZES);
        reference.attach(b).feed(s, cut, s.size(), SIZES).finish();
        FilterConformance.assertSame(reference.toRun(), changed.toRun(), what + ": from the next packet on, the filter differs from"
                + " one constructed with " + to + " and given the same state (the value did not take effect, or the old one lingers)");
    }
}
