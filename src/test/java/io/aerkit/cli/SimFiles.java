package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import io.aerkit.sim.GroundTruthWriter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Simulator;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;

/** A generator scene written as the files `aerkit simulate` writes: an AEDAT 4.0 recording (events only) and its truth JSON (1 ms). */
final class SimFiles {
    private SimFiles() { }

    static void write(Scene scene, long durationUs, Path recording, Path truth) throws IOException {
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.start(null, durationUs);
        try (RecordingWriter w = Formats.forOutput(recording).openWriter(recording, WriteOptions.of(sim.geometry()))) {
            Batch b = new Batch();
            while (sim.next(b)) w.write(b);
        }
        try (Writer w = Files.newBufferedWriter(truth)) {
            GroundTruthWriter.write(w, sim, 1000);
        }
    }
}
