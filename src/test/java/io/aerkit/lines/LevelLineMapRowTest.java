package io.aerkit.lines;

import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** LevelLineMap.row (the division-free p / width of the member walks) against the division. */
class LevelLineMapRowTest {
    @Test
    void rowIsTheDivisionForEveryPixelOfCommonSensors() {
        int[][] sensors = {{1, 1}, {1, 7}, {7, 1}, {128, 128}, {240, 180}, {346, 260}, {640, 480}, {1280, 720}, {3, 5}};
        for (int[] s : sensors) {
            LevelLineMap m = new LevelLineMap(s[0], s[1]);
            for (int p = 0; p < s[0] * s[1]; p++) assertEquals(p / s[0], m.row(p), s[0] + "x" + s[1] + " pixel " + p);
        }
    }

    /**
     * Widths up to the largest (32767) and sensors up to 2^30 pixels, without allocating them:
     * the last pixels and the first of every row are where a multiply-shift goes wrong first.
     */
    @Test
    void rowIsExactAtTheEndsOfLargeSensors() {
        SplittableRandom rnd = new SplittableRandom(27);
        for (int trial = 0; trial < 2000; trial++) {
            int w = trial < 1000 ? 1 + trial : 1 + rnd.nextInt(32767);
            int h = 1 + rnd.nextInt(Math.min(32767, (1 << 30) / w));
            long[] mul = RowMath.of(w, h);
            int n = w * h;
            for (int p : new int[]{0, n - 1, n - 2, w - 1, w, n - w, n - w - 1, rnd.nextInt(n)}) {
                if (p < 0 || p >= n) continue;
                assertEquals(p / w, RowMath.row(mul, p), w + "x" + h + " pixel " + p);
            }
        }
    }

    /** The same arithmetic as LevelLineMap's, for sizes too large to allocate in a test. */
    private static final class RowMath {
        static long[] of(int w, int h) {
            int shift = LevelLineMap.rowShiftFor((long) w * h, w);
            return new long[]{LevelLineMap.rowMulFor(shift, w), shift};
        }

        static int row(long[] mul, int p) { return (int) ((p * mul[0]) >>> mul[1]); }
    }
}
