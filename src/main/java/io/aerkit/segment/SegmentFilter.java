package io.aerkit.segment;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * {@code segment}: motion segmentation of independently moving objects by spatio-temporal graph
 * cuts (EMSGC, Zhou et al. 2021; {@link MotionSegmenter}); docs/segmentation.md. An analyser: every
 * event on the sensor passes unchanged; the events are cut into windows of {@code windowEvents}
 * events, none longer than {@code windowUs} of stream time (a slow stream, such as a DVS128
 * recording of one object, gets windows of that length), and each window publishes the
 * label of every event ({@link SegmentLabels}, labels.csv), the window ({@link SegmentWindow},
 * windows.csv) and each cluster's motion ({@link SegmentModels}, models.csv). Clusters keep their
 * ids from one window to the next: the previous window's models start the next one's.
 *
 * <p>The last, partial window is segmented at {@link #finish}, together with the events just before
 * it (the end of the previous window, up to a full window's events and length in all): only its
 * own events are labelled, but the models are fitted and the labels chosen with up to a full
 * window's evidence. A recording's tail of a few ms holds too little motion for contrast maximisation to
 * tell the clusters apart (their flows differ by less than a pixel over it), and segmented alone it
 * came out as one cluster. Parameters take effect at the next window.
 */
public final class SegmentFilter extends AbstractEventFilter {
    private static final MotionSegmenter.Config DEFAULTS = new MotionSegmenter.Config();
    private static final int MAX_WINDOW = 1 << 20;

    private final IntParam windowEvents = params.intParam("windowEvents", 15_000, 100, MAX_WINDOW, "",
            "Events per window at most (a window closes at windowEvents events or windowUs of stream time, whichever comes first)");
    private final LongParam windowUs = params.longParam("windowUs", 100_000, 0, 10_000_000, "µs",
            "Longest window in stream time (a slow stream gets windows of this length); 0: windows of windowEvents events only");
    private final ChoiceParam model = params.choiceParam("model", "translation", List.of("translation", "similarity"),
            "Motion model per cluster: 2-D translation flow, or translation with rotation and scale about the centre");
    private final DoubleParam lambda = params.doubleParam("lambda", DEFAULTS.lambda, 0, 100, "",
            "Potts smoothness weight per graph edge (data costs lie in [-1, 0])");
    private final DoubleParam labelCost = params.doubleParam("labelCost", DEFAULTS.labelCost, 0, 1, "per event",
            "Cost of each cluster used: a cluster whose events gain less than this over their next best labels is dropped");
    private final DoubleParam noiseLevel = params.doubleParam("noiseLevel", DEFAULTS.noiseLevel, 0, 1, "",
            "Normalised IWE value below which an event is cheaper as noise (label -1)");
    private final ChoiceParam graph = params.choiceParam("graph", "neighbours", List.of("neighbours", "delaunay"),
            "Spatial edges: nearest active pixels in four directions (fast), or JTS's Delaunay triangulation");

    private MotionSegmenter segmenter;
    private long[] bt = new long[0];
    private short[] bx = new short[0];
    private short[] by = new short[0];
    private int count;
    private long window;
    private long nextId;
    private final List<double[]> warm = new ArrayList<>();
    private long[] warmIds = new long[0];
    /** Each warm model's share of the previous window's events (its cluster's members / the window's events). */
    private double[] warmShare = new double[0];
    /** The previous window's middle time (µs), the time of its events' silhouettes. */
    private long prevMid;
    /** The depth order over the warm models (k·k; MotionSegmenter.Previous.order); empty: none. */
    private byte[] order = new byte[0];
    /**
     * The previous window's events (at most windowEvents: all of a full window's), the context of a
     * partial last window and the priors' evidence (the footprint, the silhouettes), with their
     * labels (warm model l, −1 noise, −2 − l for a member that is not its silhouette's evidence).
     */
    private long[] pt = new long[0];
    private short[] px = new short[0];
    private short[] py = new short[0];
    private int[] pl = new int[0];
    /** How many of the previous window's events are kept (0 before the first window: no priors). */
    private int prevCount;

    public SegmentFilter() {
        super("segment", "Motion segmentation of independently moving objects (EMSGC-style graph cuts over windows of events)");
        results.declare(SegmentLabels.KIND);
        results.declare(SegmentWindow.KIND);
        results.declare(SegmentModels.KIND);
    }

    /** Blobs moving different ways over a sparse background: several clusters per window, two windows in the suite's 150 ms. */
    @Override
    public String exampleScene() { return "scattered-blobs"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        segmenter = new MotionSegmenter(g.width(), g.height());
        reset();
    }

    @Override
    public void reset() {
        count = 0;
        window = 0;
        nextId = 1;
        warm.clear();
        warmIds = new long[0];
        warmShare = new double[0];
        prevMid = 0;
        order = new byte[0];
        prevCount = 0;
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        int n = in.size();
        byte[] keep = keepMask(n);
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        int w = geometry().width();
        int h = geometry().height();
        long span = windowUs.get();
        int per = windowEvents.get();
        int outside = 0;
        for (int k = 0, j = in.offset(); k < n; k++, j++) {
            int x = xs[j];
            int y = ys[j];
            if (x < 0 || y < 0 || x >= w || y >= h) {
                keep[k] = 0;
                outside++;
                continue;
            }
            keep[k] = 1;
            if (span > 0 && count > 0 && t[j] - bt[0] >= span) segmentWindow();
            if (count == bt.length) grow();
            bt[count] = t[j];
            bx[count] = (short) x;
            by[count] = (short) y;
            count++;
            if (count >= per || count >= MAX_WINDOW) segmentWindow();
        }
        drops.add("outside_sensor", outside);
        return outside == 0 ? in : select(in, keep);
    }

    @Override
    public void finish() {
        if (count == 0) return;
        // the context: the previous window's latest events, as many as make up a full window of
        // events, none older than windowUs before the last event
        int per = windowEvents.get();
        long span = windowUs.get();
        int ctx = Math.min(prevCount, Math.max(0, per - count));
        long tEnd = bt[count - 1];
        if (span > 0) while (ctx > 0 && tEnd - pt[prevCount - ctx] >= span) ctx--;
        if (ctx == 0) {
            segmentWindow();
            return;
        }
        while (bt.length < count + ctx) grow();
        // the window's own events after the context
        System.arraycopy(bt, 0, bt, ctx, count);
        System.arraycopy(bx, 0, bx, ctx, count);
        System.arraycopy(by, 0, by, ctx, count);
        System.arraycopy(pt, prevCount - ctx, bt, 0, ctx);
        System.arraycopy(px, prevCount - ctx, bx, 0, ctx);
        System.arraycopy(py, prevCount - ctx, by, 0, ctx);
        count += ctx;
        segmentWindow(ctx);
    }

    /** Room for n events of context (the arrays' contents are not kept). */
    private void ensureContext(int n) {
        if (pt.length >= n) return;
        pt = new long[n];
        px = new short[n];
        py = new short[n];
        pl = new int[n];
    }

    private void grow() {
        int c = Math.max(1024, Math.min(MAX_WINDOW, bt.length * 2));
        bt = Arrays.copyOf(bt, c);
        bx = Arrays.copyOf(bx, c);
        by = Arrays.copyOf(by, c);
    }

    private MotionSegmenter.Config config() {
        MotionSegmenter.Config c = new MotionSegmenter.Config();
        c.similarity = model.get().equals("similarity");
        c.delaunay = graph.get().equals("delaunay");
        c.lambda = lambda.get();
        c.labelCost = labelCost.get();
        c.noiseLevel = noiseLevel.get();
        return c;
    }

    private void segmentWindow() {
        segmentWindow(0);
    }

    /**
     * Segments the buffered events; the first {@code ctx} of them are context (the previous
     * window's, for the last window): they take part in the fits and the cuts, but only the
     * events after them are the window's, labelled and counted.
     */
    private void segmentWindow(int ctx) {
        int n = count;
        MotionSegmenter.Previous prev = null;
        if (prevCount > 0) {
            prev = new MotionSegmenter.Previous();
            prev.xs = px;
            prev.ys = py;
            prev.ts = pt;
            prev.labels = pl;
            prev.n = prevCount;
            prev.tMid = prevMid;
            prev.share = warmShare;
            prev.order = order.length == warm.size() * warm.size() ? order : null;
        }
        MotionSegmenter.Output o = segmenter.segment(bx, by, bt, n, warm, prev, config());
        int k = o.models.size();
        // the clusters with members among the window's own events (all of them without context)
        int[] members = new int[k];
        for (int e = ctx; e < n; e++) if (o.labels[e] >= 0) members[o.labels[e]]++;
        int[] slot = new int[k];
        int kk = 0;
        for (int l = 0; l < k; l++) slot[l] = ctx == 0 || members[l] > 0 ? kk++ : -1;
        long[] ids = new long[k];
        for (int l = 0; l < k; l++) {
            int from = o.origin.get(l);
            ids[l] = from >= 0 ? warmIds[from] : slot[l] >= 0 ? nextId++ : -1;
        }
        long tEnd = bt[n - 1];
        int own = n - ctx;
        if (results.hasListeners(SegmentLabels.KIND)) {
            int[] labels = new int[own];
            for (int e = ctx; e < n; e++) labels[e - ctx] = o.labels[e] < 0 ? -1 : (int) ids[o.labels[e]];
            results.publish(SegmentLabels.KIND, new SegmentLabels(window, tEnd, Arrays.copyOfRange(bt, ctx, n),
                    Arrays.copyOfRange(bx, ctx, n), Arrays.copyOfRange(by, ctx, n), labels));
        }
        results.publish(SegmentWindow.KIND, new SegmentWindow(window, bt[ctx], tEnd, own, kk));
        if (results.hasListeners(SegmentModels.KIND)) {
            double[] sums = new double[2 * k];
            for (int e = ctx; e < n; e++) {
                int l = o.labels[e];
                if (l < 0) continue;
                sums[2 * l] += bx[e];
                sums[2 * l + 1] += by[e];
            }
            long[] outIds = new long[kk];
            int[] outMembers = new int[kk];
            double[][] models = new double[kk][];
            double[] centroids = new double[2 * kk];
            for (int l = 0; l < k; l++) {
                int s = slot[l];
                if (s < 0) continue;
                outIds[s] = ids[l];
                outMembers[s] = members[l];
                models[s] = o.models.get(l).clone();
                centroids[2 * s] = sums[2 * l] / Math.max(1, members[l]);
                centroids[2 * s + 1] = sums[2 * l + 1] / Math.max(1, members[l]);
            }
            results.publish(SegmentModels.KIND, new SegmentModels(window, tEnd, outIds, models, outMembers, centroids));
        }
        // what the next window starts from: the clusters with members among this window's own
        // events (all of them without context), their shares of those events, their depth order,
        // and the window's labelled events (only the last window has context, but a filter fed on after finish() continues from it
        // as from any other window)
        warm.clear();
        long[] carriedIds = new long[kk];
        double[] share = new double[kk];
        for (int l = 0; l < k; l++) {
            int s = slot[l];
            if (s < 0) continue;
            warm.add(o.models.get(l).clone());
            carriedIds[s] = ids[l];
            share[s] = (double) members[l] / own;
        }
        // the depth order over this window's clusters, for those carried to the next
        byte[] next = new byte[kk * kk];
        if (o.order != null && o.order.length == k * k) {
            for (int a = 0; a < k; a++) {
                if (slot[a] < 0) continue;
                for (int b = 0; b < k; b++) if (b != a && slot[b] >= 0) next[slot[a] * kk + slot[b]] = o.order[a * k + b];
            }
        }
        order = next;
        warmIds = carriedIds;
        warmShare = share;
        // this window's latest events with their labels: the context of a last window that may
        // follow, and the next window's priors
        int keepN = Math.min(own, windowEvents.get());
        ensureContext(keepN);
        System.arraycopy(bt, n - keepN, pt, 0, keepN);
        System.arraycopy(bx, n - keepN, px, 0, keepN);
        System.arraycopy(by, n - keepN, py, 0, keepN);
        // a member that is not its silhouette's evidence (its cluster's model explains it poorly,
        // MotionSegmenter.Output.evidence) is kept as −2 − label
        for (int e = n - keepN, j = 0; e < n; e++, j++) {
            int l = o.labels[e] < 0 ? -1 : slot[o.labels[e]];
            pl[j] = l < 0 || o.evidence == null || o.evidence[e] ? l : -2 - l;
        }
        prevCount = keepN;
        prevMid = o.tMid;
        window++;
        count = 0;
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 4);
        out.i32(count).longs(bt, 0, count).shorts(bx, 0, count).shorts(by, 0, count);
        out.i64(window).i64(nextId).i32(warm.size());
        for (double[] m : warm) out.doubles(m);
        out.longs(warmIds);
        out.doubles(warmShare);
        out.i64(prevMid).bytes(order);
        out.i32(prevCount).longs(pt, 0, prevCount).shorts(px, 0, prevCount).shorts(py, 0, prevCount).ints(pl, 0, prevCount);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 4);
        int n = in.i32();
        while (bt.length < n) grow();
        in.longs(bt, 0, n);
        in.shorts(bx, 0, n);
        in.shorts(by, 0, n);
        count = n;
        window = in.i64();
        nextId = in.i64();
        int k = in.i32();
        warm.clear();
        for (int l = 0; l < k; l++) warm.add(in.doubleArray());
        warmIds = in.longArray();
        warmShare = in.doubleArray();
        prevMid = in.i64();
        order = in.byteArray();
        prevCount = in.i32();
        ensureContext(prevCount);
        in.longs(pt, 0, prevCount);
        in.shorts(px, 0, prevCount);
        in.shorts(py, 0, prevCount);
        in.ints(pl, 0, prevCount);
    }
}
