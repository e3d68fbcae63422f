package io.aerkit.segment;

import java.util.Arrays;

/**
 * Minimum s-t cut by the Boykov–Kolmogorov augmenting-path algorithm (two search trees grown from
 * the terminals and reused between augmentations; Boykov and Kolmogorov, PAMI 2004), on a graph of
 * {@code n} nodes with terminal capacities and pairs of opposite arcs.
 *
 * <p>Written here because no Java library on Maven Central offers it: JGraphT has Edmonds–Karp and
 * push–relabel on object graphs, which are one to two orders of magnitude slower on the
 * grid-like graphs of an α-expansion (tens of thousands of nodes, a few arcs each, rebuilt for every
 * expansion), and the C++ original has no maintained Java binding.
 *
 * <p>Use: {@link #reset(int)}, {@link #addTerminal}, {@link #addEdge}, {@link #solve}, then
 * {@link #inSinkSet(int)} for each node. Arrays are kept between uses (no garbage per expansion).
 */
public final class MaxFlow {
    private static final int TERMINAL = -2;
    private static final int ORPHAN = -3;
    private static final int NONE = -1;

    private int n;
    // nodes
    private double[] tr = new double[0];      // residual terminal capacity: > 0 from the source, < 0 to the sink
    private int[] first = new int[0];         // first arc out of the node
    private int[] parent = new int[0];        // arc to the parent (from the parent in the source tree), TERMINAL, ORPHAN or NONE
    private byte[] tree = new byte[0];        // 0 free, 1 source tree, 2 sink tree
    private int[] dist = new int[0];
    private int[] stamp = new int[0];
    private boolean[] active = new boolean[0];
    // arcs (arc a and a ^ 1 are opposite)
    private int m;
    private int[] head = new int[0];
    private int[] next = new int[0];
    private double[] cap = new double[0];
    // queues
    private int[] activeQ = new int[0];
    private int aHead;
    private int aTail;
    private int[] orphans = new int[0];
    private int orphanCount;
    private int time;
    private double flow;

    /** Starts a graph of {@code nodes} nodes without arcs. */
    public void reset(int nodes) {
        n = nodes;
        if (tr.length < nodes) {
            int c = Math.max(nodes, tr.length * 3 / 2);
            tr = new double[c];
            first = new int[c];
            parent = new int[c];
            tree = new byte[c];
            dist = new int[c];
            stamp = new int[c];
            active = new boolean[c];
            activeQ = new int[c + 1];
            orphans = new int[c];
        }
        Arrays.fill(tr, 0, n, 0);
        Arrays.fill(first, 0, n, NONE);
        m = 0;
        flow = 0;
    }

    /** The number of nodes of the current graph. */
    public int nodes() { return n; }

    /**
     * Adds terminal capacities: {@code fromSource} is paid when node {@code i} ends in the sink set,
     * {@code toSink} when it ends in the source set (both ≥ 0).
     */
    public void addTerminal(int i, double fromSource, double toSink) {
        double d = fromSource - toSink;
        flow += Math.min(fromSource, toSink);
        tr[i] += d;
    }

    /** Adds arcs i→j of capacity {@code cij} (paid when i is in the source set and j in the sink set) and j→i of {@code cji}. */
    public void addEdge(int i, int j, double cij, double cji) {
        if (m + 2 > head.length) {
            int c = Math.max(1024, head.length * 2);
            head = Arrays.copyOf(head, c);
            next = Arrays.copyOf(next, c);
            cap = Arrays.copyOf(cap, c);
        }
        int a = m++;
        int b = m++;
        head[a] = j;
        cap[a] = cij;
        next[a] = first[i];
        first[i] = a;
        head[b] = i;
        cap[b] = cji;
        next[b] = first[j];
        first[j] = b;
    }

    /** Computes the maximum flow (the minimum cut's cost, including the constants of {@link #addTerminal}). */
    public double solve() {
        time = 0;
        aHead = 0;
        aTail = 0;
        for (int i = 0; i < n; i++) {
            active[i] = false;
            stamp[i] = 0;
            if (tr[i] > 0) {
                tree[i] = 1;
                parent[i] = TERMINAL;
                dist[i] = 1;
                pushActive(i);
            } else if (tr[i] < 0) {
                tree[i] = 2;
                parent[i] = TERMINAL;
                dist[i] = 1;
                pushActive(i);
            } else {
                tree[i] = 0;
                parent[i] = NONE;
            }
        }
        int cur = -1;
        while (true) {
            // growth
            int meet = NONE;
            if (cur >= 0 && (tree[cur] == 0 || !active[cur])) cur = -1;
            while (meet == NONE) {
                if (cur < 0) {
                    cur = popActive();
                    if (cur < 0) return flow;
                    if (tree[cur] == 0) { cur = -1; continue; }
                }
                int p = cur;
                if (tree[p] == 1) {
                    for (int a = first[p]; a != NONE; a = next[a]) {
                        if (cap[a] <= 0) continue;
                        int q = head[a];
                        if (tree[q] == 0) {
                            tree[q] = 1;
                            parent[q] = a ^ 1;
                            stamp[q] = stamp[p];
                            dist[q] = dist[p] + 1;
                            pushActive(q);
                        } else if (tree[q] == 2) { meet = a; break; }
                    }
                } else {
                    for (int a = first[p]; a != NONE; a = next[a]) {
                        if (cap[a ^ 1] <= 0) continue;
                        int q = head[a];
                        if (tree[q] == 0) {
                            tree[q] = 2;
                            parent[q] = a ^ 1;
                            stamp[q] = stamp[p];
                            dist[q] = dist[p] + 1;
                            pushActive(q);
                        } else if (tree[q] == 1) { meet = a ^ 1; break; }
                    }
                }
                if (meet == NONE) {
                    active[p] = false;
                    cur = -1;
                }
            }
            // the node p stays active: it may have more arcs to the other tree
            time++;
            augment(meet);
            adopt();
        }
    }

