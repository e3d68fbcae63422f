package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import io.aerkit.sim.GroundTruthWriter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** End to end: generator files → aerkit run --chain icp → aerkit eval tracks (truth, --seeds, --klt, errors). */
class EvalTracksCliTest {
    private static Path simulate(Path dir, String name, double frameRateHz, long durationUs) throws Exception {
        Scene scene = Scenes.create("rotating-star");
        scene.parameters().set("accelerationDegPerS2", "4000");
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", Double.toString(frameRateHz));
        sim.parameters().set("imuRateHz", "0");
        Path rec = dir.resolve(name + ".aedat4");
        sim.start(null, durationUs);
        try (RecordingWriter w = Formats.forOutput(rec).openWriter(rec, WriteOptions.of(sim.geometry()))) {
            Batch b = new Batch();
            while (sim.next(b)) w.write(b);
        }
        try (Writer w = Files.newBufferedWriter(dir.resolve(name + ".json"))) {
            GroundTruthWriter.write(w, sim, 1000);
        }
        return rec;
    }

    private static double number(String json, String key) {
        return Double.parseDouble(json.replaceAll("(?s).*\"" + key + "\": ([0-9.eE-]+).*", "$1"));
    }

    @Test
    void runThenEvalTracks(@TempDir Path dir) throws Exception {
        Path rec = simulate(dir, "star", 20, 300_000);
        Path truth = dir.resolve("star.json");
        Path out = dir.resolve("out");
        CliTest.Out run = CliTest.cli("run", "--chain", "icp", "--input", rec.toString(), "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        List<String> lines = Files.readAllLines(out.resolve("tracks.txt"));
        assertTrue(lines.get(0).startsWith("#"), lines.get(0));
        assertTrue(lines.get(1).matches("\\d+ \\d+\\.\\d{6} -?\\d+\\.\\d+ -?\\d+\\.\\d+"), lines.get(1));
        assertEquals("id,t_us,x,y,theta_rad", Files.readAllLines(out.resolve("tracks_pose.csv")).get(0));

        CliTest.Out ev = CliTest.cli("eval", "tracks", "--tracks", out.resolve("tracks.txt").toString(), "--truth", truth.toString(), "--json");
        assertEquals(0, ev.code(), ev.err());
        assertEquals(20, (int) number(ev.out(), "tracks"), ev.out());
        assertTrue(number(ev.out(), "mean_error_px") <= 0.5, ev.out());
        assertTrue(number(ev.out(), "mean_orientation_error_deg") <= 2, ev.out());
        assertTrue(number(ev.out(), "expected_feature_age") >= 0.95, ev.out());

        // seeded from the first rows of the run: the same features, scored the same way
        CliTest.Out seeded = CliTest.cli("eval", "tracks", "--seeds", out.resolve("tracks.txt").toString(), "--events", rec.toString(),
                "--truth", truth.toString(), "--json");
        assertEquals(0, seeded.code(), seeded.err());
        assertEquals(20, (int) number(seeded.out(), "tracks"), seeded.out());
        assertTrue(number(seeded.out(), "mean_error_px") <= 0.5, seeded.out());
        assertEquals(20, (int) number(seeded.out(), "seeds"), seeded.out());
        assertEquals(20, (int) number(seeded.out(), "seeds_started"), seeded.out());

        // a seed after the last frame never starts: it is named, not lost without a word
        Path more = dir.resolve("more_seeds.txt");
        Files.writeString(more, Files.readString(out.resolve("tracks.txt")) + "999 100.000000 60.0 60.0\n");
        CliTest.Out late = CliTest.cli("eval", "tracks", "--seeds", more.toString(), "--events", rec.toString(), "--truth", truth.toString());
        assertEquals(0, late.code(), late.err());
        assertTrue(late.out().contains("seeds: 21 given, 20 started, 0 without edges at their frame, 1 after the last frame (ids [999])"), late.out());

        // KLT on the frames (20 Hz: a star beyond 1000 °/s blurs them, which the output must say)
        CliTest.Out klt = CliTest.cli("eval", "tracks", "--tracks", out.resolve("tracks.txt").toString(), "--events", rec.toString(), "--klt");
        assertEquals(0, klt.code(), klt.err());
        assertTrue(klt.out().contains("KLT on ") && klt.out().contains("median motion blur"), klt.out());

        CliTest.Out bad = CliTest.cli("eval", "tracks", "--tracks", rec.toString(), "--truth", truth.toString());
        assertEquals(1, bad.code());
        assertTrue(bad.err().contains(rec.toString()) && bad.err().contains("line ") && bad.err().split("\n").length == 1, bad.err());
    }

    @Test
    void recordingWithoutFramesIsAnErrorNamingWhatIcpNeeds(@TempDir Path dir) throws Exception {
        Path rec = simulate(dir, "noframes", 0, 50_000);
        CliTest.Out run = CliTest.cli("run", "--chain", "icp", "--input", rec.toString(), "--out", dir.resolve("out").toString());
        assertEquals(1, run.code(), run.out());
        assertTrue(run.err().contains("no APS frames") && run.err().contains("icp needs them"), run.err());
    }
}
