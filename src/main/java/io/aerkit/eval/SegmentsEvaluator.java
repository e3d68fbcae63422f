package io.aerkit.eval;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.LongToIntFunction;

/**
 * Motion segmentation against per-event truth labels: for each window and each true object
 * (truth label ≥ 1) in it, the per-event IoU of the cluster that overlaps it best (noise, −1, is
 * never a cluster) and whether it is detected (IoU ≥ {@link #DETECTED}). Per-event measures: EMSGC's
 * published figures use bounding-box overlap (EED) and masks (EV-IMO), not these.
 *
 * <p>The i-th row of labels.csv is the i-th event of the stream the truth labels (the segment
 * filter first in its chain, nothing dropped before it): a row count that differs from the truth's
 * is an error naming both files.
 *
 * <p>Every object with an event in a window is scored by default, however few events it has there
 * (an object entering or leaving the sensor may have a handful). A least object size may be set,
 * as detection benchmarks leave out objects too small or too hidden to be found (KITTI's least box
 * height, MOT's least visibility): smaller (window, object) pairs are then not scored, but counted
 * ({@link #objectsBelowMinimum}) and reported.
 */
public final class SegmentsEvaluator {
    /** The IoU at which an object counts as detected. */
    public static final double DETECTED = 0.5;

    /** One labels.csv: window and label per event, in file order. */
    public record Labels(Path file, int[] window, int[] label, int size) {
        /** Reads labels.csv ({@code window,t_us,x,y,label}); errors name the file and line. */
        public static Labels read(Path file) throws IOException {
            int[] w = new int[1 << 16];
            int[] l = new int[1 << 16];
            int n = 0;
            try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
                String head = r.readLine();
                if (head == null || !head.trim().equals("window,t_us,x,y,label")) {
                    throw new IOException(file + ": line 1: expected the header window,t_us,x,y,label, found " + head);
                }
                String line;
                int lineNo = 1;
                while ((line = r.readLine()) != null) {
                    lineNo++;
                    if (line.isBlank()) continue;
                    String[] f = line.split(",", -1);
                    if (f.length != 5) throw new IOException(file + ": line " + lineNo + ": expected 5 fields, found " + f.length);
                    if (n == w.length) {
                        w = java.util.Arrays.copyOf(w, 2 * n);
                        l = java.util.Arrays.copyOf(l, 2 * n);
                    }
                    try {
                        w[n] = Integer.parseInt(f[0].trim());
                        l[n] = Integer.parseInt(f[4].trim());
                    } catch (NumberFormatException e) {
                        throw new IOException(file + ": line " + lineNo + ": not an integer window or label: " + line);
                    }
                    n++;
                }
            }
            return new Labels(file, w, l, n);
        }
    }

    /** One (window, object) score. */
    public record Score(int window, int object, int objectEvents, int bestCluster, double iou) {
        public boolean detected() { return iou >= DETECTED; }
    }

    private final List<Score> scores;
    private final int windows;
    private final int minObjectEvents;
    private final int belowMinimum;

    private SegmentsEvaluator(List<Score> scores, int windows, int minObjectEvents, int belowMinimum) {
        this.scores = scores;
        this.windows = windows;
        this.minObjectEvents = minObjectEvents;
        this.belowMinimum = belowMinimum;
    }

    /**
     * Scores {@code labels} against {@code truth} (label of event i, 0 background, ≥ 1 object);
     * {@code truthEvents} is how many events the truth labels.
     */
    public static SegmentsEvaluator score(Labels labels, LongToIntFunction truth, long truthEvents) {
        return score(labels, truth, truthEvents, 0);
    }

    /**
     * As {@link #score(Labels, LongToIntFunction, long)}, scoring only the (window, object) pairs
     * with at least {@code minObjectEvents} of the object's events in the window; the others are
     * counted in {@link #objectsBelowMinimum}.
     */
    public static SegmentsEvaluator score(Labels labels, LongToIntFunction truth, long truthEvents, int minObjectEvents) {
        if (minObjectEvents < 0) throw new IllegalArgumentException("the least object size must be 0 or more events, got " + minObjectEvents);
        if (labels.size() != truthEvents) {
            throw new IllegalArgumentException(labels.file() + " has " + labels.size() + " labelled events, the truth "
                    + truthEvents + ": score labels of the segment filter run first on the truth's own recording");
        }
        List<Score> out = new ArrayList<>();
        int windows = 0;
        int below = 0;
        int i = 0;
        int n = labels.size();
        while (i < n) {
            int win = labels.window()[i];
            int j = i;
            while (j < n && labels.window()[j] == win) j++;
            windows++;
            // counts: per object, per cluster, and their intersections
            Map<Integer, Integer> objCount = new TreeMap<>();
            Map<Integer, Integer> clusterCount = new LinkedHashMap<>();
            Map<Long, Integer> inter = new LinkedHashMap<>();
            for (int e = i; e < j; e++) {
                int o = truth.applyAsInt(e);
                int c = labels.label()[e];
                if (o >= 1) objCount.merge(o, 1, Integer::sum);
                if (c >= 0) clusterCount.merge(c, 1, Integer::sum);
                if (o >= 1 && c >= 0) inter.merge(((long) o << 32) | (c & 0xFFFFFFFFL), 1, Integer::sum);
            }
            for (Map.Entry<Integer, Integer> ob : objCount.entrySet()) {
                int o = ob.getKey();
                if (ob.getValue() < minObjectEvents) {
                    below++;
                    continue;
                }
                double best = 0;
                int bestC = -1;
                for (Map.Entry<Integer, Integer> cl : clusterCount.entrySet()) {
                    int c = cl.getKey();
                    int in = inter.getOrDefault(((long) o << 32) | (c & 0xFFFFFFFFL), 0);
                    double iou = in / (double) (ob.getValue() + cl.getValue() - in);
                    if (iou > best) { best = iou; bestC = c; }
                }
                out.add(new Score(win, o, ob.getValue(), bestC, best));
            }
            i = j;
        }
        return new SegmentsEvaluator(out, windows, minObjectEvents, below);
    }

    public List<Score> scores() { return scores; }

    public int windows() { return windows; }

    /** The least object size scored (events of the object in the window; 0: every object). */
    public int minObjectEvents() { return minObjectEvents; }

    /** How many (window, object) pairs had fewer than {@link #minObjectEvents} events and were not scored. */
    public int objectsBelowMinimum() { return belowMinimum; }

    /** Mean IoU over every (window, object) pair; NaN when no window has an object. */
    public double meanIou() {
        return scores.stream().mapToDouble(Score::iou).average().orElse(Double.NaN);
    }

    /** Fraction of (window, object) pairs detected (IoU ≥ 0.5); NaN without any. */
    public double detectionRate() {
        return scores.isEmpty() ? Double.NaN : scores.stream().filter(Score::detected).count() / (double) scores.size();
    }

    /** The summary and per-window scores as a map (for --json). */
    public Map<String, Object> report() {
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("windows", (long) windows);
        r.put("objects_scored", (long) scores.size());
        r.put("min_object_events", (long) minObjectEvents);
        r.put("objects_below_min", (long) belowMinimum);
        r.put("mean_iou", meanIou());
        r.put("detection_rate", detectionRate());
        r.put("detected_at_iou", DETECTED);
        r.put("measure", "per-event IoU of the best cluster with the true object events (EMSGC publishes bounding-box"
                + " overlap on EED and mask IoU on EV-IMO: not the same measure)");
        List<Object> per = new ArrayList<>();
        for (Score s : scores) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("window", (long) s.window());
            m.put("object", (long) s.object());
            m.put("object_events", (long) s.objectEvents());
            m.put("cluster", (long) s.bestCluster());
            m.put("iou", s.iou());
            m.put("detected", s.detected());
            per.add(m);
        }
        r.put("per_window", per);
        return r;
    }

    @Override
    public String toString() {
        String s = String.format(Locale.ROOT, "%d windows, %d objects scored: mean IoU %.3f, detection rate %.1f %% (IoU >= %.1f; per-event measures)",
                windows, scores.size(), meanIou(), 100 * detectionRate(), DETECTED);
        if (minObjectEvents > 0) {
            s += String.format(Locale.ROOT, "; %d (window, object) pairs of fewer than %d events not scored", belowMinimum, minObjectEvents);
        }
        return s;
    }
}