    private void pushActive(int i) {
        if (active[i]) return;
        active[i] = true;
        int size = aTail - aHead;
        if (size < 0) size += activeQ.length;
        if (size + 1 == activeQ.length) {
            // a freed node may still wait in the queue when it is activated again: grow the ring
            int[] q = new int[activeQ.length * 2];
            for (int k = 0; k < size; k++) q[k] = activeQ[(aHead + k) % activeQ.length];
            activeQ = q;
            aHead = 0;
            aTail = size;
        }
        activeQ[aTail] = i;
        aTail = aTail + 1 == activeQ.length ? 0 : aTail + 1;
    }

    private int popActive() {
        while (aHead != aTail) {
            int i = activeQ[aHead];
            aHead = aHead + 1 == activeQ.length ? 0 : aHead + 1;
            if (active[i] && tree[i] != 0) return i;
            active[i] = false;
        }
        return -1;
    }

    /** Pushes the bottleneck along source → ... → tail(meet) → head(meet) → ... → sink. */
    private void augment(int meet) {
        int s = head[meet ^ 1];
        int t = head[meet];
        double b = cap[meet];
        for (int i = s; ; ) {
            int a = parent[i];
            if (a == TERMINAL) { b = Math.min(b, tr[i]); break; }
            b = Math.min(b, cap[a ^ 1]);
            i = head[a];
        }
        for (int i = t; ; ) {
            int a = parent[i];
            if (a == TERMINAL) { b = Math.min(b, -tr[i]); break; }
            b = Math.min(b, cap[a]);
            i = head[a];
        }
        cap[meet] -= b;
        cap[meet ^ 1] += b;
        orphanCount = 0;
        for (int i = s; ; ) {
            int a = parent[i];
            if (a == TERMINAL) {
                tr[i] -= b;
                if (tr[i] <= 0) { tr[i] = 0; orphan(i); }
                break;
            }
            cap[a ^ 1] -= b;
            cap[a] += b;
            int up = head[a];
            if (cap[a ^ 1] <= 0) orphan(i);
            i = up;
        }
        for (int i = t; ; ) {
            int a = parent[i];
            if (a == TERMINAL) {
                tr[i] += b;
                if (tr[i] >= 0) { tr[i] = 0; orphan(i); }
                break;
            }
            cap[a] -= b;
            cap[a ^ 1] += b;
            int up = head[a];
            if (cap[a] <= 0) orphan(i);
            i = up;
        }
        flow += b;
    }

    private void orphan(int i) {
        parent[i] = ORPHAN;
        if (orphanCount == orphans.length) orphans = Arrays.copyOf(orphans, orphans.length * 2 + 1);
        orphans[orphanCount++] = i;
    }

    /** Finds new parents for the orphans, or frees them (and their children). */
    private void adopt() {
        while (orphanCount > 0) {
            int p = orphans[--orphanCount];
            byte side = tree[p];
            int best = NONE;
            int bestDist = Integer.MAX_VALUE;
            for (int a = first[p]; a != NONE; a = next[a]) {
                int q = head[a];
                if (tree[q] != side) continue;
                // the arc from q to p (source tree) or from p to q (sink tree) must have residual capacity
                if (side == 1 ? cap[a ^ 1] <= 0 : cap[a] <= 0) continue;
                int d = originDistance(q);
                if (d >= 0 && d < bestDist) {
                    best = a;
                    bestDist = d;
                }
            }
            if (best != NONE) {
                parent[p] = best;
                stamp[p] = time;
                dist[p] = bestDist + 1;
                continue;
            }
            // free p: its children become orphans, its tree neighbours become active
            for (int a = first[p]; a != NONE; a = next[a]) {
                int q = head[a];
                if (tree[q] != side) continue;
                if (side == 1 ? cap[a ^ 1] > 0 : cap[a] > 0) pushActive(q);
                int pa = parent[q];
                if (pa >= 0 && head[pa] == p) orphan(q);
            }
            tree[p] = 0;
            active[p] = false;
        }
    }

    /**
     * Distance from q to its terminal when q's path to it is valid (no orphan on it), else −1; marks
     * the nodes on the path with the current time (Kolmogorov's time-stamp heuristic).
     */
    private int originDistance(int q) {
        int d = 0;
        int j = q;
        while (true) {
            if (stamp[j] == time) { d += dist[j]; break; }
            int a = parent[j];
            d++;
            if (a == TERMINAL) {
                stamp[j] = time;
                dist[j] = 1;
                break;
            }
            if (a == ORPHAN || a == NONE) return -1;
            j = head[a];
        }
        for (int j2 = q; stamp[j2] != time; ) {
            stamp[j2] = time;
            dist[j2] = d--;
            j2 = head[parent[j2]];
        }
        return dist[q];
    }

    /** After {@link #solve}: true when node i is in the sink set of the minimum cut (free nodes count as source). */
    public boolean inSinkSet(int i) { return tree[i] == 2; }
}
