package io.aerkit.camera;

/** Small helpers for 3×3 rotations (row-major) and unit quaternions. */
public final class Rotations {
    private Rotations() { }

    /** Throws when {@code r} (row-major 3×3) is not a rotation: orthonormal within 1e-6 and determinant +1. */
    public static void checkRotation(double[] r) {
        for (double v : r) if (!Double.isFinite(v)) throw new IllegalArgumentException("rotation has a value that is not finite");
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                double dot = r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2];
                if (Math.abs(dot - (i == j ? 1 : 0)) > 1e-6) {
                    throw new IllegalArgumentException("not a rotation: rows " + (i + 1) + " and " + (j + 1) + " have dot product " + dot);
                }
            }
        }
        double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]);
        if (det < 0) throw new IllegalArgumentException("not a rotation: determinant " + det + " (a reflection)");
    }

    /** The rotation of the unit quaternion (w, x, y, z) (normalised first), row-major. */
    public static double[] fromQuaternion(double w, double x, double y, double z) {
        double n = Math.sqrt(w * w + x * x + y * y + z * z);
        if (!(n > 0)) throw new IllegalArgumentException("a zero quaternion");
        w /= n; x /= n; y /= n; z /= n;
        return new double[]{
                1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
    }
}
