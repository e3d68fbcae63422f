package io.aerkit.sim;

import java.util.List;

/**
 * A scene made of straight edges whose exact position is known at any time: the truth for line
 * detectors. Each edge keeps its {@link TrueSegment#id()} over time, so a detector's segment can
 * be matched to the same physical edge at every instant.
 */
public interface EdgeTruth {
    /**
     * The true edges at {@code tUs}, as full geometric segments (possibly partly or wholly outside
     * the sensor: use {@link TrueSegment#clippedTo} for the visible part). A new list each call.
     */
    List<TrueSegment> edgesAt(double tUs);
}
