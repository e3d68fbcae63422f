package io.aerkit.surface;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

/** A map rebuilt in place over new points equals a new map of those points, cell for cell. */
class NearestPointMapTest {
    @Test
    void rebuildInPlaceEqualsANewMap() {
        Random r = new Random(11);
        for (int scale : new int[]{1, 4}) {
            NearestPointMap reused = null;
            for (int rep = 0; rep < 30; rep++) {
                int n = 1 + r.nextInt(rep < 15 ? 20 : 80); // later sets larger than any before: the point arrays grow
                double[] xs = new double[n];
                double[] ys = new double[n];
                for (int i = 0; i < n; i++) { xs[i] = -12 + 24 * r.nextDouble(); ys[i] = -12 + 24 * r.nextDouble(); }
                NearestPointMap fresh = new NearestPointMap(-14, -14, 29, 29, scale, xs, ys, n);
                if (reused == null) reused = new NearestPointMap(-14, -14, 29, 29, scale, xs, ys, n);
                else reused.rebuild(xs, ys, n);
                for (int cy = -14 * scale; cy < 15 * scale; cy++) {
                    for (int cx = -14 * scale; cx < 15 * scale; cx++) {
                        assertEquals(fresh.nearestToCell(cx, cy), reused.nearestToCell(cx, cy), "cell " + cx + "," + cy + " of set " + rep);
                    }
                }
                for (int q = 0; q < 200; q++) {
                    double x = -15 + 30 * r.nextDouble(), y = -15 + 30 * r.nextDouble();
                    int a = fresh.nearest(x, y), b = reused.nearest(x, y);
                    assertEquals(a, b);
                    assertEquals(fresh.nearestFast(x, y), reused.nearestFast(x, y));
                    if (a >= 0) assertEquals(fresh.pointX(a), reused.pointX(b));
                }
            }
        }
    }

    @Test
    void aSetWithNoPointInsideIsRefusedAndTheMapKept() {
        double[] xs = {1, 2}, ys = {1, 2};
        NearestPointMap m = new NearestPointMap(0, 0, 5, 5, xs, ys, 2);
        int before = m.nearestToCell(4, 4);
        assertThrows(IllegalArgumentException.class, () -> m.rebuild(new double[]{50}, new double[]{50}, 1));
        assertEquals(before, m.nearestToCell(4, 4));
        assertEquals(2.0, m.pointX(before));
    }
}
