package io.aerkit.segment;

import org.junit.jupiter.api.Test;

import java.util.ArrayDeque;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** Boykov–Kolmogorov against a plain Edmonds–Karp on random graphs: the same flow, and a cut of that cost. */
class MaxFlowTest {
    @Test
    void matchesEdmondsKarpOnRandomGraphs() {
        SplittableRandom rng = new SplittableRandom(22);
        MaxFlow bk = new MaxFlow();
        for (int trial = 0; trial < 300; trial++) {
            int n = 2 + rng.nextInt(40);
            int edges = rng.nextInt(4 * n);
            // reference matrix: node 0 = source, n+1 = sink
            double[][] c = new double[n + 2][n + 2];
            bk.reset(n);
            double[] fromS = new double[n];
            double[] toT = new double[n];
            for (int i = 0; i < n; i++) {
                if (rng.nextInt(3) == 0) fromS[i] = rng.nextInt(10);
                if (rng.nextInt(3) == 0) toT[i] = rng.nextInt(10);
                bk.addTerminal(i, fromS[i], toT[i]);
                c[0][i + 1] += fromS[i];
                c[i + 1][n + 1] += toT[i];
            }
            int[][] arcs = new int[edges][];
            double[][] caps = new double[edges][];
            for (int e = 0; e < edges; e++) {
                int i = rng.nextInt(n);
                int j = rng.nextInt(n);
                if (i == j) continue;
                double a = rng.nextInt(3) == 0 ? 0 : rng.nextDouble() * 8;
                double b = rng.nextInt(3) == 0 ? 0 : rng.nextDouble() * 8;
                bk.addEdge(i, j, a, b);
                c[i + 1][j + 1] += a;
                c[j + 1][i + 1] += b;
                arcs[e] = new int[]{i, j};
                caps[e] = new double[]{a, b};
            }
            double expected = edmondsKarp(c, 0, n + 1);
            double got = bk.solve();
            assertEquals(expected, got, 1e-9, "trial " + trial + " (" + n + " nodes)");
            // the cut BK reports costs exactly the flow
            double cut = 0;
            for (int i = 0; i < n; i++) cut += bk.inSinkSet(i) ? fromS[i] : toT[i];
            for (int e = 0; e < edges; e++) {
                if (arcs[e] == null) continue;
                boolean si = bk.inSinkSet(arcs[e][0]);
                boolean sj = bk.inSinkSet(arcs[e][1]);
                if (!si && sj) cut += caps[e][0];
                if (si && !sj) cut += caps[e][1];
            }
            assertEquals(expected, cut, 1e-9, "cut cost, trial " + trial);
        }
    }

    /** The textbook reference: shortest augmenting paths by BFS on a capacity matrix. */
    private static double edmondsKarp(double[][] cap, int s, int t) {
        int n = cap.length;
        double[][] r = new double[n][];
        for (int i = 0; i < n; i++) r[i] = cap[i].clone();
        double flow = 0;
        while (true) {
            int[] prev = new int[n];
            java.util.Arrays.fill(prev, -1);
            prev[s] = s;
            ArrayDeque<Integer> q = new ArrayDeque<>();
            q.add(s);
            while (!q.isEmpty() && prev[t] < 0) {
                int u = q.poll();
                for (int v = 0; v < n; v++) if (prev[v] < 0 && r[u][v] > 1e-12) { prev[v] = u; q.add(v); }
            }
            if (prev[t] < 0) return flow;
            double b = Double.MAX_VALUE;
            for (int v = t; v != s; v = prev[v]) b = Math.min(b, r[prev[v]][v]);
            for (int v = t; v != s; v = prev[v]) { r[prev[v]][v] -= b; r[v][prev[v]] += b; }
            flow += b;
        }
    }
}
