package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameters;

import java.io.IOException;
import java.io.Writer;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Writes a simulation's ground truth as JSON (format in docs/ground-truth.md): the scene, its and
 * the simulator's parameters, the truth sampled every {@code intervalUs} from 0 to the duration
 * inclusive, and per-event labels as runs. Call after the run, when the labels are complete; the
 * truth itself is analytic, so sampling afterwards is exact. One sample per line.
 */
public final class GroundTruthWriter {
    /** Format name in the file's "format" member. */
    public static final String FORMAT = "aerkit-ground-truth";
    public static final int VERSION = 1;

    private GroundTruthWriter() { }

    public static void write(Writer out, Simulator sim, long intervalUs) throws IOException {
        if (intervalUs <= 0) throw new IllegalArgumentException("truth interval must be > 0 µs, got " + intervalUs);
        Scene scene = sim.scene();
        SensorGeometry g = sim.geometry();
        StringBuilder b = new StringBuilder(1 << 12);
        b.append("{\n");
        b.append("  \"format\": \"").append(FORMAT).append("\",\n");
        b.append("  \"version\": ").append(VERSION).append(",\n");
        b.append("  \"scene\": ").append(str(scene.name())).append(",\n");
        b.append("  \"geometry\": {\"width\": ").append(g.width()).append(", \"height\": ").append(g.height())
                .append(", \"camera\": ").append(str(g.camera())).append("},\n");
        b.append("  \"coordinates\": \"pixel centres at integers, x right, y down; angles positive from +x towards +y\",\n");
        b.append("  \"durationUs\": ").append(sim.durationUs()).append(",\n");
        b.append("  \"events\": ").append(sim.model().emitted()).append(",\n");
        b.append("  \"sceneParameters\": ").append(params(scene.parameters())).append(",\n");
        b.append("  \"simulatorParameters\": ").append(params(sim.parameters())).append(",\n");
        if (scene instanceof MarkerTruth m) {
            b.append("  \"marker\": {\"dictionary\": ").append(str(m.dictionary())).append(", \"id\": ").append(m.markerId()).append("},\n");
        }
        EventLabels labels = sim.labels();
        if (labels != null) {
            b.append("  \"labels\": {\"meaning\": {\"0\": \"background\", \"1\": \"object\"}, \"events\": ").append(labels.size())
                    .append(", \"runs\": [");
            long[] runs = labels.runs();
            for (int k = 0; k < runs.length; k++) {
                if (k > 0) b.append(k % 2 == 0 ? ", " : ",");
                b.append(runs[k]);
            }
            b.append("]},\n");
        }
        b.append("  \"sampleIntervalUs\": ").append(intervalUs).append(",\n");
        b.append("  \"samples\": [\n");
        out.write(b.toString());
        long n = sim.durationUs() / intervalUs;
        for (long k = 0; k <= n; k++) {
            b.setLength(0);
            sample(b, scene, k * intervalUs);
            b.append(k < n ? ",\n" : "\n");
            out.write(b.toString());
        }
        out.write("  ]\n}\n");
    }

    private static void sample(StringBuilder b, Scene scene, long t) {
        b.append("    {\"tUs\": ").append(t);
        if (scene instanceof MotionTruth m) b.append(", \"motion\": ").append(motion(m.motionAt(t)));
        if (scene instanceof EdgeTruth e) {
            b.append(", \"edges\": [");
            List<TrueSegment> segs = e.edgesAt(t);
            for (int i = 0; i < segs.size(); i++) {
                TrueSegment s = segs.get(i);
                if (i > 0) b.append(", ");
                b.append('[').append(s.id()).append(", ").append(px(s.x0())).append(", ").append(px(s.y0())).append(", ")
                        .append(px(s.x1())).append(", ").append(px(s.y1())).append(']');
            }
            b.append(']');
        }
        if (scene instanceof VertexTruth v) b.append(", \"vertices\": ").append(points(v.verticesAt(t)));
        if (scene instanceof MarkerTruth m) {
            b.append(", \"marker\": {\"corners\": ").append(points(m.cornersAt(t))).append(", \"fullyVisible\": ")
                    .append(m.fullyVisibleAt(t)).append('}');
        }
        if (scene instanceof IndependentObjectScene o) {
            b.append(", \"object\": {\"corners\": ").append(points(o.objectCornersAt(t))).append('}');
            b.append(", \"background\": ").append(motion(o.backgroundMotionAt(t)));
        }
        if (scene instanceof CameraRotationScene c) {
            b.append(", \"camera\": {\"rollDeg\": ").append(deg(Math.toDegrees(c.cameraAngleRad(t))))
                    .append(", \"rollRateDegPerS\": ").append(deg(Math.toDegrees(c.cameraRateRadPerS(t)))).append('}');
        }
        b.append('}');
    }

    private static String motion(RigidMotion m) {
        return "{\"angleDeg\": " + deg(m.angleDeg()) + ", \"centreX\": " + px(m.txPx()) + ", \"centreY\": " + px(m.tyPx())
                + ", \"omegaDegPerS\": " + deg(m.omegaDegPerS()) + ", \"vxPxPerS\": " + px(m.vxPxPerS())
                + ", \"vyPxPerS\": " + px(m.vyPxPerS()) + "}";
    }

    private static String points(double[] xy) {
        StringBuilder b = new StringBuilder("[");
        for (int k = 0; k < xy.length; k += 2) {
            if (k > 0) b.append(", ");
            b.append('[').append(px(xy[k])).append(", ").append(px(xy[k + 1])).append(']');
        }
        return b.append(']').toString();
    }

    private static String params(Parameters p) {
        StringBuilder b = new StringBuilder("{");
        boolean first = true;
        for (Map.Entry<String, String> e : p.values().entrySet()) {
            if (!first) b.append(", ");
            first = false;
            b.append(str(e.getKey())).append(": ").append(str(e.getValue()));
        }
        return b.append('}').toString();
    }

    /** Pixel quantities to 1e-5 px: far below any detector's error. */
    private static String px(double v) { return trim(String.format(Locale.ROOT, "%.5f", v)); }

    private static String deg(double v) { return trim(String.format(Locale.ROOT, "%.6f", v)); }

    private static String trim(String s) {
        if (s.indexOf('.') < 0) return s;
        int e = s.length();
        while (s.charAt(e - 1) == '0') e--;
        if (s.charAt(e - 1) == '.') e--;
        String r = s.substring(0, e);
        return r.equals("-0") ? "0" : r;
    }

    private static String str(String s) {
        StringBuilder b = new StringBuilder("\"");
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"' || c == '\\') b.append('\\').append(c);
            else if (c < 0x20) b.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
            else b.append(c);
        }
        return b.append('"').toString();
    }
}
