package io.aerkit.eval;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.ElisedFilter;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.sim.GroundTruth;
import io.aerkit.sim.GroundTruthWriter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * The accuracy table of docs/elised.md ("Accuracy on generator scenes"), every row, to the
 * precision it is printed with. It does in memory what the doc's script does with files
 * ({@code aerkit simulate}, {@code aerkit run --chain elised}, {@code aerkit eval lines --from-us
 * 20000}): the same events (the generator's frames and IMU do not change them), the segments
 * rounded through segments.csv, the truth through its JSON file, and the evaluator with the CLI's
 * defaults (10°, 20 px, LinesEvaluator.GATE_PX = 5 px), every snapshot time from 20 ms on counted, with or without rows.
 * A change that alters the table fails here; it then updates the doc and these figures together.
 */
class ElisedAccuracyTableTest {
    private static final long SNAPSHOT_US = 1000;
    private static final long FROM_US = 20_000;

    @TempDir
    Path dir;

    /** One row of the table: edges scored, mean offset px, angle error °, coverage %, id changes. */
    private record Row(String method, long edges, double offsetPx, double angleDeg, double coveragePct, long idChanges) { }

    private static final Map<String, Map<String, String>> METHODS = Map.of(
            "aerkit", Map.of(),
            "plain fit", Map.of("fit", "plain", "widthToSplitPx", "15"),
            "paper", Map.of("fit", "plain", "clustering", "paper", "widthToSplitPx", "15"));

    @Test
    void rotatingBar180DegPerS() throws IOException {
        check("rotating-bar", "speedDegPerS", "180", 1_000_000,
                new Row("aerkit", 1960, 0.361, 0.306, 100.00, 0),
                new Row("plain fit", 1960, 2.381, 2.173, 100.00, 76),
                new Row("paper", 1960, 1.633, 2.177, 100.00, 152));
    }

    @Test
    void rotatingBar720DegPerS() throws IOException {
        check("rotating-bar", "speedDegPerS", "720", 600_000,
                new Row("aerkit", 1160, 0.372, 0.318, 100.00, 0),
                new Row("plain fit", 1160, 1.634, 2.187, 100.00, 70),
                new Row("paper", 1160, 1.635, 2.190, 100.00, 70));
    }

    @Test
    void rotatingBar1440DegPerS() throws IOException {
        check("rotating-bar", "speedDegPerS", "1440", 500_000,
                new Row("aerkit", 960, 0.392, 0.334, 100.00, 0),
                new Row("plain fit", 960, 2.843, 2.576, 100.00, 18),
                new Row("paper", 960, 1.914, 2.532, 100.00, 54));
    }

    @Test
    void translatingBars400PxPerS() throws IOException {
        check("translating-bars", "speedPxPerS", "400", 1_000_000,
                new Row("aerkit", 2423, 0.214, 0.014, 99.42, 8),
                new Row("plain fit", 2423, 1.236, 0.020, 99.34, 10),
                new Row("paper", 2423, 1.236, 0.020, 99.34, 13));
    }

    @Test
    void translatingBars1300PxPerS() throws IOException {
        check("translating-bars", "speedPxPerS", "1300", 500_000,
                new Row("aerkit", 1027, 0.246, 0.017, 99.51, 11),
                new Row("plain fit", 1027, 1.607, 0.023, 99.32, 11),
                new Row("paper", 1027, 1.597, 0.023, 99.51, 18));
    }

    private void check(String sceneName, String param, String value, long durationUs, Row... rows) throws IOException {
        Scene scene = Scenes.create(sceneName);
        scene.parameters().set(param, value);
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.start(null, durationUs);
        List<ElisedFilter> filters = new ArrayList<>();
        List<StringBuilder> csv = new ArrayList<>();
        for (Row r : rows) {
            ElisedFilter f = new ElisedFilter();
            METHODS.get(r.method()).forEach(f.parameters()::set);
            f.initialize(sim.geometry());
            StringBuilder sb = new StringBuilder(SegmentSnapshot.KIND.header()).append('\n');
            f.results().subscribe(SegmentSnapshot.KIND, s -> SegmentSnapshot.appendRows(s, sb));
            filters.add(f);
            csv.add(sb);
        }
        Batch b = new Batch();
        while (sim.next(b)) for (ElisedFilter f : filters) f.filterPacket(b.events());
        for (ElisedFilter f : filters) f.finish();

        StringWriter w = new StringWriter();
        GroundTruthWriter.write(w, sim, 1000);
        Path truthFile = dir.resolve(sceneName + "-" + value + ".json");
        Files.writeString(truthFile, w.toString());
        GroundTruth truth = GroundTruth.read(truthFile);
        SensorGeometry g = truth.geometry();
        for (int k = 0; k < rows.length; k++) {
            Row want = rows[k];
            Path segFile = dir.resolve(sceneName + "-" + value + "-" + k + ".csv");
            Files.writeString(segFile, csv.get(k));
            Map<Long, SegmentSnapshot> byTime = new HashMap<>();
            for (SegmentSnapshot s : SegmentsCsv.read(segFile)) byTime.put(s.timeUs(), s);
            LinesEvaluator ev = new LinesEvaluator(10, 20, LinesEvaluator.GATE_PX);
            for (long t = FROM_US; t < truth.durationUs(); t += SNAPSHOT_US) {
                SegmentSnapshot s = byTime.get(t);
                if (s == null) s = new SegmentSnapshot(t, 0, new long[0], new double[0], new int[0], new long[0]);
                ev.add(s, truth, g);
            }
            String got = String.format(Locale.ROOT, "%s %s=%s %s: %d edges, offset %.3f px, angle %.3f°, coverage %.2f %%, id changes %d",
                    sceneName, param, value, want.method(), ev.edges(), ev.meanOffsetPx(), ev.meanAngleErrorDeg(),
                    100 * ev.coverage(), ev.idChanges());
            System.out.println(got);
            // -Delised.table.print=true: print every row without asserting (to update the table on purpose)
            if (Boolean.getBoolean("elised.table.print")) continue;
            assertEquals(want.edges(), ev.edges(), got);
            assertEquals(want.offsetPx(), ev.meanOffsetPx(), 5e-4, got);
            assertEquals(want.angleDeg(), ev.meanAngleErrorDeg(), 5e-4, got);
            assertEquals(want.coveragePct(), 100 * ev.coverage(), 5e-3, got);
            assertEquals(want.idChanges(), ev.idChanges(), got);
        }
    }
}
