package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.sim.GroundTruth;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code aerkit simulate} writes a readable AEDAT 4.0 recording and a matching truth file. */
class SimulateCommandTest {
    @TempDir
    Path dir;

    private int run(StringWriter out, StringWriter err, String... args) {
        return Main.execute(args, new PrintWriter(out), new PrintWriter(err));
    }

    @Test
    void writesRecordingAndTruth() throws Exception {
        Path rec = dir.resolve("star.aedat4");
        Path truth = dir.resolve("star.json");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = run(out, err, "simulate", "rotating-star", "--out", rec.toString(), "--truth", truth.toString(),
                "--duration", "0.2", "--seed", "5", "--set", "accelerationDegPerS2=4000", "--set", "sim.frameRateHz=25");
        assertEquals(0, code, err.toString());
        GroundTruth gt = GroundTruth.read(truth);
        assertEquals("4000", gt.sceneParameters().get("accelerationDegPerS2"));
        assertEquals("5", gt.simulatorParameters().get("seed"));
        long events = 0;
        long frames = 0;
        long imu = 0;
        long last = Long.MIN_VALUE;
        try (RecordingReader r = Formats.open(rec)) {
            assertEquals("AEDAT4.0", r.format());
            assertEquals(240, r.geometry().width());
            Batch b = new Batch();
            while (r.read(b)) {
                for (int i = 0; i < b.events().size(); i++) {
                    assertTrue(b.events().t(i) >= last);
                    last = b.events().t(i);
                }
                events += b.events().size();
                frames += b.frames().size();
                imu += b.imu().size();
            }
        }
        assertEquals(gt.events(), events, "the truth counts the recording's events");
        assertEquals(5, frames, "25 Hz over 0.2 s");
        assertEquals(200, imu, "1 kHz over 0.2 s");
        assertEquals(201, gt.sampleCount());
    }

    @Test
    void badSceneAndSettingAreOneLineUsageErrors() {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        assertEquals(2, run(out, err, "simulate", "spinning-top", "--out", dir.resolve("x.aedat4").toString()));
        assertTrue(err.toString().contains("unknown scene 'spinning-top'") && err.toString().contains("rotating-bar"), err.toString());
        err.getBuffer().setLength(0);
        assertEquals(2, run(out, err, "simulate", "rotating-bar", "--out", dir.resolve("x.aedat4").toString(), "--set", "speed=3"));
        assertTrue(err.toString().contains("no parameter 'speed'") && err.toString().contains("speedDegPerS"), err.toString());
        err.getBuffer().setLength(0);
        assertEquals(2, run(out, err, "simulate", "rotating-bar", "--out", dir.resolve("x.aedat4").toString(), "--set", "sim.threshold=-1"));
        assertTrue(err.toString().contains("sim.threshold"), err.toString());
    }

    @Test
    void listShowsScenesAndParameters() {
        StringWriter out = new StringWriter();
        assertEquals(0, run(out, new StringWriter(), "simulate", "--list"));
        for (String s : new String[]{"rotating-bar", "translating-bars", "rotating-star", "marker", "independent-object", "camera-rotation",
                "dictionary", "noiseRateHz", "refractoryUs"}) {
            assertTrue(out.toString().contains(s), s);
        }
    }

    @Test
    void helpNamesEveryScene() {
        StringWriter out = new StringWriter();
        assertEquals(0, run(out, new StringWriter(), "simulate", "--help"));
        // the description is a constant string: a scene added to Scenes must be added there too
        String help = out.toString().replaceAll("\\s+", " ");
        for (String s : io.aerkit.sim.Scenes.names()) assertTrue(help.contains(" " + s + ",") || help.contains(" " + s + "."), s + " in: " + help);
    }
}
