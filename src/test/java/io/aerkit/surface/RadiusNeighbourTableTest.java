package io.aerkit.surface;

import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;
import java.util.TreeSet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The table's candidates of a query hold every point within the radius (checked against a scan here, in the test only). */
class RadiusNeighbourTableTest {
    @Test
    void candidatesHoldEveryPointWithinTheRadius() {
        SplittableRandom rng = new SplittableRandom(7);
        int n = 60;
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            xs[i] = rng.nextDouble(-14, 14);
            ys[i] = rng.nextDouble(-14, 14);
        }
        double radius = 2.5;
        RadiusNeighbourTable t = new RadiusNeighbourTable(-18, -18, 36, 36, 2, radius);
        for (int round = 0; round < 2; round++) { // built twice: the rebuild in place gives the same lists
            t.build(xs, ys, n);
            int listed = 0;
            for (int q = 0; q < 2000; q++) {
                double x = rng.nextDouble(-17.9, 17.9);
                double y = rng.nextDouble(-17.9, 17.9);
                int c = t.cell(x, y);
                assertTrue(c >= 0);
                TreeSet<Integer> got = new TreeSet<>();
                for (int m = t.first(c); m < t.first(c + 1); m++) got.add(t.indices()[m]);
                TreeSet<Integer> want = new TreeSet<>();
                for (int i = 0; i < n; i++) if (Math.hypot(xs[i] - x, ys[i] - y) <= radius) want.add(i);
                assertTrue(got.containsAll(want), "query " + x + "," + y + ": " + want + " not all in " + got);
                // and no candidate is farther than the radius plus the cell's diagonal
                for (int i : got) assertTrue(Math.hypot(xs[i] - x, ys[i] - y) <= radius + Math.sqrt(2) / 2 + 1e-9);
                listed += got.size();
            }
            assertTrue(listed > 0);
        }
        assertEquals(-1, t.cell(-18.1, 0));
        assertEquals(-1, t.cell(0, 18.1));
    }
}
