package io.aerkit.pipeline;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * A filter's typed result publishers. The filter declares the kinds it emits; anyone may
 * subscribe to one kind or to all. Publishing with no subscriber costs a list check.
 */
public final class Results {
    private final Map<ResultKind<?>, List<ResultListener<?>>> byKind = new LinkedHashMap<>();
    private final List<ResultListener<Result>> all = new CopyOnWriteArrayList<>();

    /** Declares a kind this filter emits (in declaration order). */
    public <R extends Result> ResultKind<R> declare(ResultKind<R> kind) {
        byKind.putIfAbsent(kind, new CopyOnWriteArrayList<>());
        return kind;
    }

    /** The kinds declared, in order. */
    public List<ResultKind<?>> kinds() { return new ArrayList<>(byKind.keySet()); }

    public <R extends Result> void subscribe(ResultKind<R> kind, ResultListener<? super R> listener) {
        List<ResultListener<?>> l = byKind.get(kind);
        if (l == null) throw new IllegalArgumentException("this filter does not emit " + kind.name());
        l.add(listener);
    }

    /** Subscribes to every kind. */
    public void subscribeAll(ResultListener<Result> listener) { all.add(listener); }

    public void unsubscribeAll() {
        all.clear();
        for (List<ResultListener<?>> l : byKind.values()) l.clear();
    }

    /** True when someone listens to {@code kind} (lets a filter skip building results). */
    public boolean hasListeners(ResultKind<?> kind) {
        List<ResultListener<?>> l = byKind.get(kind);
        return !all.isEmpty() || (l != null && !l.isEmpty());
    }

    @SuppressWarnings({"unchecked", "rawtypes"})
    public <R extends Result> void publish(ResultKind<R> kind, R result) {
        List<ResultListener<?>> l = byKind.get(kind);
        if (l == null) throw new IllegalStateException("result kind " + kind.name() + " was not declared");
        for (ResultListener listener : l) listener.onResult(result);
        for (ResultListener<Result> listener : all) listener.onResult(result);
    }
}
