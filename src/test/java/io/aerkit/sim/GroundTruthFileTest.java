package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The truth JSON written, read back and queried between samples agrees with the live scene. */
class GroundTruthFileTest {
    @TempDir
    Path dir;

    private GroundTruth roundTrip(Simulator sim, long durationUs, long intervalUs) throws Exception {
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.start(null, durationUs);
        Batch b = new Batch();
        while (sim.next(b)) { }
        StringWriter w = new StringWriter();
        GroundTruthWriter.write(w, sim, intervalUs);
        Path p = dir.resolve(sim.scene().name() + ".json");
        Files.writeString(p, w.toString());
        return GroundTruth.read(p);
    }

    @Test
    void barEdgesAndMotionInterpolateToTheLiveTruth() throws Exception {
        Scene s = Scenes.create("rotating-bar");
        GroundTruth gt = roundTrip(new Simulator(s), 100_000, 1000);
        assertEquals("rotating-bar", gt.scene());
        assertEquals(SensorGeometry.DAVIS240.width(), gt.geometry().width());
        assertEquals(101, gt.sampleCount());
        assertTrue(gt.hasEdges() && gt.hasMotion() && !gt.hasMarker() && !gt.hasLabels());
        for (double t = 0; t < 100_000; t += 777.7) {
            List<TrueSegment> a = ((EdgeTruth) s).edgesAt(t);
            List<TrueSegment> b = gt.edgesAt(t);
            for (int i = 0; i < a.size(); i++) {
                assertEquals(a.get(i).id(), b.get(i).id());
                assertEquals(a.get(i).x0(), b.get(i).x0(), 1e-3);
                assertEquals(a.get(i).y1(), b.get(i).y1(), 1e-3);
            }
            assertEquals(((MotionTruth) s).motionAt(t).angleDeg(), gt.motionAt(t).angleDeg(), 1e-5);
        }
    }

    @Test
    void wrapAroundIsNotInterpolatedAcross() throws Exception {
        Scene s = Scenes.create("translating-bars");
        s.parameters().set("speedPxPerS", "3000");
        GroundTruth gt = roundTrip(new Simulator(s), 300_000, 1000);
        int jumps = 0;
        for (double t = 0; t < 300_000; t += 33.3) {
            double live = ((MotionTruth) s).motionAt(t).tyPx();
            double file = gt.motionAt(t).tyPx();
            if (Math.abs(live - file) > 1e-3) {
                // only inside the one sample interval of a jump, while the bars are out of view (centre > 150 px away)
                assertTrue(Math.abs(live - 89.5) > 150 && Math.abs(file - 89.5) > 150, "centre y at " + t + ": " + live + " vs " + file);
                jumps++;
            }
        }
        assertTrue(jumps > 0 && jumps < 3 * 30, "the pass wrapped around within a sample interval: " + jumps);
    }

    @Test
    void markerStarAndLabelsSurviveTheFile() throws Exception {
        Scene m = Scenes.create("marker");
        m.parameters().set("dictionary", "DICT_5X5_100");
        m.parameters().set("id", "9");
        GroundTruth gm = roundTrip(new Simulator(m), 50_000, 1000);
        assertEquals("DICT_5X5_100", gm.dictionary());
        assertEquals(9, gm.markerId());
        assertEquals(((MarkerTruth) m).cornersAt(12_345)[5], gm.cornersAt(12_345)[5], 1e-3);

        Scene star = Scenes.create("rotating-star");
        GroundTruth gs = roundTrip(new Simulator(star), 50_000, 1000);
        assertEquals(20, gs.vertexCount());
        assertEquals(((VertexTruth) star).verticesAt(33_333)[7], gs.verticesAt(33_333)[7], 1e-3);

        Simulator sim = new Simulator(Scenes.create("independent-object"));
        GroundTruth gi = roundTrip(sim, 50_000, 1000);
        assertEquals(sim.labels().size(), gi.labelCount());
        assertEquals(gi.events(), gi.labelCount());
        for (int i = 0; i < gi.labelCount(); i += 13) assertEquals(sim.labels().get(i), gi.label(i));
    }

    @Test
    void malformedFilesGiveErrorsNamingFileLineAndColumn() throws Exception {
        Path p = dir.resolve("bad.json");
        Files.writeString(p, "{\n  \"format\": \"aerkit-ground-truth\",\n  \"scene\": [1, 2,\n}");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GroundTruth.read(p));
        // the '}' at the start of line 4 where a value must follow the ','
        assertTrue(e.getMessage().startsWith(p + ": line 4, column 1: Unexpected character ('}'"), e.getMessage());
        Files.writeString(p, "{\n  \"format\": \"aerkit-ground-truth\",\n  \"scene\": \"rotating-bar\"\n  \"version\": 1\n}");
        e = assertThrows(IllegalArgumentException.class, () -> GroundTruth.read(p));
        // an edited file with a comma missing at the end of line 3: the next member, line 4 column 3
        assertTrue(e.getMessage().startsWith(p + ": line 4, column 3: ") && e.getMessage().contains("was expecting comma"), e.getMessage());
        Files.writeString(p, "{\"format\": \"something-else\"}");
        e = assertThrows(IllegalArgumentException.class, () -> GroundTruth.read(p));
        assertTrue(e.getMessage().contains("not an aerkit ground-truth file"), e.getMessage());
    }
}
