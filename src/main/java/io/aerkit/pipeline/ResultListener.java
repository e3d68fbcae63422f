package io.aerkit.pipeline;

/**
 * Receives results of one kind. Called on the thread that runs the filter, in time order; a
 * listener that hands results to another thread (the viewer's) must copy or queue them.
 */
@FunctionalInterface
public interface ResultListener<R extends Result> {
    void onResult(R result);
}
