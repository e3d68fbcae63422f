package io.aerkit.sim;

/**
 * A rigid motion of the image plane at one instant: a point m of the scene's model frame appears at
 * {@code p = R(angle)·m + (tx, ty)}. The model frame's origin is the rotation centre, so
 * {@code (tx, ty)} is the centre's current position in pixels and {@code (vx, vy)} its velocity.
 * Angles are in the image's own sense: x right, y down, so a positive angle turns +x towards +y
 * (clockwise as displayed).
 *
 * @param angleRad        rotation angle from the start (rad)
 * @param txPx            x of the model origin (rotation centre), px
 * @param tyPx            y of the model origin, px
 * @param omegaRadPerS    angular velocity (rad/s)
 * @param vxPxPerS        velocity of the model origin, px/s
 * @param vyPxPerS        velocity of the model origin, px/s
 */
public record RigidMotion(double angleRad, double txPx, double tyPx, double omegaRadPerS,
                          double vxPxPerS, double vyPxPerS) {
    public double angleDeg() { return Math.toDegrees(angleRad); }
    public double omegaDegPerS() { return Math.toDegrees(omegaRadPerS); }

    /** Image x of model point (mx, my). */
    public double applyX(double mx, double my) { return Math.cos(angleRad) * mx - Math.sin(angleRad) * my + txPx; }

    /** Image y of model point (mx, my). */
    public double applyY(double mx, double my) { return Math.sin(angleRad) * mx + Math.cos(angleRad) * my + tyPx; }
}
