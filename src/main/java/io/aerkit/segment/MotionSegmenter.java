package io.aerkit.segment;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Motion segmentation of one window of events by spatio-temporal graph cuts, after EMSGC (Zhou et
 * al. 2021). The energy over event labels L (a motion cluster, or noise):
 * <pre>
 *   E(L) = Σ_e D(e, L_e) + λ Σ_(e,f) w_ef [L_e ≠ L_f] + h · |clusters used|
 * </pre>
 * where D(e, l) = −Ĩ_l(W_l(e)) is the negated image of all the window's events warped by model l
 * (Gaussian splat, leave one out) read at e's warped position, every model's values divided by one
 * normaliser (see {@link #dataTerms}), plus the priors of a carried cluster from the previous
 * window, its footprint and its silhouette with the depth order (see {@link #priors} and
 * {@link #depthOrder}); the noise label costs −{@code noiseLevel}, the pairs are the
 * edges of the {@link SpatioTemporalGraph} and h is the label cost. It is minimised by
 * α-expansion ({@link MaxFlow} per expansion), with the label cost applied after each sweep (a
 * cluster whose members gain less than h over their next best labels is dropped), alternating
 * with merge proposals (a model fitted to the union of two neighbouring clusters replaces both when
 * it lowers the energy), a new hypothesis from the worst-aligned events, split proposals (a
 * cluster's spatially separate groups), and refits of every model by contrast maximisation
 * ({@link ContrastMaximizer}) on its members.
 *
 * <p>The model pool: the previous window's models (warm start), a fit to all events, and fits to
 * the events of each cell of a {@code gridX × gridY} subdivision of the sensor, each started from
 * the best of a coarse search; models whose displacements over the window differ by less than
 * {@code mergePx} are merged. Not thread-safe.
 */
public final class MotionSegmenter {
    /** Settings; see the filter's parameters. */
    public static final class Config {
        public boolean similarity = false;
        public boolean delaunay = false;
        public double sigmaPx = 0.65;
        public double seedLevel = 0.35;
        public double lambda = 1.0;
        public double temporalWeight = 0.5;
        public double maxEdgePx = 4;
        public double labelCost = 0.003;
        public double noiseLevel = 0.15;
        public int gridX = 4;
        public int gridY = 3;
        public int iterations = 2;
        public double mergePx = 1.0;
        public double minClusterFraction = 0.01;
        /**
         * The footprint prior: the data bonus of a carried cluster's label for an event that falls,
         * carried back along the cluster's motion to the previous window's middle time, on a pixel
         * whose latest labelled event there was that cluster's (0: no prior).
         */
        public double footprintBonus = 0.2;
        /** The least share of the previous window's events a cluster must have had for its footprint to count. */
        public double footprintShare = 0.05;
        /**
         * The silhouette prior: the data bonus of a carried cluster's label for an event that falls,
         * carried back along the cluster's motion, inside the cluster's filled silhouette of the
         * previous window where no cluster in front of it covers the pixel (0: no silhouettes, no
         * depth order).
         */
        public double silhouetteBonus = 0.4;
        /** The least share of the previous window's events a cluster must have had for its silhouette to count. */
        public double silhouetteShare = 0.02;
        /** The closing's half-width (px, a square) that fills a cluster's silhouette between its texture's edges. */
        public int silhouetteRadius = 5;
        /** A cluster whose members' 5–95 % extents span more than this share of the sensor's area is a back layer: no silhouette. */
        public double silhouetteMaxArea = 0.25;
        /** A silhouette's components smaller than this share of its largest one's area are dropped. */
        public double silhouetteMinComponent = 0.2;
        /** A member is its silhouette's evidence when its data (without the bonuses) is at least this share of its cluster's mean. */
        public double silhouetteEvidence = 0.35;
        /** The least events in two silhouettes' overlap for it to set their depth order. */
        public int depthMinEvents = 20;
        /** The overlap must be at least this share of the smaller silhouette's area to set the order. */
        public double depthMinOverlap = 0.1;
        /** How many times the other's weight the front one's must be (see MotionSegmenter#depthOrder). */
        public double depthRatio = 2;
    }

    /**
     * The previous window, for the priors: its events (time order), their labels (the warm model
     * l of each, −1 noise; −2 − l for a member that is not its silhouette's evidence, see
     * {@link Output#evidence}), its middle time, each warm model's share of its events, and the
     * depth order ({@link Output#order} of that window: {@code order[a·k + b]} 1 when warm model
     * a's object is in front of b's, −1 behind, 0 unknown; k the number of warm models; null: none).
     */
    public static final class Previous {
        public short[] xs;
        public short[] ys;
        public long[] ts;
        public int[] labels;
        public int n;
        public long tMid;
        public double[] share;
        public byte[] order;
    }

    /** One window's outcome: per-event label (index into models, −1 noise), the models and their provenance. */
    public static final class Output {
        public int[] labels;
        public final List<double[]> models = new ArrayList<>();
        /** For each model, the index of the warm-start model it continues, or −1 for a new one. */
        public final List<Integer> origin = new ArrayList<>();
        /** The window's middle time (µs). */
        public long tMid;
        /** The depth order over this window's clusters (as {@link Previous#order}), for the next window. */
        public byte[] order;
        /** Per event, whether it is a member that is its cluster's silhouette's evidence (see {@link Config#silhouetteEvidence}). */
        public boolean[] evidence;
    }

    private final int width;
    private double coarseReachPx = 6;
    /** How much sharper (binned contrast) a coarse search's translation must make the events than the best pool model to be fitted as a new one. */
    private static final double GAIN_MARGIN = 0.03;
    /** The most events a refit uses. */
    private static final int MAX_FIT = 3000;
    private final int height;
    private final ContrastMaximizer cm;
    private final SpatioTemporalGraph graph = new SpatioTemporalGraph();
    private final MaxFlow flow = new MaxFlow();
    private float[] ex = new float[0];
    private float[] ey = new float[0];
    private float[] dt = new float[0];
    private int[] idx = new int[0];

    public MotionSegmenter(int width, int height) {
        this.width = width;
        this.height = height;
        cm = new ContrastMaximizer(width, height);
    }

    /**
     * Segments events {@code 0..n)} (time order; x, y on the sensor), starting from {@code warm}
     * (the previous window's models, possibly empty).
     */
    public Output segment(short[] xs, short[] ys, long[] ts, int n, List<double[]> warm, Config c) {
        return segment(xs, ys, ts, n, warm, null, c);
    }

    /**
     * As {@link #segment(short[], short[], long[], int, List, Config)}, with the priors from the
     * previous window {@code prev} (null: none); {@code warm} are its clusters' models, in the
     * order of {@code prev.labels}.
     */
    public Output segment(short[] xs, short[] ys, long[] ts, int n, List<double[]> warm, Previous prev, Config c) {
        Output out = new Output();
        out.labels = new int[n];
        if (n == 0) return out;
        if (ex.length < n) {
            int cap = Math.max(n, ex.length * 3 / 2);
            ex = new float[cap];
            ey = new float[cap];
            dt = new float[cap];
            idx = new int[cap];
        }
        long tMid = ts[0] + (ts[n - 1] - ts[0]) / 2;
        double halfS = Math.max(1e-6, (ts[n - 1] - ts[0]) * 0.5e-6);
        for (int e = 0; e < n; e++) {
            ex[e] = xs[e];
            ey[e] = ys[e];
            dt[e] = (float) ((ts[e] - tMid) * 1e-6);
        }
        boolean[] free = {true, true, c.similarity, c.similarity};
        cm.setSigma(c.sigmaPx);
        out.tMid = tMid;

        // --- the model pool
        List<double[]> pool = new ArrayList<>();
        List<Integer> origin = new ArrayList<>();
        for (int k = 0; k < warm.size(); k++) {
            pool.add(motionModel(warm.get(k), c.similarity));
            origin.add(k);
        }
        // the priors from the previous window, with its models as they start this window's pool
        priors(xs, ys, ts, n, pool.subList(0, warm.size()), prev, c);
        if (warm.isEmpty()) {
            // no warm start: a fit to (a subsample of) all events, from a coarse search
            int stride = Math.max(1, n / 5000);
            int cnt = 0;
            for (int e = 0; e < n; e += stride) idx[cnt++] = e;
            int[] sub = Arrays.copyOf(idx, cnt);
            double[] global = start(pool, sub, cnt, halfS);
            cm.fit(global, free, ex, ey, dt, sub, cnt, halfS, 25);
            pool.add(global);
            origin.add(-1);
        }
        int minCell = Math.max(30, n / (4 * c.gridX * c.gridY));
        for (int gy = 0; gy < c.gridY; gy++) {
            for (int gx = 0; gx < c.gridX; gx++) {
                int cnt = 0;
                int xa = gx * width / c.gridX;
                int xb = (gx + 1) * width / c.gridX;
                int ya = gy * height / c.gridY;
                int yb = (gy + 1) * height / c.gridY;
                for (int e = 0; e < n; e++) {
                    if (xs[e] >= xa && xs[e] < xb && ys[e] >= ya && ys[e] < yb) idx[cnt++] = e;
                }
                if (cnt < minCell) continue;
                int[] cell = Arrays.copyOf(idx, cnt);
                double[] m = start(pool, cell, cnt, halfS);
                // a cell that a pool model already explains best needs no fit of its own
                if (duplicate(pool, m, halfS, c.mergePx)) continue;
                cm.fit(m, free, ex, ey, dt, cell, cnt, halfS, 20);
                pool.add(m);
                origin.add(-1);
            }
        }
        mergePool(pool, origin, null, halfS, c.mergePx);

        // --- initial data: each model's IWE from all events
        int k = pool.size();
        int[] lab = out.labels;
        float[][] data = new float[k][n];
        dataTerms(pool, k, n, data);
        prior(data, origin, k, n, c);
        assignBest(data, k, n, c.noiseLevel, lab);
        graph.build(xs, ys, n, width, height, c.maxEdgePx, c.lambda, c.lambda * c.temporalWeight, c.delaunay);
        degrees(n);

        // a cold start (no models carried over) gets one round more
        int rounds = c.iterations + (warm.isEmpty() ? 1 : 0);
        for (int it = 0; it < rounds; it++) {
            expandAll(data, k, n, c, lab);
            // merge proposals: two neighbouring clusters that one model explains as well
            if (k > 1) {
                data = mergeProposals(pool, origin, data, n, c, lab, free, halfS, it == 0);
                k = pool.size();
            }
            // label cost and tiny clusters
            int minMembers = (int) Math.ceil(c.minClusterFraction * n);
            boolean[] keep = labelCost(data, k, n, c, lab, minMembers);
            data = compact(keep, pool, origin, data, lab, n);
            k = pool.size();
            // a new hypothesis from the worst-aligned events (after Stoffregen et al. 2019): those
            // whose cluster explains them poorly are given a model of their own, which the next
            // cut keeps only where it explains them better
            int kData = k;
            if (c.seedLevel > 0) {
                // worst aligned relative to their cluster: the values' scale differs from one
                // cluster to another (a textured blob's events pile up more than sparse dots')
                double[] mean = memberMeans(data, lab, n, k);
                int cnt = 0;
                for (int e = 0; e < n; e++) if (lab[e] >= 0 && data[lab[e]][e] < c.seedLevel * mean[lab[e]]) idx[cnt++] = e;
                if (cnt >= 2 * minCell) {
                    int[] sel = Arrays.copyOf(idx, cnt);
                    double[] m = start(pool, sel, cnt, halfS);
                    cm.fit(m, free, ex, ey, dt, sel, cnt, halfS, 20);
                    if (!duplicate(pool, m, halfS, c.mergePx)) {
                        for (int e : sel) lab[e] = k;
                        pool.add(m);
                        origin.add(-1);
                        data = Arrays.copyOf(data, k + 1);
                        data[k] = new float[n];
                        k++;
                    }
                }
            }
            // split proposals: a cluster whose members form spatially separate groups (two objects
            // far apart that one model happens to explain better than the others, such as a blob
            // entering the sensor taken by another blob's cluster) gets a model fitted to each of
            // its other large groups; the next cut keeps one only where it explains them better
            k = splitProposals(pool, origin, data, n, lab, free, halfS, c, minMembers, k, kData);
            data = Arrays.copyOf(data, k);
            for (int l = 0; l < k; l++) if (data[l] == null) data[l] = new float[n];
            // refits on the members, then the members' own IWEs
            for (int l = 0; l < k; l++) {
                int cnt = members(lab, n, l);
                // a large cluster is fitted on an even subsample of its members
                cnt = thin(idx, cnt);
                if (cnt >= 3) cm.fit(pool.get(l), free, ex, ey, dt, idx, cnt, halfS, 12);
            }
            int before = pool.size();
            mergePool(pool, origin, lab, halfS, c.mergePx);
            if (pool.size() != before) {
                k = pool.size();
                data = new float[k][n];
            }
            dataTerms(pool, k, n, data);
            prior(data, origin, k, n, c);
        }
        expandAll(data, k, n, c, lab);
        // drop clusters left empty
        int[] count = new int[k];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) count[lab[e]]++;
        int[] remap = new int[k];
        for (int l = 0; l < k; l++) {
            if (count[l] == 0) { remap[l] = -1; continue; }
            remap[l] = out.models.size();
            out.models.add(pool.get(l));
            out.origin.add(origin.get(l));
        }
        // the members that are a silhouette's evidence (see silhouettes): those the cluster's
        // own motion explains well, without the priors' bonuses, so that what a bonus took does not
        // widen the next window's silhouette
        boolean[] evidence = new boolean[n];
        double[] sum = new double[k];
        int[] num = new int[k];
        for (int e = 0; e < n; e++) {
            int l = lab[e];
            if (l < 0) continue;
            sum[l] += data[l][e] - bonus(origin.get(l), e, c);
            num[l]++;
        }
        for (int e = 0; e < n; e++) {
            int l = lab[e];
            if (l >= 0) evidence[e] = data[l][e] - bonus(origin.get(l), e, c) >= c.silhouetteEvidence * sum[l] / num[l];
        }
        for (int e = 0; e < n; e++) if (lab[e] >= 0) lab[e] = remap[lab[e]];
        out.evidence = evidence;
        out.order = depthOrder(xs, ys, ts, n, tMid, lab, out, data, remap, c);
        return out;
    }

    /** Data differences of at most this much are ties in the depth order's weighing (float rounding of the data with the bonuses). */
    private static final double DEPTH_TIE = 1e-6;

    /**
     * The footprint prior's map (width·height, made at the first use): per pixel, the warm model
     * of the previous window's latest labelled event there, −1 for none; all −1 between windows.
     */
    private int[] footprint;

    /** A copy of model m as this window's fits and flows use it: without rotation and scale unless {@code similarity}. */
    private static double[] motionModel(double[] m, boolean similarity) {
        double[] c = m.clone();
        if (!similarity) { c[2] = 0; c[3] = 0; }
        return c;
    }

    /** Per warm model, which of the window's events fall in its footprint (null: no footprint prior, or the model's cluster too small). */
    private boolean[][] inFoot;
    /** Per warm model, which of the window's events fall in its silhouette where no cluster in front of it covers them (null: none). */
    private boolean[][] inSil;
    /** The depth order over the warm models in this window (null: none; see {@link Previous#order}) and their number. */
    private byte[] depth;
    private int depthK;

    /**
     * The priors from the previous window {@code prev}: sets {@link #inFoot}, {@link #inSil} and
     * {@link #depth}.
     *
     * <p>The footprint: for each warm model whose cluster had at least {@code footprintShare} of
     * the previous window's events, the events that, carried back along that model's flow to the
     * previous window's middle time, land on a pixel whose latest labelled event in the previous
     * window was that cluster's. An object's events in this window are where its events were,
     * moved by its motion; the prior holds a tracked object to its cluster where the data alone
     * cannot tell the models apart, such as a blob's last columns as it leaves the sensor (each
     * texture point is seen for a few ms, and a model with no motion across the edge piles its
     * events up as well as the true one does). The exact pixel only: a wider footprint (3×3) gave
     * more to the wrong cluster where two blobs overlap (seed 7, window 8).
     *
     * <p>The silhouette: for each warm model whose cluster had at least {@code silhouetteShare}
     * of the previous window's events and is compact ({@link #silhouettes}), the events that,
     * carried back along its flow, land inside its filled region, unless they also land (carried
     * back along that cluster's flow) inside the region of a cluster in front of it
     * ({@link #depth}). An object's events are those inside its outline, whichever motion they
     * follow: where one object passes over another, the events of the front one's outline over
     * the back one's texture follow neither's motion, and the front's region is what gives them
     * to it.
     */
    private void priors(short[] xs, short[] ys, long[] ts, int n, List<double[]> warm, Previous prev, Config c) {
        inFoot = null;
        inSil = null;
        depth = null;
        if (prev == null || prev.share == null || prev.labels == null) return;
        int kw = warm.size();
        double[][] models = warm.toArray(new double[0][]);
        double[] f = new double[2];
        int[] p = new int[2];
        if (c.footprintBonus > 0) {
            // all −1 between windows: only the previous window's pixels are written, and cleared after
            if (footprint == null) {
                footprint = new int[width * height];
                Arrays.fill(footprint, -1);
            }
            for (int e = 0; e < prev.n; e++) {
                int l = cluster(prev.labels[e]);
                if (l >= 0) footprint[prev.ys[e] * width + prev.xs[e]] = l;
            }
            boolean[][] in = new boolean[kw][];
            for (int o = 0; o < kw; o++) {
                if (o >= prev.share.length || prev.share[o] < c.footprintShare) continue;
                double[] m = models[o];
                boolean[] b = new boolean[n];
                for (int e = 0; e < n; e++) {
                    carry(m, xs[e], ys[e], ts[e] - prev.tMid, f, p);
                    b[e] = p[0] >= 0 && p[1] >= 0 && p[0] < width && p[1] < height && footprint[p[1] * width + p[0]] == o;
                }
                in[o] = b;
            }
            for (int e = 0; e < prev.n; e++) footprint[prev.ys[e] * width + prev.xs[e]] = -1;
            inFoot = in;
        }
        if (prev.order != null && prev.order.length == kw * kw) {
            depth = prev.order;
            depthK = kw;
        }
        if (c.silhouetteBonus <= 0) return;
        boolean[] eligible = new boolean[kw];
        for (int o = 0; o < kw && o < prev.share.length; o++) eligible[o] = prev.share[o] >= c.silhouetteShare;
        // the silhouettes of the members that are their evidence (the others' labels are −2 − l)
        Silhouette[] sil = silhouettes(prev.xs, prev.ys, prev.ts, prev.labels, prev.n, prev.tMid, models, eligible, c);
        boolean[][] cover = new boolean[kw][];
        for (int o = 0; o < kw; o++) {
            if (sil[o] == null) continue;
            boolean[] b = new boolean[n];
            for (int e = 0; e < n; e++) {
                carry(models[o], xs[e], ys[e], ts[e] - prev.tMid, f, p);
                b[e] = sil[o].covers(p[0], p[1]);
            }
            cover[o] = b;
        }
        boolean[][] in = new boolean[kw][];
        for (int o = 0; o < kw; o++) {
            if (cover[o] == null) continue;
            boolean[] b = cover[o].clone();
            for (int q = 0; q < kw; q++) {
                if (q == o || cover[q] == null || depth == null || depth[q * kw + o] <= 0) continue;
                boolean[] front = cover[q];
                for (int e = 0; e < n; e++) if (front[e]) b[e] = false;
            }
            in[o] = b;
        }
        inSil = in;
    }

    /** The cluster of a previous window's label (one that is no silhouette's evidence is stored as −2 − cluster). */
    private static int cluster(int label) {
        return label <= -2 ? -2 - label : label;
    }

    /** A cluster's filled region at a window's middle time: a mask over a box of pixels (which may reach beyond the sensor). */
    private static final class Silhouette {
        final int x0;
        final int y0;
        final int w;
        final int h;
        final boolean[] mask;
        int area;

        Silhouette(int x0, int y0, int w, int h) {
            this.x0 = x0;
            this.y0 = y0;
            this.w = w;
            this.h = h;
            mask = new boolean[w * h];
        }

        boolean covers(int x, int y) {
            int u = x - x0;
            int v = y - y0;
            return u >= 0 && v >= 0 && u < w && v < h && mask[v * w + u];
        }
    }

    /**
     * Each eligible cluster's silhouette: the events labelled with it (exactly: labels −2 − l do
     * not count) carried along its model to the window's middle time {@code tMid}, rasterised,
     * closed (a dilation, then an erosion, by a square of half-width {@code silhouetteRadius}: it
     * fills a textured object's region between its edges), and cut to its connected components of
     * at least {@code silhouetteMinComponent} of the largest's area (stray members leave no
     * specks). A cluster whose members' 5–95 % extents span more than {@code silhouetteMaxArea} of
     * the sensor (the background's dots, spread over all of it) gets none: it is the back layer.
     */
    private Silhouette[] silhouettes(short[] xs, short[] ys, long[] ts, int[] labels, int n, long tMid,
                                     double[][] models, boolean[] eligible, Config c) {
        int kw = models.length;
        Silhouette[] sil = new Silhouette[kw];
        int r = Math.max(0, c.silhouetteRadius);
        double[] f = new double[2];
        int[] p = new int[2];
        int[] cx = new int[n];
        int[] cy = new int[n];
        for (int o = 0; o < kw; o++) {
            if (!eligible[o]) continue;
            int cnt = 0;
            for (int e = 0; e < n; e++) {
                if (labels[e] != o) continue;
                carry(models[o], xs[e], ys[e], ts[e] - tMid, f, p);
                cx[cnt] = p[0];
                cy[cnt] = p[1];
                cnt++;
            }
            if (cnt < 3) continue;
            int[] sx = Arrays.copyOf(cx, cnt);
            int[] sy = Arrays.copyOf(cy, cnt);
            Arrays.sort(sx);
            Arrays.sort(sy);
            double ext = (double) (sx[cnt * 95 / 100] - sx[cnt * 5 / 100] + 1) * (sy[cnt * 95 / 100] - sy[cnt * 5 / 100] + 1);
            if (ext > c.silhouetteMaxArea * width * height) continue;
            // the box holds the members within the images' margin only (ContrastMaximizer.PAD; beyond
            // it an event has no value under any model): a few members carried far off by a long
            // window's flow would otherwise make it as large as they are far
            int bx0 = Integer.MAX_VALUE, by0 = Integer.MAX_VALUE, bx1 = Integer.MIN_VALUE, by1 = Integer.MIN_VALUE;
            for (int j = 0; j < cnt; j++) {
                if (!inMargin(cx[j], cy[j])) continue;
                bx0 = Math.min(bx0, cx[j]);
                by0 = Math.min(by0, cy[j]);
                bx1 = Math.max(bx1, cx[j]);
                by1 = Math.max(by1, cy[j]);
            }
            if (bx0 > bx1) continue;
            int pad = 2 * r + 1;
            int x0 = bx0 - pad;
            int y0 = by0 - pad;
            Silhouette s = new Silhouette(x0, y0, bx1 - x0 + pad + 1, by1 - y0 + pad + 1);
            for (int j = 0; j < cnt; j++) if (inMargin(cx[j], cy[j])) s.mask[(cy[j] - y0) * s.w + (cx[j] - x0)] = true;
            close(s.mask, s.w, s.h, r);
            if (c.silhouetteMinComponent > 0) keepLarge(s.mask, s.w, s.h, c.silhouetteMinComponent);
            for (boolean b : s.mask) if (b) s.area++;
            sil[o] = s;
        }
        return sil;
    }

    /**
     * The pixel of an event at (x, y), {@code dtUs} after a reference time, carried back along model
     * m's flow to that time (f receives the flow), rounded: {@code p[0]}, {@code p[1]}.
     */
    private void carry(double[] m, int x, int y, long dtUs, double[] f, int[] p) {
        double dtS = dtUs * 1e-6;
        cm.flow(m, x, y, f);
        p[0] = (int) Math.round(x - f[0] * dtS);
        p[1] = (int) Math.round(y - f[1] * dtS);
    }

    /** Whether pixel (x, y) is on the sensor or within the images' margin ({@link ContrastMaximizer#PAD}) around it. */
    private boolean inMargin(int x, int y) {
        return x >= -ContrastMaximizer.PAD && y >= -ContrastMaximizer.PAD
                && x < width + ContrastMaximizer.PAD && y < height + ContrastMaximizer.PAD;
    }

    /** Keeps the 4-connected components of a w×h mask with at least {@code frac} of the largest one's area. */
    private static void keepLarge(boolean[] m, int w, int h, double frac) {
        int[] comp = new int[m.length];
        Arrays.fill(comp, -1);
        int[] areas = new int[16];
        int ids = 0;
        int[] stack = new int[m.length];
        for (int p = 0; p < m.length; p++) {
            if (!m[p] || comp[p] >= 0) continue;
            if (ids == areas.length) areas = Arrays.copyOf(areas, 2 * ids);
            int sp = 0;
            stack[sp++] = p;
            comp[p] = ids;
            int area = 0;
            while (sp > 0) {
                int q = stack[--sp];
                area++;
                int x = q % w;
                int y = q / w;
                if (x > 0 && m[q - 1] && comp[q - 1] < 0) { comp[q - 1] = ids; stack[sp++] = q - 1; }
                if (x < w - 1 && m[q + 1] && comp[q + 1] < 0) { comp[q + 1] = ids; stack[sp++] = q + 1; }
                if (y > 0 && m[q - w] && comp[q - w] < 0) { comp[q - w] = ids; stack[sp++] = q - w; }
                if (y < h - 1 && m[q + w] && comp[q + w] < 0) { comp[q + w] = ids; stack[sp++] = q + w; }
            }
            areas[ids++] = area;
        }
        int largest = 0;
        for (int i = 0; i < ids; i++) largest = Math.max(largest, areas[i]);
        for (int p = 0; p < m.length; p++) if (m[p] && areas[comp[p]] < frac * largest) m[p] = false;
    }

    /** Morphological closing of a w×h mask by a (2r+1)² square (separable: rows, then columns). */
    private static void close(boolean[] m, int w, int h, int r) {
        if (r <= 0) return;
        boolean[] t = new boolean[m.length];
        sweep(m, t, w, h, r, true, true);
        sweep(t, m, w, h, r, false, true);
        sweep(m, t, w, h, r, true, false);
        sweep(t, m, w, h, r, false, false);
    }

    /**
     * One pass of a square's dilation (or erosion) along the rows (or columns), from src into dst:
     * a running count of the set pixels within ±r (the mask's border counts as set for the erosion,
     * but the boxes have a margin wider than r, so it never matters).
     */
    private static void sweep(boolean[] src, boolean[] dst, int w, int h, int r, boolean rows, boolean dilate) {
        int lines = rows ? h : w;
        int len = rows ? w : h;
        int step = rows ? 1 : w;
        for (int a = 0; a < lines; a++) {
            int base = rows ? a * w : a;
            int set = 0;
            for (int i = 0; i < Math.min(r, len); i++) if (src[base + i * step]) set++;
            for (int i = 0; i < len; i++) {
                int in = i + r;
                if (in < len && src[base + in * step]) set++;
                int out = i - r - 1;
                if (out >= 0 && src[base + out * step]) set--;
                int span = Math.min(len - 1, i + r) - Math.max(0, i - r) + 1;
                dst[base + i * step] = dilate ? set > 0 : set == span;
            }
        }
    }

    /**
     * The depth order over this window's output clusters (labels {@code lab}), for the next window:
     * for each pair whose silhouettes (of all their members, carried to the window's middle time)
     * overlap by at least {@code depthMinOverlap} of the smaller's area, the members of either in
     * the overlap weigh the two models: each adds the amount by which the better of the two
     * explains it (data without the priors' bonuses). In an occlusion only the front object's
     * texture fires there, and its events follow the front's motion, whichever cluster took them.
     * The one with at least {@code depthRatio} times the other's weight, over at least
     * {@code depthMinEvents} events, is in front; otherwise the pair keeps the order carried over.
     */
    private byte[] depthOrder(short[] xs, short[] ys, long[] ts, int n, long tMid, int[] lab, Output out,
                              float[][] data, int[] remap, Config c) {
        int ko = out.models.size();
        byte[] order = new byte[ko * ko];
        int[] pool = new int[ko];
        for (int l = 0; l < remap.length; l++) if (remap[l] >= 0) pool[remap[l]] = l;
        if (depth != null) {
            for (int a = 0; a < ko; a++) {
                int oa = out.origin.get(a);
                if (oa < 0 || oa >= depthK) continue;
                for (int b = 0; b < ko; b++) {
                    int ob = out.origin.get(b);
                    if (b != a && ob >= 0 && ob < depthK) order[a * ko + b] = depth[oa * depthK + ob];
                }
            }
        }
        if (c.silhouetteBonus <= 0) return order;
        double[][] models = new double[ko][];
        boolean[] eligible = new boolean[ko];
        int[] count = new int[ko];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) count[lab[e]]++;
        for (int l = 0; l < ko; l++) {
            models[l] = motionModel(out.models.get(l), c.similarity);
            eligible[l] = count[l] >= c.silhouetteShare * n;
        }
        Silhouette[] sil = silhouettes(xs, ys, ts, lab, n, tMid, models, eligible, c);
        double[] f = new double[2];
        int[] p = new int[2];
        for (int a = 0; a < ko; a++) {
            if (sil[a] == null) continue;
            for (int b = a + 1; b < ko; b++) {
                if (sil[b] == null) continue;
                Silhouette sa = sil[a];
                Silhouette sb = sil[b];
                int overlap = 0;
                for (int v = 0; v < sa.h; v++) {
                    for (int u = 0; u < sa.w; u++) if (sa.mask[v * sa.w + u] && sb.covers(sa.x0 + u, sa.y0 + v)) overlap++;
                }
                if (overlap == 0 || overlap < c.depthMinOverlap * Math.min(sa.area, sb.area)) continue;
                int pa = pool[a];
                int pb = pool[b];
                int oa = out.origin.get(a);
                int ob = out.origin.get(b);
                int events = 0;
                double wa = 0;
                double wb = 0;
                for (int e = 0; e < n; e++) {
                    int l = lab[e];
                    if (l != a && l != b) continue;
                    carry(models[l], xs[e], ys[e], ts[e] - tMid, f, p);
                    if (!sa.covers(p[0], p[1]) || !sb.covers(p[0], p[1])) continue;
                    double d = (data[pa][e] - bonus(oa, e, c)) - (data[pb][e] - bonus(ob, e, c));
                    // the data are floats with the bonus added, the bonus taken off in doubles: a tie
                    // (an isolated event, 0 under both) leaves a residue of about 1e-7, no evidence
                    if (Math.abs(d) <= DEPTH_TIE) continue;
                    if (d > 0) wa += d;
                    else wb -= d;
                    events++;
                }
                if (events < c.depthMinEvents) continue;
                if (wa >= c.depthRatio * wb) {
                    order[a * ko + b] = 1;
                    order[b * ko + a] = -1;
                } else if (wb >= c.depthRatio * wa) {
                    order[a * ko + b] = -1;
                    order[b * ko + a] = 1;
                }
            }
        }
        return order;
    }

    /** Adds the priors' bonuses to every label's data where the label continues a warm model whose footprint or silhouette holds the event. */
    private void prior(float[][] data, List<Integer> origin, int k, int n, Config c) {
        if (inFoot == null && inSil == null) return;
        for (int l = 0; l < k; l++) prior(data[l], origin.get(l), n, c);
    }

    /** The priors' bonuses added to one label's data d, the label continuing warm model o (−1: none). */
    private void prior(float[] d, int o, int n, Config c) {
        if (o < 0) return;
        if (inFoot != null && o < inFoot.length && inFoot[o] != null) {
            boolean[] b = inFoot[o];
            float bonus = (float) c.footprintBonus;
            for (int e = 0; e < n; e++) if (b[e]) d[e] += bonus;
        }
        if (inSil != null && o < inSil.length && inSil[o] != null) {
            boolean[] b = inSil[o];
            float bonus = (float) c.silhouetteBonus;
            for (int e = 0; e < n; e++) if (b[e]) d[e] += bonus;
        }
    }

    /** The priors' bonus of warm model o (−1: none) for event e, as {@link #prior(float[], int, int, Config)} adds it. */
    private double bonus(int o, int e, Config c) {
        if (o < 0) return 0;
        double v = 0;
        if (inFoot != null && o < inFoot.length && inFoot[o] != null && inFoot[o][e]) v += c.footprintBonus;
        if (inSil != null && o < inSil.length && inSil[o] != null && inSil[o][e]) v += c.silhouetteBonus;
        return v;
    }

    /**
     * The data terms: for each model, every event's value in the IWE of all events warped by that
     * model (leave one out), divided by the mean over events of their best model's value. All
     * models' IWEs are made of the same events, so their values are comparable as they are; the
     * one normaliser only sets the scale against λ and the noise level. (An IWE of a cluster's
     * members alone, normalised per cluster, rewards a cluster of near-zero motion for any pixel
     * that fires repeatedly: its IWE is its members' own histogram.)
     */
    private void dataTerms(List<double[]> pool, int k, int n, float[][] data) {
        for (int l = 0; l < k; l++) cm.values(pool.get(l), ex, ey, dt, n, data[l]);
        double sum = 0;
        for (int e = 0; e < n; e++) {
            float best = 0;
            for (int l = 0; l < k; l++) best = Math.max(best, data[l][e]);
            sum += best;
        }
        float inv = sum > 0 ? (float) (n / sum) : 0f;
        scale = inv;
        for (int l = 0; l < k; l++) {
            float[] d = data[l];
            for (int e = 0; e < n; e++) d[e] *= inv;
        }
    }

    /** The normaliser of the last {@link #dataTerms}: a new model's values are scaled by it to be compared with the others'. */
    private float scale = 1f;
    /** The most merge proposals tested per round. */
    private static final int MAX_MERGE_TESTS = 4;
    /** The least loss per event of the smaller cluster that a merge of two motions is expected to cost. */
    private static final double MIN_MERGE_LOSS = 0.03;

    /**
     * Merge proposals. A cluster split in two along its edges' orientations (aperture: the events
     * of a textured object's vertical edges fix vx only, those of its horizontal edges vy only, so
     * two models each right in one component explain them as well as the true one) is held apart by
     * nothing but the label cost, and each part's refit on its own members drifts along the
     * direction its events do not fix. For pairs of clusters joined by graph edges (largest cut
     * first), a model fitted to the union of their members is tried: when the union's data cost
     * under it, less the cut's smoothness cost and one label cost, is below their data cost now,
     * the two become one cluster with that model. Returns the (possibly new) data array.
     */
    private float[][] mergeProposals(List<double[]> pool, List<Integer> origin, float[][] data, int n, Config c,
                                     int[] lab, boolean[] free, double halfS, boolean firstRound) {
        int k = pool.size();
        double[] cut = new double[k * k];
        SpatioTemporalGraph gr = graph;
        for (int q = 0; q < gr.edges; q++) {
            int la = lab[gr.a[q]];
            int lb = lab[gr.b[q]];
            if (la < 0 || lb < 0 || la == lb) continue;
            int lo = Math.min(la, lb);
            int hi = Math.max(la, lb);
            cut[lo * k + hi] += gr.weight[q];
        }
        List<int[]> pairs = new ArrayList<>();
        for (int a = 0; a < k; a++) for (int b = a + 1; b < k; b++) if (cut[a * k + b] > 0) pairs.add(new int[]{a, b});
        pairs.sort((p, q) -> Double.compare(cut[q[0] * k + q[1]], cut[p[0] * k + p[1]]));
        int[] size = new int[k];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) size[lab[e]]++;
        boolean[] touched = new boolean[k];
        int[] gone = new int[k];
        Arrays.fill(gone, -1);
        int tests = 0;
        float[] vals = null;
        for (int[] pr : pairs) {
            if (tests >= MAX_MERGE_TESTS) break;
            int a = pr[0];
            int b = pr[1];
            if (touched[a] || touched[b]) continue;
            // the first round's labels come from rough models and are fragmented (thousands of cut
            // edges between clusters that end with tens), so its cut is left out there
            double cutCost = firstRound ? 0 : cut[a * k + b];
            // a union model loses at least a few hundredths per event of the smaller cluster
            // unless the two are one motion: pairs that could gain only less are not tried
            if (cutCost + c.labelCost * n < MIN_MERGE_LOSS * Math.min(size[a], size[b])) continue;
            tests++;
            int cnt = 0;
            for (int e = 0; e < n; e++) if (lab[e] == a || lab[e] == b) idx[cnt++] = e;
            double now = 0;
            for (int j = 0; j < cnt; j++) now += data[lab[idx[j]]][idx[j]];
            int[] sel = Arrays.copyOf(idx, cnt);
            int fitN = thin(idx, cnt);
            int[] fitSel = Arrays.copyOf(idx, fitN);
            double[] m = cm.coarseSearch(List.of(pool.get(a), pool.get(b)), ex, ey, dt, fitSel, fitN, halfS,
                    coarseReachPx, GAIN_MARGIN);
            cm.fit(m, free, ex, ey, dt, fitSel, fitN, halfS, 12);
            if (vals == null) vals = new float[n];
            // the union's values only; all of them once the merge is taken
            cm.values(m, ex, ey, dt, n, vals, sel, cnt);
            double merged = 0;
            for (int j = 0; j < cnt; j++) merged += vals[sel[j]] * scale;
            int na = 0;
            int nb = 0;
            for (int e : sel) { if (lab[e] == a) na++; else nb++; }
            // the union continues the larger's identity, so its footprint prior counts in the test
            int oNew = nb > na ? origin.get(b) : origin.get(a);
            for (int e : sel) merged += bonus(oNew, e, c);
            // energy change: −merged + now − cut − h
            if (now - merged - cutCost - c.labelCost * n >= 0) continue;
            // a keeps the larger's identity
            if (nb > na) origin.set(a, origin.get(b));
            pool.set(a, m);
            cm.values(m, ex, ey, dt, n, vals);
            for (int e = 0; e < n; e++) vals[e] *= scale;
            prior(vals, origin.get(a), n, c);
            data[a] = vals;
            vals = null;
            for (int e : sel) lab[e] = a;
            touched[a] = true;
            touched[b] = true;
            gone[b] = a;
        }
        boolean[] keep = new boolean[k];
        for (int l = 0; l < k; l++) keep[l] = gone[l] < 0;
        return compact(keep, pool, origin, data, lab, n);
    }

    /**
     * Drops the labels l with {@code keep[l]} false: from the pool, the origins (in place) and the
     * data terms, and renumbers the events' labels in order; an event of a dropped label becomes
     * noise (−1). Returns the data terms of the labels kept (the same array when all are kept).
     */
    private static float[][] compact(boolean[] keep, List<double[]> pool, List<Integer> origin, float[][] data, int[] lab, int n) {
        int k = pool.size();
        int[] remap = new int[k];
        int kept = 0;
        for (int l = 0; l < k; l++) remap[l] = keep[l] ? kept++ : -1;
        if (kept == k) return data;
        float[][] d2 = new float[kept][];
        for (int l = k - 1; l >= 0; l--) {
            if (keep[l]) {
                d2[remap[l]] = data[l];
            } else {
                pool.remove(l);
                origin.remove(l);
            }
        }
        for (int e = 0; e < n; e++) lab[e] = lab[e] < 0 ? -1 : remap[lab[e]];
        return d2;
    }

    /** The most split proposals per round. */
    private static final int MAX_SPLITS = 3;
    private int[] comp = new int[0];
    private float[] splitVals;

    private int findRoot(int e) {
        while (comp[e] != e) {
            comp[e] = comp[comp[e]];
            e = comp[e];
        }
        return e;
    }

    /**
     * Split proposals: the connected components of each cluster (graph edges between its members).
     * For each component of at least {@code minMembers} events other than its cluster's largest
     * (those its cluster explains worst first, by their mean value relative to the cluster's mean;
     * at most {@link #MAX_SPLITS}), a model is fitted to its events; it becomes a new label of those
     * events when it duplicates no pool model and relabelling the component lowers the energy (the
     * events' data gain exceeds one label cost; a component has no edge to the rest of its cluster,
     * so the smoothness term is unchanged). Only clusters {@code < kData} (those with data terms) are
     * split. Returns the new number of labels.
     */
    private int splitProposals(List<double[]> pool, List<Integer> origin, float[][] data, int n, int[] lab,
                               boolean[] free, double halfS, Config c, int minMembers, int k, int kData) {
        if (comp.length < n) comp = new int[n];
        for (int e = 0; e < n; e++) comp[e] = e;
        SpatioTemporalGraph gr = graph;
        for (int q = 0; q < gr.edges; q++) {
            int p = gr.a[q];
            int r = gr.b[q];
            if (lab[p] < 0 || lab[p] != lab[r]) continue;
            int rp = findRoot(p);
            int rr = findRoot(r);
            if (rp != rr) comp[rp] = rr;
        }
        int[] size = new int[n];
        for (int e = 0; e < n; e++) {
            if (lab[e] < 0) continue;
            int r = findRoot(e);
            comp[e] = r;
            size[r]++;
        }
        // each cluster's largest component
        int[] largest = new int[k];
        Arrays.fill(largest, -1);
        for (int e = 0; e < n; e++) {
            if (lab[e] < 0 || comp[e] != e) continue;
            int l = lab[e];
            if (largest[l] < 0 || size[e] > size[largest[l]]) largest[l] = e;
        }
        List<Integer> cand = new ArrayList<>();
        for (int e = 0; e < n; e++) {
            if (lab[e] < 0 || lab[e] >= kData || comp[e] != e || size[e] < minMembers || largest[lab[e]] == e) continue;
            cand.add(e);
        }
        // worst explained first: a component's mean value under its cluster relative to the
        // cluster's mean (a dot of the background that its model explains scores about 1)
        double[] clMean = memberMeans(data, lab, n, k);
        double[] cpSum = new double[n];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) cpSum[comp[e]] += data[lab[e]][e];
        double[] ratio = new double[n];
        for (int r : cand) {
            double mean = clMean[lab[r]];
            ratio[r] = mean > 0 ? cpSum[r] / size[r] / mean : 1;
        }
        cand.sort((p, q) -> Double.compare(ratio[p], ratio[q]));
        int k0 = k;
        for (int j = 0; j < Math.min(MAX_SPLITS, cand.size()); j++) {
            int root = cand.get(j);
            int cnt = 0;
            for (int e = 0; e < n; e++) if (lab[e] >= 0 && lab[e] < k0 && comp[e] == root) idx[cnt++] = e;
            if (cnt < minMembers) continue;
            int[] sel = Arrays.copyOf(idx, cnt);
            int fitN = thin(idx, cnt);
            int[] fitSel = Arrays.copyOf(idx, fitN);
            double[] m = start(pool, fitSel, fitN, halfS);
            cm.fit(m, free, ex, ey, dt, fitSel, fitN, halfS, 20);
            if (duplicate(pool, m, halfS, c.mergePx)) continue;
            // the energy change of relabelling the component: its data gain under the new model
            // (read from the IWE of all events, as every data term) less one label cost
            if (splitVals == null || splitVals.length < n) splitVals = new float[n];
            cm.values(m, ex, ey, dt, n, splitVals, sel, cnt);
            double gain = 0;
            for (int e : sel) gain += splitVals[e] * scale - data[lab[e]][e];
            if (gain < c.labelCost * n) continue;
            for (int e : sel) lab[e] = k;
            pool.add(m);
            origin.add(-1);
            k++;
        }
        return k;
    }

    /**
     * Thins {@code idx[0, cnt)} in place to an even subsample of at most {@link #MAX_FIT} entries
     * (every stride-th, in order; what a fit runs on); returns how many are left.
     */
    static int thin(int[] idx, int cnt) {
        if (cnt <= MAX_FIT) return cnt;
        int stride = (cnt + MAX_FIT - 1) / MAX_FIT;
        int m = 0;
        for (int j = 0; j < cnt; j += stride) idx[m++] = idx[j];
        return m;
    }

    /** Each label's mean data value over its members (0 for a label without any). */
    private static double[] memberMeans(float[][] data, int[] lab, int n, int k) {
        double[] mean = new double[k];
        int[] num = new int[k];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) { mean[lab[e]] += data[lab[e]][e]; num[lab[e]]++; }
        for (int l = 0; l < k; l++) mean[l] = num[l] > 0 ? mean[l] / num[l] : 0;
        return mean;
    }

    /** The members of label l into {@link #idx}; returns their count. */
    private int members(int[] lab, int n, int l) {
        int cnt = 0;
        for (int e = 0; e < n; e++) if (lab[e] == l) idx[cnt++] = e;
        return cnt;
    }

    /**
     * The best starting model for a fit to {@code sel} (null: all events): the best of the pool's
     * models and a coarse grid of translations from rest, by a binned contrast.
     */
    private double[] start(List<double[]> pool, int[] sel, int count, double halfS) {
        return cm.coarseSearch(pool, ex, ey, dt, sel, count, halfS, coarseReachPx, GAIN_MARGIN);
    }

    /**
     * Merges models whose flows differ by less than {@code mergePx} over the window at the sensor's
     * corners and centre; the earlier model (warm starts come first) absorbs the later one's members.
     */
    private void mergePool(List<double[]> pool, List<Integer> origin, int[] lab, double halfS, double mergePx) {
        for (int i = 0; i < pool.size(); i++) {
            for (int j = pool.size() - 1; j > i; j--) {
                double worst = flowDistance(pool.get(i), pool.get(j), halfS);
                if (worst < mergePx) {
                    pool.remove(j);
                    origin.remove(j);
                    if (lab != null) {
                        for (int e = 0; e < lab.length; e++) {
                            if (lab[e] == j) lab[e] = i;
                            else if (lab[e] > j) lab[e]--;
                        }
                    }
                }
            }
        }
    }

    /** True when m's flow is within mergePx over the window of a pool model's, at the centre and corners. */
    private boolean duplicate(List<double[]> pool, double[] m, double halfS, double mergePx) {
        for (double[] q : pool) if (flowDistance(q, m, halfS) < mergePx) return true;
        return false;
    }

    private static final double[][] PROBE = {{0.5, 0.5}, {0, 0}, {1, 0}, {0, 1}, {1, 1}};

    /** The largest difference (px over the window) of two models' flows at the sensor's centre and corners. */
    private double flowDistance(double[] a, double[] b, double halfS) {
        double[] fa = new double[2];
        double[] fb = new double[2];
        double worst = 0;
        for (double[] p : PROBE) {
            cm.flow(a, p[0] * (width - 1), p[1] * (height - 1), fa);
            cm.flow(b, p[0] * (width - 1), p[1] * (height - 1), fb);
            worst = Math.max(worst, Math.hypot(fa[0] - fb[0], fa[1] - fb[1]) * 2 * halfS);
        }
        return worst;
    }

    private static void assignBest(float[][] data, int k, int n, double noise, int[] lab) {
        for (int e = 0; e < n; e++) {
            int best = -1;
            double bv = noise;
            for (int l = 0; l < k; l++) if (data[l][e] > bv) { bv = data[l][e]; best = l; }
            lab[e] = best;
        }
    }

    /** Cost of label l (−1: noise) for event e. */
    private static double cost(float[][] data, double noise, int l, int e) {
        return l < 0 ? -noise : -data[l][e];
    }

    /**
     * One α-expansion sweep over the noise label and every model. A label that no event prefers by
     * its data cost alone is not expanded (it could only win through the smoothness term): this
     * skips the expansions of labels that explain nothing better, such as noise on a clean stream.
     */
    private void expandAll(float[][] data, int k, int n, Config c, int[] lab) {
        for (int alpha = -1; alpha < k; alpha++) {
            if (preferredBySome(data, n, c.noiseLevel, lab, alpha)) expand(data, n, c, lab, alpha);
        }
    }

    private static boolean preferredBySome(float[][] data, int n, double noise, int[] lab, int alpha) {
        for (int e = 0; e < n; e++) {
            if (lab[e] != alpha && cost(data, noise, alpha, e) < cost(data, noise, lab[e], e)) return true;
        }
        return false;
    }

    /** Per event, the sum of its graph edges' weights (the most smoothness a change of its label can save). */
    private float[] degree = new float[0];
    /** Per event, its node in the current expansion's graph, or −1 when its label is fixed. */
    private int[] node = new int[0];
    private int[] eventOf = new int[0];

    private void degrees(int n) {
        if (degree.length < n) {
            degree = new float[n];
            node = new int[n];
            eventOf = new int[n];
        }
        Arrays.fill(degree, 0, n, 0f);
        SpatioTemporalGraph gr = graph;
        for (int q = 0; q < gr.edges; q++) {
            degree[gr.a[q]] += gr.weight[q];
            degree[gr.b[q]] += gr.weight[q];
        }
    }

    /**
     * One expansion of α; true when a label changed. Only the events that could take α are nodes
     * of the cut: an event already labelled α, or one whose data cost would rise under α by more
     * than its edges' total weight (the most smoothness it could save), keeps its label in the
     * expansion's optimum (taking α back out of any labelling lowers its energy), so it is fixed
     * and its edges to the free events become their unary terms. The minimum is the same as over
     * all events; the cut is over the few events near α's region instead of the whole window.
     */
    private boolean expand(float[][] data, int n, Config c, int[] lab, int alpha) {
        double noise = c.noiseLevel;
        int m = 0;
        for (int e = 0; e < n; e++) {
            int l = lab[e];
            if (l == alpha || cost(data, noise, alpha, e) - cost(data, noise, l, e) > degree[e]) {
                node[e] = -1;
                continue;
            }
            node[e] = m;
            eventOf[m++] = e;
        }
        if (m == 0) return false;
        MaxFlow g = flow;
        g.reset(m);
        for (int i = 0; i < m; i++) {
            int e = eventOf[i];
            // cost 0: keep the label; cost 1: take α; both shifted by +1 to be ≥ 0
            double keep = 1 + cost(data, noise, lab[e], e);
            double take = 1 + cost(data, noise, alpha, e);
            g.addTerminal(i, take, keep);
        }
        SpatioTemporalGraph gr = graph;
        for (int k = 0; k < gr.edges; k++) {
            int p = gr.a[k];
            int q = gr.b[k];
            int np = node[p];
            int nq = node[q];
            if (np < 0 && nq < 0) continue;
            double wgt = gr.weight[k];
            int lp = lab[p];
            int lq = lab[q];
            double a00 = lp != lq ? wgt : 0;
            double a01 = lp != alpha ? wgt : 0;
            double a10 = alpha != lq ? wgt : 0;
            if (nq < 0) {
                // q keeps its label: p pays a00 keeping, a10 taking α
                g.addTerminal(np, a10, a00);
                continue;
            }
            if (np < 0) {
                g.addTerminal(nq, a01, a00);
                continue;
            }
            // E = A + (C - A) x_p + (D - C) x_q + (B + C - A - D)(1 - x_p) x_q, with D = 0
            double cp = a10 - a00;
            if (cp > 0) g.addTerminal(np, cp, 0);
            else g.addTerminal(np, 0, -cp);
            g.addTerminal(nq, 0, a10);
            double pq = a01 + a10 - a00;
            if (pq > 0) g.addEdge(np, nq, pq, 0);
        }
        g.solve();
        boolean changed = false;
        for (int i = 0; i < m; i++) {
            if (g.inSinkSet(i)) {
                lab[eventOf[i]] = alpha;
                changed = true;
            }
        }
        return changed;
    }

    /**
     * The label cost: a cluster is kept when it has at least {@code minMembers} members and they
     * gain at least h over their best other label (among those kept so far, and noise); dropped
     * clusters' members go to that label. Clusters are tested from the smallest.
     */
    private static boolean[] labelCost(float[][] data, int k, int n, Config c, int[] lab, int minMembers) {
        boolean[] keep = new boolean[k];
        Arrays.fill(keep, true);
        int[] count = new int[k];
        for (int e = 0; e < n; e++) if (lab[e] >= 0) count[lab[e]]++;
        Integer[] order = new Integer[k];
        for (int l = 0; l < k; l++) order[l] = l;
        Arrays.sort(order, (p, q) -> Integer.compare(count[p], count[q]));
        for (int l : order) {
            double gain = 0;
            for (int e = 0; e < n; e++) {
                if (lab[e] != l) continue;
                gain += data[l][e] - bestOther(data, k, keep, l, e, c.noiseLevel);
            }
            if (count[l] < minMembers || gain < c.labelCost * n) {
                keep[l] = false;
                for (int e = 0; e < n; e++) {
                    if (lab[e] != l) continue;
                    int best = -1;
                    double bv = c.noiseLevel;
                    for (int m = 0; m < k; m++) if (keep[m] && data[m][e] > bv) { bv = data[m][e]; best = m; }
                    lab[e] = best;
                }
            }
        }
        return keep;
    }

    private static double bestOther(float[][] data, int k, boolean[] keep, int l, int e, double noise) {
        double bv = noise;
        for (int m = 0; m < k; m++) if (m != l && keep[m] && data[m][e] > bv) bv = data[m][e];
        return bv;
    }
}
