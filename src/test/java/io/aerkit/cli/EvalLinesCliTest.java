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

        assertTrue(ev.out().contains("\"precision\": "), ev.out());
        // the coverage by motion: its classes hold every scored edge once
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> scored = (java.util.Map<String, Object>) io.aerkit.io.Json.parse(ev.out());
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> motion = (java.util.Map<String, Object>) scored.get("coverage_by_motion");
        long classEdges = 0;
        for (Object v : motion.values()) {
            if (v instanceof java.util.Map<?, ?> c) classEdges += ((Number) c.get("edges")).longValue();
        }
        assertEquals(((Number) scored.get("edges")).longValue(), classEdges, motion.toString());

        // support without truth: the same measure as summary.json's (segments rounded through the CSV)
        CliTest.Out sup = CliTest.cli("eval", "lines", "--segments", out.resolve("segments.csv").toString(), "--events", rec.toString(), "--json");
        assertEquals(0, sup.code(), sup.err());
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> fromEval = (java.util.Map<String, Object>) io.aerkit.io.Json.parse(sup.out());
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> summary = (java.util.Map<String, Object>) io.aerkit.io.Json.parse(Files.readString(out.resolve("summary.json")));
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> fromRun = (java.util.Map<String, Object>) ((java.util.Map<String, Object>) summary.get("segment_support")).get("elised");
        double s1 = ((Number) fromEval.get("support")).doubleValue(), s2 = ((Number) fromRun.get("support")).doubleValue();
        double chance = ((Number) fromRun.get("support_chance")).doubleValue();
        assertEquals(s2, s1, 0.01, sup.out() + " vs " + fromRun);
        assertEquals(((Number) fromRun.get("support_snapshots")).longValue(), ((Number) fromEval.get("support_snapshots")).longValue());
        assertTrue(s2 > chance + 0.2, fromRun.toString());
        double rtf = ((Number) summary.get("real_time_factor")).doubleValue();
        double span = (((Number) summary.get("t_last_us")).doubleValue() - ((Number) summary.get("t_first_us")).doubleValue()) / 1e6;
        assertEquals(span / ((Number) summary.get("wall_seconds")).doubleValue(), rtf, 1e-4 * rtf);

        CliTest.Out none = CliTest.cli("eval", "lines", "--segments", out.resolve("segments.csv").toString());
        assertEquals(2, none.code(), none.err());

        CliTest.Out bad = CliTest.cli("eval", "lines", "--truth", truth.toString(), "--segments", rec.toString());
        assertEquals(1, bad.code());
        assertTrue(bad.err().contains("line 1") && bad.err().split("\n").length == 1, bad.err());
    }
}
