package io.aerkit.cli;

import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** End to end: generator files → aerkit run --chain elised → aerkit eval lines (scores, PNG, errors). */
class EvalLinesCliTest {
    @Test
    void runThenEvalLines(@TempDir Path dir) throws Exception {
        Scene scene = Scenes.create("rotating-bar");
        scene.parameters().set("speedDegPerS", "720");
        Path rec = dir.resolve("bar.aedat4");
        Path truth = dir.resolve("bar.json");
        SimFiles.write(scene, 60_000, rec, truth);
        Path out = dir.resolve("out");
        CliTest.Out run = CliTest.cli("run", "--chain", "elised", "--input", rec.toString(), "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        Path png = dir.resolve("r.png");
        CliTest.Out ev = CliTest.cli("eval", "lines", "--truth", truth.toString(), "--segments", out.resolve("segments.csv").toString(),
                "--from-us", "20000", "--json", "--render-at", "50000", "--events", rec.toString(), "--png", png.toString());
        assertEquals(0, ev.code(), ev.err());
        assertTrue(ev.out().contains("\"coverage\": 1"), ev.out());
        double offset = Double.parseDouble(ev.out().replaceAll("(?s).*\"mean_offset_px\": ([0-9.eE-]+).*", "$1"));
        assertTrue(offset < 1.0, ev.out());
        assertTrue(Files.size(png) > 1000, "PNG written");

        CliTest.Out bad = CliTest.cli("eval", "lines", "--truth", truth.toString(), "--segments", rec.toString());
        assertEquals(1, bad.code());
        assertTrue(bad.err().contains("line 1") && bad.err().split("\n").length == 1, bad.err());
    }
}
