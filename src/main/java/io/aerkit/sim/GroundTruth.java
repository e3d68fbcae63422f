package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Ground truth loaded from a JSON file written by {@link GroundTruthWriter} ({@code aerkit simulate
 * --truth}), offering the same queries as the live scenes: {@link EdgeTruth}, {@link MotionTruth},
 * {@link VertexTruth}, {@link MarkerTruth}, plus per-event labels. Between samples positions are
 * interpolated linearly (for the default 1 ms interval the error is far below 0.01 px); across a
 * wrap-around of a periodic scene (the sample's centre jumps against its velocity) the earlier
 * sample is used instead. A query the scene has no truth for throws IllegalStateException.
 */
public final class GroundTruth implements EdgeTruth, MotionTruth, VertexTruth, MarkerTruth {
    private final String source;
    private final String scene;
    private final SensorGeometry geometry;
    private final long durationUs;
    private final long intervalUs;
    private final long events;
    private final Map<String, String> sceneParams;
    private final Map<String, String> simParams;
    private final long[] t;
    private final double[][] motion;
    private final int[][] edgeIds;
    private final double[][] edges;
    private final double[][] vertices;
    private final double[][] markerCorners;
    private final boolean[] markerVisible;
    private final double[][] objectCorners;
    private final boolean[] continuous;
    private final String dictionary;
    private final int markerId;
    private final byte[] labels;

    private GroundTruth(Map<String, Object> m, String source) {
        this.source = source;
        if (!GroundTruthWriter.FORMAT.equals(m.get("format"))) {
            throw new IllegalArgumentException(source + ": not an aerkit ground-truth file (format member is " + m.get("format") + ")");
        }
        scene = (String) need(m, "scene");
        Map<String, Object> g = map(need(m, "geometry"));
        geometry = new SensorGeometry(num(g.get("width")).intValue(), num(g.get("height")).intValue(), (String) g.get("camera"));
        durationUs = num(need(m, "durationUs")).longValue();
        intervalUs = num(need(m, "sampleIntervalUs")).longValue();
        events = m.containsKey("events") ? num(m.get("events")).longValue() : -1;
        sceneParams = strings(m.get("sceneParameters"));
        simParams = strings(m.get("simulatorParameters"));
        List<Object> samples = list(need(m, "samples"));
        int n = samples.size();
        if (n == 0) throw new IllegalArgumentException(source + ": no samples");
        t = new long[n];
        motion = new double[n][];
        edgeIds = new int[n][];
        edges = new double[n][];
        vertices = new double[n][];
        markerCorners = new double[n][];
        markerVisible = new boolean[n];
        objectCorners = new double[n][];
        for (int k = 0; k < n; k++) {
            Map<String, Object> s = map(samples.get(k));
            t[k] = num(need(s, "tUs")).longValue();
            if (k > 0 && t[k] <= t[k - 1]) throw new IllegalArgumentException(source + ": sample " + k + " is not after the previous one");
            if (s.get("motion") != null) {
                Map<String, Object> mo = map(s.get("motion"));
                motion[k] = new double[]{num(mo.get("angleDeg")), num(mo.get("centreX")), num(mo.get("centreY")),
                        num(mo.get("omegaDegPerS")), num(mo.get("vxPxPerS")), num(mo.get("vyPxPerS"))};
            }
            if (s.get("edges") != null) {
                List<Object> es = list(s.get("edges"));
                edgeIds[k] = new int[es.size()];
                edges[k] = new double[4 * es.size()];
                for (int j = 0; j < es.size(); j++) {
                    List<Object> e = list(es.get(j));
                    edgeIds[k][j] = num(e.get(0)).intValue();
                    for (int c = 0; c < 4; c++) edges[k][4 * j + c] = num(e.get(c + 1));
                }
            }
            if (s.get("vertices") != null) vertices[k] = points(s.get("vertices"));
            if (s.get("marker") != null) {
                Map<String, Object> mk = map(s.get("marker"));
                markerCorners[k] = points(mk.get("corners"));
                markerVisible[k] = Boolean.TRUE.equals(mk.get("fullyVisible"));
            }
            if (s.get("object") != null) objectCorners[k] = points(map(s.get("object")).get("corners"));
        }
        continuous = new boolean[n];
        for (int k = 0; k + 1 < n; k++) {
            continuous[k] = true;
            if (motion[k] != null && motion[k + 1] != null) {
                double dt = (t[k + 1] - t[k]) * 1e-6;
                double ex = motion[k + 1][1] - motion[k][1] - motion[k][4] * dt;
                double ey = motion[k + 1][2] - motion[k][2] - motion[k][5] * dt;
                continuous[k] = Math.hypot(ex, ey) <= 1.0;
            }
        }
        if (m.get("marker") != null) {
            Map<String, Object> mk = map(m.get("marker"));
            dictionary = (String) mk.get("dictionary");
            markerId = num(mk.get("id")).intValue();
        } else {
            dictionary = null;
            markerId = -1;
        }
        labels = m.get("labels") != null ? expand(list(map(m.get("labels")).get("runs"))) : null;
    }

    /** Reads a truth file; errors name the file, and for a JSON syntax error Jackson's line and column. */
    public static GroundTruth read(Path path) throws IOException {
        Object v = io.aerkit.io.Json.read(path);
        if (!(v instanceof Map)) throw new IllegalArgumentException(path + ": the ground truth must be a JSON object");
        try {
            return new GroundTruth(map(v), path.toString());
        } catch (ClassCastException | NullPointerException | IndexOutOfBoundsException e) {
            throw new IllegalArgumentException(path + ": malformed ground truth (" + e.getMessage() + ")", e);
        }
    }

    public String scene() { return scene; }
    public SensorGeometry geometry() { return geometry; }
    public long durationUs() { return durationUs; }
    public long sampleIntervalUs() { return intervalUs; }
    /** Events the simulator emitted, or −1 when not recorded. */
    public long events() { return events; }
    public Map<String, String> sceneParameters() { return sceneParams; }
    public Map<String, String> simulatorParameters() { return simParams; }
    public int sampleCount() { return t.length; }
    public long sampleTimeUs(int k) { return t[k]; }
    public boolean hasEdges() { return edges[0] != null; }
    public boolean hasMotion() { return motion[0] != null; }
    public boolean hasVertices() { return vertices[0] != null; }
    public boolean hasMarker() { return dictionary != null; }
    public boolean hasLabels() { return labels != null; }

    /** Index k of the sample interval [t[k], t[k+1]) holding {@code tUs} (clamped to the ends). */
    private int interval(double tUs) {
        int k = Arrays.binarySearch(t, (long) Math.floor(tUs));
        if (k < 0) k = -k - 2;
        return Math.max(0, Math.min(t.length - 2 < 0 ? 0 : t.length - 2, k));
    }

    /**
     * Values at {@code tUs} from sample k and k+1: linear interpolation, or across a wrap-around the
     * earlier sample moved on at its velocity (exact up to the unknown instant of the jump, which
     * periodic scenes make only while the moving shapes are wholly outside the sensor).
     */
    private double[] lerp(double[][] a, int k, double tUs, String what, boolean points) {
        if (a[k] == null) throw new IllegalStateException(source + " (scene " + scene + ") has no " + what);
        double[] out = a[k].clone();
        if (k + 1 >= a.length) return out;
        if (tUs >= t[k + 1]) return a[k + 1].clone();
        if (tUs <= t[k]) return out;
        if (!continuous[k]) {
            if (points) {
                double dt = (tUs - t[k]) * 1e-6;
                for (int i = 0; i + 1 < out.length; i += 2) {
                    out[i] += motion[k][4] * dt;
                    out[i + 1] += motion[k][5] * dt;
                }
            }
            return out;
        }
        double w = (tUs - t[k]) / (t[k + 1] - t[k]);
        for (int i = 0; i < out.length; i++) out[i] = a[k][i] + w * (a[k + 1][i] - a[k][i]);
        return out;
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        int k = interval(tUs);
        double[] v = lerp(motion, k, tUs, "motion", false);
        if (!continuous[k] && tUs > t[k] && tUs < t[k + 1]) {
            v[1] += v[4] * (tUs - t[k]) * 1e-6;
            v[2] += v[5] * (tUs - t[k]) * 1e-6;
        }
        return new RigidMotion(Math.toRadians(v[0]), v[1], v[2], Math.toRadians(v[3]), v[4], v[5]);
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) {
        int k = interval(tUs);
        double[] v = lerp(edges, k, tUs, "edges", true);
        List<TrueSegment> l = new ArrayList<>(edgeIds[k].length);
        for (int j = 0; j < edgeIds[k].length; j++) l.add(new TrueSegment(edgeIds[k][j], v[4 * j], v[4 * j + 1], v[4 * j + 2], v[4 * j + 3]));
        return l;
    }

    @Override
    public int vertexCount() {
        if (vertices[0] == null) throw new IllegalStateException(source + " (scene " + scene + ") has no vertices");
        return vertices[0].length / 2;
    }

    @Override
    public double[] verticesAt(double tUs) {
        int k = interval(tUs);
        return lerp(vertices, k, tUs, "vertices", true);
    }

    @Override
    public String dictionary() {
        if (dictionary == null) throw new IllegalStateException(source + " (scene " + scene + ") has no marker");
        return dictionary;
    }

    @Override
    public int markerId() { dictionary(); return markerId; }

    @Override
    public double[] cornersAt(double tUs) {
        int k = interval(tUs);
        return lerp(markerCorners, k, tUs, "marker", true);
    }

    /** The sample at or before {@code tUs} decides (visibility changes are quantised to the interval). */
    @Override
    public boolean fullyVisibleAt(double tUs) {
        dictionary();
        int k = interval(tUs);
        return k + 1 < t.length && tUs >= t[k + 1] ? markerVisible[k + 1] : markerVisible[k];
    }

    /** The independent object's corners (x0, y0, ... x3, y3) at {@code tUs}. */
    public double[] objectCornersAt(double tUs) {
        int k = interval(tUs);
        return lerp(objectCorners, k, tUs, "object", true);
    }

    /** Label of event number {@code eventIndex} (0-based, in stream order). */
    public int label(long eventIndex) {
        if (labels == null) throw new IllegalStateException(source + " (scene " + scene + ") has no labels");
        if (eventIndex < 0 || eventIndex >= labels.length) {
            throw new IndexOutOfBoundsException(source + ": event " + eventIndex + " outside the " + labels.length + " labelled events");
        }
        return labels[(int) eventIndex];
    }

    /** Number of labelled events (0 without labels). */
    public int labelCount() { return labels == null ? 0 : labels.length; }

    private byte[] expand(List<Object> runs) {
        long total = 0;
        for (int k = 1; k < runs.size(); k += 2) total += num(runs.get(k)).longValue();
        if (total > Integer.MAX_VALUE - 8) throw new IllegalArgumentException(source + ": too many labelled events");
        byte[] out = new byte[(int) total];
        int o = 0;
        for (int k = 0; k + 1 < runs.size(); k += 2) {
            byte v = (byte) num(runs.get(k)).intValue();
            int c = num(runs.get(k + 1)).intValue();
            Arrays.fill(out, o, o + c, v);
            o += c;
        }
        return out;
    }

    private Object need(Map<String, Object> m, String key) {
        Object v = m.get(key);
        if (v == null) throw new IllegalArgumentException(source + ": missing member \"" + key + "\"");
        return v;
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> map(Object o) { return (Map<String, Object>) o; }

    @SuppressWarnings("unchecked")
    private static List<Object> list(Object o) { return (List<Object>) o; }

    private static Double num(Object o) { return ((Number) o).doubleValue(); }

    private static double[] points(Object o) {
        List<Object> ps = list(o);
        double[] out = new double[2 * ps.size()];
        for (int i = 0; i < ps.size(); i++) {
            List<Object> p = list(ps.get(i));
            out[2 * i] = num(p.get(0));
            out[2 * i + 1] = num(p.get(1));
        }
        return out;
    }

    private static Map<String, String> strings(Object o) {
        Map<String, String> r = new LinkedHashMap<>();
        if (o != null) for (Map.Entry<String, Object> e : map(o).entrySet()) r.put(e.getKey(), String.valueOf(e.getValue()));
        return r;
    }
}
