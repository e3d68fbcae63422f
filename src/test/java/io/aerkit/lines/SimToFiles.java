package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import io.aerkit.sim.GroundTruthWriter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Writes a generator scene to a recording and its truth JSON (what {@code aerkit simulate --truth}
 * will do; used to produce the files for docs/elised.md until that command is on this branch).
 * Arguments: scene "k=v,k=v" durationUs recording truth.json
 */
final class SimToFiles {
    public static void main(String[] a) throws Exception {
        Scene scene = Scenes.create(a[0]);
        SimRun.parse(a[1]).forEach(scene.parameters()::set);
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        long dur = Long.parseLong(a[2]);
        Path rec = Path.of(a[3]);
        sim.start(null, dur);
        try (RecordingWriter w = Formats.forOutput(rec).openWriter(rec, WriteOptions.of(sim.geometry()))) {
            Batch b = new Batch();
            while (sim.next(b)) w.write(b);
        }
        try (Writer w = Files.newBufferedWriter(Path.of(a[4]), StandardCharsets.UTF_8)) {
            GroundTruthWriter.write(w, sim, 1000);
        }
    }
}
