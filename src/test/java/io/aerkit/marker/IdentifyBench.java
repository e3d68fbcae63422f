package io.aerkit.marker;

import java.lang.management.ManagementFactory;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Look-ups per second of {@link MarkerDictionary#identify}, by thread CPU time (the shared
 * machine is often overloaded): random matrices (almost never a marker, so a full scan of every
 * id in four rotations: the cost of rejecting a candidate) and markers of random ids in random
 * rotations with no error (found part way through the scan). Usage:
 * {@code IdentifyBench [DICT,...]} (default: every predefined dictionary), {@code -Dlookups=N}
 * per dictionary and kind (default 10⁷ / ids, so every dictionary takes about as long), best of 5
 * runs.
 */
final class IdentifyBench {
    public static void main(String[] a) {
        List<MarkerDictionary> dicts = a.length > 0 ? MarkerDictionary.parseList(a[0])
                : MarkerDictionary.names().stream().map(MarkerDictionary::byName).toList();
        System.out.printf("%-22s %7s %16s %16s%n", "dictionary", "ids", "reject M/s", "found M/s");
        for (MarkerDictionary d : dicts) {
            int lookups = Integer.getInteger("lookups", 10_000_000 / d.size());
            int n = d.markerSize();
            SplittableRandom rnd = new SplittableRandom(1);
            boolean[][] random = new boolean[1024][n * n];
            for (boolean[] b : random) for (int i = 0; i < b.length; i++) b[i] = rnd.nextBoolean();
            boolean[][] markers = new boolean[1024][];
            for (int k = 0; k < markers.length; k++) markers[k] = turn(d.bits(rnd.nextInt(d.size())), n, rnd.nextInt(4));
            System.out.printf("%-22s %7d %16.3f %16.3f%n", d.name(), d.size(), rate(d, random, lookups), rate(d, markers, lookups));
        }
    }

    private static double rate(MarkerDictionary d, boolean[][] in, int lookups) {
        var mx = ManagementFactory.getThreadMXBean();
        double best = 0;
        long sink = 0;
        for (int run = 0; run < 5; run++) {
            long c0 = mx.getCurrentThreadCpuTime();
            for (int k = 0; k < lookups; k++) sink += d.identify(in[k & 1023], 0);
            long c = mx.getCurrentThreadCpuTime() - c0;
            best = Math.max(best, lookups / (c * 1e-9) / 1e6);
        }
        if (sink == Long.MIN_VALUE) System.out.println();
        return best;
    }

    private static boolean[] turn(boolean[] b, int n, int quarterTurns) {
        for (int q = 0; q < quarterTurns; q++) {
            boolean[] o = new boolean[b.length];
            for (int r = 0; r < n; r++) for (int c = 0; c < n; c++) o[r * n + c] = b[c * n + n - 1 - r];
            b = o;
        }
        return b;
    }
}
