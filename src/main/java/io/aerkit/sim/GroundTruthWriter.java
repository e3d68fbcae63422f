package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameters;

import com.fasterxml.jackson.core.JsonGenerator;
import io.aerkit.io.Json;

import java.io.IOException;
import java.io.Writer;
import java.util.Locale;
import java.util.Map;

/**
 * Writes a simulation's ground truth as JSON (format in docs/ground-truth.md): the scene, its and
 * the simulator's parameters, the truth sampled every {@code intervalUs} from 0 to the duration
 * inclusive, and per-event labels as runs. Call after the run, when the labels are complete; the
 * truth itself is analytic, so sampling afterwards is exact. One sample per line. Written with
 * Jackson's generator; pixel quantities to 1e-5 px and angles to 1e-6 degrees.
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
        // the root's members and the samples each on a line of their own, everything else inline
        try (JsonGenerator j = Json.generator(out, new Json.Layout(1, 2))) {
            j.writeStartObject();
            j.writeStringField("format", FORMAT);
            j.writeNumberField("version", VERSION);
            j.writeStringField("scene", scene.name());
            j.writeObjectFieldStart("geometry");
            j.writeNumberField("width", g.width());
            j.writeNumberField("height", g.height());
            j.writeStringField("camera", g.camera());
            j.writeEndObject();
            j.writeStringField("coordinates", "pixel centres at integers, x right, y down; angles positive from +x towards +y");
            j.writeNumberField("durationUs", sim.durationUs());
            j.writeNumberField("events", sim.model().emitted());
            params(j, "sceneParameters", scene.parameters());
            params(j, "simulatorParameters", sim.parameters());
            if (scene instanceof MarkerTruth m) {
                j.writeObjectFieldStart("marker");
                j.writeStringField("dictionary", m.dictionary());
                j.writeNumberField("id", m.markerId());
                j.writeEndObject();
            }
            EventLabels labels = sim.labels();
            if (labels != null) {
                j.writeObjectFieldStart("labels");
                j.writeObjectFieldStart("meaning");
                java.util.List<String> meanings = sim.scene().labelMeanings();
                for (int i = 0; i < meanings.size(); i++) j.writeStringField(Integer.toString(i), meanings.get(i));
                j.writeEndObject();
                j.writeNumberField("events", labels.size());
                j.writeFieldName("runs");
                long[] runs = labels.runs();
                j.writeArray(runs, 0, runs.length);
                j.writeEndObject();
            }
            j.writeNumberField("sampleIntervalUs", intervalUs);
            j.writeArrayFieldStart("samples");
            long n = sim.durationUs() / intervalUs;
            for (long k = 0; k <= n; k++) sample(j, scene, k * intervalUs);
            j.writeEndArray();
            j.writeEndObject();
        }
        out.write("\n");
        out.flush();
    }

    private static void sample(JsonGenerator j, Scene scene, long t) throws IOException {
        j.writeStartObject();
        j.writeNumberField("tUs", t);
        if (scene instanceof MotionTruth m) motion(j, "motion", m.motionAt(t));
        if (scene instanceof EdgeTruth e) {
            j.writeArrayFieldStart("edges");
            for (TrueSegment s : e.edgesAt(t)) {
                j.writeStartArray();
                j.writeNumber(s.id());
                j.writeNumber(px(s.x0()));
                j.writeNumber(px(s.y0()));
                j.writeNumber(px(s.x1()));
                j.writeNumber(px(s.y1()));
                j.writeEndArray();
            }
            j.writeEndArray();
        }
        if (scene instanceof VertexTruth v) points(j, "vertices", v.verticesAt(t));
        if (scene instanceof MarkerTruth m) {
            j.writeObjectFieldStart("marker");
            points(j, "corners", m.cornersAt(t));
            j.writeBooleanField("fullyVisible", m.fullyVisibleAt(t));
            j.writeEndObject();
        }
        if (scene instanceof IndependentObjectScene o) {
            j.writeObjectFieldStart("object");
            points(j, "corners", o.objectCornersAt(t));
            j.writeEndObject();
            motion(j, "background", o.backgroundMotionAt(t));
        }
        if (scene instanceof CameraRotationScene c) {
            j.writeObjectFieldStart("camera");
            j.writeFieldName("rollDeg");
            j.writeNumber(deg(Math.toDegrees(c.cameraAngleRad(t))));
            j.writeFieldName("rollRateDegPerS");
            j.writeNumber(deg(Math.toDegrees(c.cameraRateRadPerS(t))));
            j.writeEndObject();
        }
        j.writeEndObject();
    }

    private static void motion(JsonGenerator j, String name, RigidMotion m) throws IOException {
        j.writeObjectFieldStart(name);
        j.writeFieldName("angleDeg");
        j.writeNumber(deg(m.angleDeg()));
        j.writeFieldName("centreX");
        j.writeNumber(px(m.txPx()));
        j.writeFieldName("centreY");
        j.writeNumber(px(m.tyPx()));
        j.writeFieldName("omegaDegPerS");
        j.writeNumber(deg(m.omegaDegPerS()));
        j.writeFieldName("vxPxPerS");
        j.writeNumber(px(m.vxPxPerS()));
        j.writeFieldName("vyPxPerS");
        j.writeNumber(px(m.vyPxPerS()));
        j.writeEndObject();
    }

    private static void points(JsonGenerator j, String name, double[] xy) throws IOException {
        j.writeArrayFieldStart(name);
        for (int k = 0; k < xy.length; k += 2) {
            j.writeStartArray();
            j.writeNumber(px(xy[k]));
            j.writeNumber(px(xy[k + 1]));
            j.writeEndArray();
        }
        j.writeEndArray();
    }

    private static void params(JsonGenerator j, String name, Parameters p) throws IOException {
        j.writeObjectFieldStart(name);
        for (Map.Entry<String, String> e : p.values().entrySet()) j.writeStringField(e.getKey(), e.getValue());
        j.writeEndObject();
    }

    /** Pixel quantities to 1e-5 px: far below any detector's error (the number's text, for JsonGenerator.writeNumber). */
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
}
