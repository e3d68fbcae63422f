package io.aerkit.marker;

/**
 * The black-border check OpenCV's ArucoDetector runs before any dictionary look-up: the cells of
 * the border ring ({@code borderBits} wide around the {@code markerSize²} data cells) must be
 * black, with at most {@code floor(markerSize² · maxErroneousRate)} white ones (OpenCV's
 * {@code maxErroneousBitsInBorderRate}, default 0.35; note that OpenCV measures the tolerance
 * against the data cells, not the border cells, and so does this).
 *
 * <p>Cells are given row-major from the top-left, {@code (markerSize + 2·borderBits)²} of them,
 * {@code true} = white, as {@link MarkerDictionary#cellsWithBorder} returns them.
 */
public final class MarkerBorder {
    /** OpenCV's default {@code maxErroneousBitsInBorderRate}. */
    public static final double DEFAULT_MAX_ERRONEOUS_RATE = 0.35;

    private MarkerBorder() { }

    /** Number of white cells in the border ring (OpenCV's {@code _getBorderErrors}). */
    public static int errors(boolean[] cells, int markerSize, int borderBits) {
        int side = checkShape(cells, markerSize, borderBits);
        int errors = 0;
        for (int y = 0; y < side; y++) {
            for (int k = 0; k < borderBits; k++) {
                if (cells[y * side + k]) errors++;
                if (cells[y * side + side - 1 - k]) errors++;
            }
        }
        for (int x = borderBits; x < side - borderBits; x++) {
            for (int k = 0; k < borderBits; k++) {
                if (cells[k * side + x]) errors++;
                if (cells[(side - 1 - k) * side + x]) errors++;
            }
        }
        return errors;
    }

    /** The number of white border cells tolerated: {@code floor(markerSize² · maxErroneousRate)}. */
    public static int maxErrors(int markerSize, double maxErroneousRate) {
        if (!(maxErroneousRate >= 0 && maxErroneousRate <= 1)) {
            throw new IllegalArgumentException("border error rate " + maxErroneousRate + " outside 0..1");
        }
        return (int) (markerSize * markerSize * maxErroneousRate);
    }

    /** True when the border passes OpenCV's check: {@code errors ≤ maxErrors(markerSize, rate)}. */
    public static boolean isBlack(boolean[] cells, int markerSize, int borderBits, double maxErroneousRate) {
        return errors(cells, markerSize, borderBits) <= maxErrors(markerSize, maxErroneousRate);
    }

    /** The data cells inside the border, row-major, {@code markerSize²} values (a new array). */
    public static boolean[] inner(boolean[] cells, int markerSize, int borderBits) {
        int side = checkShape(cells, markerSize, borderBits);
        boolean[] out = new boolean[markerSize * markerSize];
        for (int r = 0; r < markerSize; r++) {
            System.arraycopy(cells, (r + borderBits) * side + borderBits, out, r * markerSize, markerSize);
        }
        return out;
    }

    private static int checkShape(boolean[] cells, int markerSize, int borderBits) {
        if (markerSize < 1 || borderBits < 1) {
            throw new IllegalArgumentException("marker size " + markerSize + " and border " + borderBits + " must be at least 1");
        }
        int side = markerSize + 2 * borderBits;
        if (cells.length != side * side) {
            throw new IllegalArgumentException(cells.length + " cells given, a " + markerSize + "×" + markerSize
                    + " marker with a " + borderBits + "-cell border has " + side * side);
        }
        return side;
    }
}
