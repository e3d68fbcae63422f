package io.aerkit.track;

import java.util.Arrays;

/**
 * Which features' patches may hold a pixel: per 8×8 cell of the sensor a bit set over feature
 * indices, set over the cells of each feature's bounding box, so that an event looks only at the
 * features whose box covers its cell rather than at every feature. Shared by the trackers.
 */
final class PatchGrid {
    private static final int CELL_SHIFT = 3;
    private final int gridW;
    private final int gridH;
    private long[] grid = new long[0];
    private int words;
    private int[] cells = new int[0]; // per feature: x0, x1, y0, y1 of the cells set

    PatchGrid(int width, int height) {
        gridW = (width >> CELL_SHIFT) + 1;
        gridH = (height >> CELL_SHIFT) + 1;
    }

    /** Empties the grid for {@code features} feature indices. */
    void reset(int features) {
        int need = Math.max(1, (features + 63) >> 6);
        if (need != words || grid.length == 0) {
            words = need;
            grid = new long[gridW * gridH * words];
        } else {
            Arrays.fill(grid, 0);
        }
        if (cells.length < 4 * features) cells = new int[4 * Math.max(features, 16)];
    }

    /** Sets feature k's bit in the cells of the box (pixels), remembering them for {@link #clear}. */
    void set(int k, double minX, double minY, double maxX, double maxY) {
        cells[4 * k] = clampCell((int) Math.floor(minX) >> CELL_SHIFT, gridW);
        cells[4 * k + 1] = clampCell((int) Math.floor(maxX) >> CELL_SHIFT, gridW);
        cells[4 * k + 2] = clampCell((int) Math.floor(minY) >> CELL_SHIFT, gridH);
        cells[4 * k + 3] = clampCell((int) Math.floor(maxY) >> CELL_SHIFT, gridH);
        mark(k, true);
    }

    /** Clears feature k's bit from the cells {@link #set} marked. */
    void clear(int k) { mark(k, false); }

    private void mark(int k, boolean set) {
        int w = k >> 6;
        long bit = 1L << (k & 63);
        for (int cy = cells[4 * k + 2]; cy <= cells[4 * k + 3]; cy++) {
            for (int cx = cells[4 * k]; cx <= cells[4 * k + 1]; cx++) {
                int i = (cy * gridW + cx) * words + w;
                grid[i] = set ? grid[i] | bit : grid[i] & ~bit;
            }
        }
    }

    private static int clampCell(int c, int n) { return Math.max(0, Math.min(n - 1, c)); }

    /** The bit words of pixel (x, y) (inside the sensor) are {@code bits()[base(x, y) .. + words())}. */
    int base(int x, int y) { return ((y >> CELL_SHIFT) * gridW + (x >> CELL_SHIFT)) * words; }

    long[] bits() { return grid; }

    int words() { return words; }
}
