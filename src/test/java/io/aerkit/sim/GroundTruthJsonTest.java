package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.io.Json;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The ground-truth file as Jackson's generator writes it: the bundled truth (written by the
 * hand-written writer before) comes out again byte for byte, and every number in a file parses
 * back to the live scene's value to the written precision (1e-5 px, 1e-6 degrees).
 */
class GroundTruthJsonTest {
    @TempDir
    Path dir;

    private static String write(Simulator sim) throws Exception {
        Batch b = new Batch();
        while (sim.next(b)) { }
        StringWriter w = new StringWriter();
        GroundTruthWriter.write(w, sim, 1000);
        return w.toString();
    }

    @Test
    void theBundledTruthIsWrittenAgainByteForByte() throws Exception {
        Path bundled = Path.of("test-data/default.truth.json");
        // test-data/README.md's command: rotating-bar, 1 s, seed 1, 180 °/s, truth every 1 ms
        Simulator sim = new Simulator(Scenes.create("rotating-bar"));
        sim.parameters().set("seed", "1");
        sim.set("speedDegPerS=180");
        sim.start(null, 1_000_000);
        String text = write(sim);
        assertEquals(Json.read(bundled), Json.parse(text), "parsed values");
        assertEquals(Files.readString(bundled), text, "bytes");
    }

    @Test
    @SuppressWarnings("unchecked")
    void everyNumberParsesBackToTheLiveTruth() throws Exception {
        for (String name : List.of("independent-object", "camera-rotation", "marker", "rotating-star")) {
            Simulator sim = new Simulator(Scenes.create(name));
            sim.parameters().set("frameRateHz", "0");
            sim.parameters().set("imuRateHz", "0");
            sim.start(null, 30_000);
            Path p = dir.resolve(name + ".json");
            Files.writeString(p, write(sim));
            Map<String, Object> m = (Map<String, Object>) Json.read(p);
            Scene s = sim.scene();
            assertEquals(name, m.get("scene"));
            assertEquals(sim.model().emitted(), m.get("events"));
            assertEquals(sim.geometry().width(), ((Long) ((Map<String, Object>) m.get("geometry")).get("width")).intValue());
            assertEquals(s.parameters().values(), m.get("sceneParameters"));
            List<Object> samples = (List<Object>) m.get("samples");
            assertEquals(31, samples.size(), name);
            for (int k = 0; k < samples.size(); k++) {
                Map<String, Object> o = (Map<String, Object>) samples.get(k);
                long t = k * 1000L;
                assertEquals(t, o.get("tUs"));
                String at = name + " at " + t + " µs: ";
                if (s instanceof MotionTruth mt) motion(at + "motion", mt.motionAt(t), (Map<String, Object>) o.get("motion"));
                if (s instanceof EdgeTruth et) {
                    List<TrueSegment> live = et.edgesAt(t);
                    List<Object> file = (List<Object>) o.get("edges");
                    assertEquals(live.size(), file.size(), at + "edges");
                    for (int i = 0; i < live.size(); i++) {
                        List<Object> e = (List<Object>) file.get(i);
                        TrueSegment l = live.get(i);
                        assertEquals((long) l.id(), e.get(0), at + "edge id");
                        double[] want = {l.x0(), l.y0(), l.x1(), l.y1()};
                        for (int c = 0; c < 4; c++) px(at + "edge " + i, want[c], e.get(c + 1));
                    }
                }
                if (s instanceof VertexTruth vt) points(at + "vertices", vt.verticesAt(t), o.get("vertices"));
                if (s instanceof MarkerTruth mk) {
                    Map<String, Object> f = (Map<String, Object>) o.get("marker");
                    points(at + "marker", mk.cornersAt(t), f.get("corners"));
                    assertEquals(mk.fullyVisibleAt(t), f.get("fullyVisible"), at + "visible");
                }
                if (s instanceof IndependentObjectScene io) {
                    points(at + "object", io.objectCornersAt(t), ((Map<String, Object>) o.get("object")).get("corners"));
                    motion(at + "background", io.backgroundMotionAt(t), (Map<String, Object>) o.get("background"));
                }
                if (s instanceof CameraRotationScene c) {
                    Map<String, Object> f = (Map<String, Object>) o.get("camera");
                    deg(at + "roll", Math.toDegrees(c.cameraAngleRad(t)), f.get("rollDeg"));
                    deg(at + "roll rate", Math.toDegrees(c.cameraRateRadPerS(t)), f.get("rollRateDegPerS"));
                }
            }
            if (sim.labels() != null) {
                List<Long> runs = new ArrayList<>();
                for (long r : sim.labels().runs()) runs.add(r);
                assertEquals(runs, ((Map<String, Object>) m.get("labels")).get("runs"), name + " label runs");
                assertTrue(runs.size() > 2, name + ": labels of both kinds");
            }
        }
    }

    private static void motion(String what, RigidMotion live, Map<String, Object> f) {
        deg(what + " angle", live.angleDeg(), f.get("angleDeg"));
        px(what + " centre x", live.txPx(), f.get("centreX"));
        px(what + " centre y", live.tyPx(), f.get("centreY"));
        deg(what + " omega", live.omegaDegPerS(), f.get("omegaDegPerS"));
        px(what + " vx", live.vxPxPerS(), f.get("vxPxPerS"));
        px(what + " vy", live.vyPxPerS(), f.get("vyPxPerS"));
    }

    @SuppressWarnings("unchecked")
    private static void points(String what, double[] live, Object file) {
        List<Object> ps = (List<Object>) file;
        assertEquals(live.length / 2, ps.size(), what);
        for (int i = 0; i < ps.size(); i++) {
            List<Object> xy = (List<Object>) ps.get(i);
            px(what + " point " + i + " x", live[2 * i], xy.get(0));
            px(what + " point " + i + " y", live[2 * i + 1], xy.get(1));
        }
    }

    /** Written to 5 decimals: within half a unit of the fifth (and the rounding's own ulp). */
    private static void px(String what, double live, Object file) {
        assertEquals(live, ((Number) file).doubleValue(), 0.5e-5 + Math.ulp(live) * 4, what);
    }

    private static void deg(String what, double live, Object file) {
        assertEquals(live, ((Number) file).doubleValue(), 0.5e-6 + Math.ulp(live) * 4, what);
    }
}
