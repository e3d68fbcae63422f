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

/** End to end: a generator marker pass → aerkit run --chain aruco → aerkit eval markers (scores, errors on bad files). */
class EvalMarkersCliTest {
    static double field(String json, String name) {
        return Double.parseDouble(json.replaceAll("(?s).*\"" + name + "\": ([0-9.eE-]+).*", "$1"));
    }

    @Test
    void runThenEvalMarkers(@TempDir Path dir) throws Exception {
        Scene scene = Scenes.create("marker");
        scene.parameters().set("dictionary", "DICT_6X6_250");
        scene.parameters().set("id", "17");
        scene.parameters().set("speedPxPerS", "1000");
        Path rec = dir.resolve("m.aedat4");
        Path truth = dir.resolve("m.json");
        SimFiles.write(scene, 160_000, rec, truth);
        Path out = dir.resolve("out");
        CliTest.Out run = CliTest.cli("run", "--chain", "aruco", "--set", "aruco.dictionary=DICT_6X6_250", "--input", rec.toString(),
                "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        List<String> packets = Files.readAllLines(out.resolve("packets.csv"));
        assertEquals("t_start_us,t_end_us,events,candidates,detections", packets.get(0));
        assertEquals(17, packets.size(), "a row for every 10 ms packet of 160 ms: " + packets);
        Path markers = out.resolve("markers.csv");
        CliTest.Out ev = CliTest.cli("eval", "markers", "--markers", markers.toString(), "--packets", out.resolve("packets.csv").toString(),
                "--truth", truth.toString(), "--json");
        assertEquals(0, ev.code(), ev.err());
        assertEquals(1, field(ev.out(), "passes"), ev.out());
        assertEquals(1, field(ev.out(), "passes_detected"), ev.out());
        assertTrue(field(ev.out(), "visible_packets") >= 5, ev.out());
        assertTrue(field(ev.out(), "packet_detection_rate") >= 0.97, ev.out());
        assertEquals(0, field(ev.out(), "false_ids"), ev.out());
        assertTrue(field(ev.out(), "corner_error_mean_px") <= 1.0, ev.out());

        // bad input: the file, the line and the problem
        List<String> rows = Files.readAllLines(markers);
        rows.set(2, rows.get(2).replaceFirst(",17,", ",x,"));
        Path bad = dir.resolve("bad.csv");
        Files.write(bad, rows);
        CliTest.Out e = CliTest.cli("eval", "markers", "--markers", bad.toString(), "--packets", out.resolve("packets.csv").toString(),
                "--truth", truth.toString());
        assertEquals(1, e.code());
        assertTrue(e.err().contains("bad.csv: line 3: not a number"), e.err());
        CliTest.Out h = CliTest.cli("eval", "markers", "--markers", rec.toString(), "--packets", out.resolve("packets.csv").toString(),
                "--truth", truth.toString());
        assertEquals(1, h.code());
        assertTrue(h.err().contains("line 1"), h.err());
    }
}
