package io.aerkit.cli;

import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** End to end: a generator stream → aerkit run --chain segment (labels, windows, models) → aerkit eval segments. */
class EvalSegmentsCliTest {
    private static double field(String json, String name) { return EvalMarkersCliTest.field(json, name); }

    @Test
    void runThenEvalSegments(@TempDir Path dir) throws Exception {
        Scene scene = Scenes.create("independent-object");
        Path rec = dir.resolve("s.aedat4");
        Path truth = dir.resolve("s.json");
        SimFiles.write(scene, 80_000, rec, truth);
        Path out = dir.resolve("out");
        CliTest.Out run = CliTest.cli("run", "--chain", "segment", "--input", rec.toString(), "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        List<String> labels = Files.readAllLines(out.resolve("labels.csv"));
        assertEquals("window,t_us,x,y,label", labels.get(0));
        List<String> windows = Files.readAllLines(out.resolve("windows.csv"));
        assertEquals("window,t_start_us,t_end_us,events,clusters,seconds", windows.get(0));
        int events = 0;
        for (String w : windows.subList(1, windows.size())) events += Integer.parseInt(w.split(",")[3]);
        assertEquals(labels.size() - 1, events, "a labels row for every event of every window");
        assertTrue(Files.readAllLines(out.resolve("models.csv")).get(0).startsWith("window,t_us,cluster,vx_px_s,vy_px_s"));

        CliTest.Out ev = CliTest.cli("eval", "segments", "--labels", out.resolve("labels.csv").toString(), "--truth", truth.toString(), "--json");
        assertEquals(0, ev.code(), ev.err());
        assertEquals(windows.size() - 1, field(ev.out(), "windows"), ev.out());
        assertTrue(field(ev.out(), "detection_rate") >= 0.5, ev.out());

        // labels of another stream: both files named
        Files.write(dir.resolve("short.csv"), labels.subList(0, 100));
        CliTest.Out e = CliTest.cli("eval", "segments", "--labels", dir.resolve("short.csv").toString(), "--truth", truth.toString());
        assertEquals(1, e.code());
        assertTrue(e.err().contains("short.csv") && e.err().contains("s.json"), e.err());
    }
}
