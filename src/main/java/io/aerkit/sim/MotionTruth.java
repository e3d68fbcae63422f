package io.aerkit.sim;

/** A scene whose content (or its moving object) moves rigidly; see {@link RigidMotion}. */
public interface MotionTruth {
    /** The exact motion at {@code tUs} (any time, not only sample instants). */
    RigidMotion motionAt(double tUs);
}
