package io.aerkit.pipeline;

/**
 * Something a filter found (a snapshot of line segments, a feature position, a decoded marker, a
 * set of labels ...), stamped with the recording's own time. Every result can draw itself, so the
 * viewer and renderers need no per-filter code.
 */
public interface Result {
    /** Event time this result describes (µs, as in the recording, never rebased). */
    long timeUs();

    /** Draws the result on an overlay; results with nothing to show draw nothing. */
    void draw(OverlayCanvas canvas);
}
