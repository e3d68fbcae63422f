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

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * End to end: the rolling star with its gyro (AEDAT 4.0 IMUS) → {@code run --chain icp,emicp}
 * (one folder per tracker) → {@code eval tracks} with both files in one table; the same recording
 * converted to AEDAT 2.0 and ECD keeps emicp's accuracy, which needs the IMU read from each.
 */
class EmIcpCliTest {
    private static Path simulate(Path dir, String name, long durationUs, String scene, String... params) throws Exception {
        Scene sc = Scenes.create(scene);
        for (int i = 0; i < params.length; i += 2) sc.parameters().set(params[i], params[i + 1]);
        Simulator sim = new Simulator(sc);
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

    private static double number(String json, String key, int occurrence) {
        int at = -1;
        for (int k = 0; k <= occurrence; k++) at = json.indexOf("\"" + key + "\": ", at + 1);
        assertTrue(at >= 0, key + " #" + occurrence + " in " + json);
        return Double.parseDouble(json.substring(at + key.length() + 4).replaceAll("(?s)^([0-9.eE-]+).*", "$1"));
    }

    private static double emicpError(Path rec, Path truth, Path out, String... extra) {
        String[] args = new String[]{"run", "--chain", "emicp", "--input", rec.toString(), "--out", out.toString()};
        String[] all = java.util.Arrays.copyOf(args, args.length + extra.length);
        System.arraycopy(extra, 0, all, args.length, extra.length);
        CliTest.Out run = CliTest.cli(all);
        assertEquals(0, run.code(), run.err());
        CliTest.Out ev = CliTest.cli("eval", "tracks", "--tracks", out.resolve("tracks.txt").toString(), "--truth", truth.toString(), "--json");
        assertEquals(0, ev.code(), ev.err());
        return number(ev.out(), "mean_error_px", 0);
    }

    @Test
    void icpAndEmicpSideBySide(@TempDir Path dir) throws Exception {
        Path rec = simulate(dir, "star", 300_000, "rotating-star", "accelerationDegPerS2", "4000", "cameraRoll", "true");
        Path truth = dir.resolve("star.json");
        Path out = dir.resolve("out");
        CliTest.Out run = CliTest.cli("run", "--chain", "icp,emicp", "--input", rec.toString(), "--out", out.toString());
        assertEquals(0, run.code(), run.err());
        for (String t : new String[]{"icp", "emicp"}) {
            assertTrue(Files.isRegularFile(out.resolve(t).resolve("tracks.txt")), t + "/tracks.txt: " + run.out());
            assertEquals("id,t_us,x,y,theta_rad", Files.readAllLines(out.resolve(t).resolve("tracks_pose.csv")).get(0));
        }
        assertTrue(!Files.exists(out.resolve("tracks.txt")), "one tracks.txt per tracker, none shared");

        String icp = out.resolve("icp").resolve("tracks.txt").toString();
        String emicp = out.resolve("emicp").resolve("tracks.txt").toString();
        CliTest.Out table = CliTest.cli("eval", "tracks", "--tracks", icp, "--tracks", emicp, "--truth", truth.toString());
        assertEquals(0, table.code(), table.err());
        String[] lines = table.out().split("\n");
        assertTrue(lines.length == 4 && lines[2].contains(icp) && lines[3].contains(emicp) && lines[1].contains("error px"), table.out());

        CliTest.Out json = CliTest.cli("eval", "tracks", "--tracks", icp, "--tracks", emicp, "--truth", truth.toString(), "--json");
        assertEquals(0, json.code(), json.err());
        assertTrue(json.out().contains("\"runs\""), json.out());
        // each run's own members (its per_track maps carry a mean_error_px of their own)
        java.util.List<?> runs = (java.util.List<?>) ((java.util.Map<?, ?>) io.aerkit.io.Json.parse(json.out())).get("runs");
        assertEquals(2, runs.size(), json.out());
        java.util.Map<?, ?> icpRun = (java.util.Map<?, ?>) runs.get(0);
        java.util.Map<?, ?> emicpRun = (java.util.Map<?, ?>) runs.get(1);
        double icpError = ((Number) icpRun.get("mean_error_px")).doubleValue();
        double emicpError = ((Number) emicpRun.get("mean_error_px")).doubleValue();
        assertTrue(icpError <= 0.5 && emicpError <= 0.5, "icp " + icpError + " px, emicp " + emicpError + " px: " + json.out());
        assertTrue(((Number) emicpRun.get("mean_relative_age")).doubleValue() >= 0.99, json.out());

        CliTest.Out poses = CliTest.cli("eval", "tracks", "--tracks", icp, "--tracks", emicp, "--poses", icp, "--truth", truth.toString());
        assertEquals(2, poses.code(), poses.out());
        assertTrue(poses.err().contains("--poses goes with one --tracks"), poses.err());

    }

    /** The IMU is what holds emicp on a 400 °/s roll; converted to AEDAT 2.0 (gyro range ±500 °/s) and ECD the gyro still comes through. */
    @Test
    void imuFromAedat4Aedat2AndEcd(@TempDir Path dir) throws Exception {
        Path rec = simulate(dir, "roll", 200_000, "camera-rotation", "speedDegPerS", "400");
        Path truth = dir.resolve("roll.json");
        double with = emicpError(rec, truth, dir.resolve("on"));
        double off = emicpError(rec, truth, dir.resolve("off"), "--set", "emicp.useImu=false");
        assertTrue(with <= 0.5 && off > with + 0.5, "without IMU " + off + " px, with " + with);
        for (String f : new String[]{"roll.aedat", "roll_ecd"}) {
            Path conv = dir.resolve(f);
            CliTest.Out c = f.endsWith("ecd") ? CliTest.cli("convert", rec.toString(), conv.toString(), "--format", "ECD")
                    : CliTest.cli("convert", rec.toString(), conv.toString());
            assertEquals(0, c.code(), c.err());
            double e = emicpError(conv, truth, dir.resolve("o_" + f));
            assertTrue(e <= 0.5, f + ": " + e + " px (without IMU " + off + ")");
        }
    }
}
