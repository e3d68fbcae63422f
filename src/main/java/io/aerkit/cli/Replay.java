package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.FilterChain;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Replays one recording through a chain: reader → chain → result files, then summary.json. The
 * chain is initialised with the recording's sensor. Results carry the recording's own timestamps.
 */
final class Replay {
    private Replay() { }

    /** Runs the replay and returns the summary (also written to {@code outDir/summary.json}). */
    static Map<String, Object> run(Path input, FilterChain chain, Path outDir, ReadOptions options) throws IOException {
        long t0 = System.nanoTime();
        long events = 0;
        long eventsOut = 0;
        long frames = 0;
        long imu = 0;
        long triggers = 0;
        long tFirst = Long.MAX_VALUE;
        long tLast = Long.MIN_VALUE;
        Map<String, Object> readerInfo = new LinkedHashMap<>();
        List<Path> files;
        try (RecordingReader reader = Formats.open(input, options)) {
            SensorGeometry g = reader.geometry();
            chain.initialize(g);
            Batch batch = new Batch();
            long[] out = new long[1];
            try (ResultFiles rf = new ResultFiles(chain, outDir)) {
                while (reader.read(batch)) {
                    events += batch.events().size();
                    frames += batch.frames().size();
                    imu += batch.imu().size();
                    triggers += batch.triggers().size();
                    if (!batch.events().isEmpty()) {
                        tFirst = Math.min(tFirst, batch.events().firstTimestamp());
                        tLast = Math.max(tLast, batch.events().lastTimestamp());
                    }
                    chain.process(batch, p -> out[0] += p.size());
                }
                chain.finish();
                files = rf.files();
            }
            eventsOut = out[0];
            readerInfo.put("format", reader.format());
            readerInfo.put("camera", g.camera());
            readerInfo.put("width", g.width());
            readerInfo.put("height", g.height());
            readerInfo.put("dropped", reader.dropped().asMap());
        }
        double wall = (System.nanoTime() - t0) / 1e9;

        Map<String, Object> s = new LinkedHashMap<>();
        s.put("input", input.toString());
        s.putAll(readerInfo);
        s.put("events", events);
        s.put("frames", frames);
        s.put("imu", imu);
        s.put("triggers", triggers);
        s.put("t_first_us", events > 0 ? tFirst : null);
        s.put("t_last_us", events > 0 ? tLast : null);
        s.put("events_out", eventsOut);
        s.put("wall_seconds", wall);
        s.put("events_per_second", wall > 0 ? events / wall : 0.0);
        List<Object> stages = new ArrayList<>();
        for (FilterChain.Stage st : chain.stages()) {
            Map<String, Object> f = new LinkedHashMap<>();
            f.put("name", st.filter().name());
            f.put("label", st.label());
            f.put("enabled", st.enabled());
            f.put("events_in", st.eventsIn());
            f.put("events_out", st.eventsOut());
            f.put("seconds", st.nanos() / 1e9);
            f.put("events_per_second", st.nanos() > 0 ? st.eventsIn() / (st.nanos() / 1e9) : 0.0);
            f.put("dropped", st.filter().dropped().asMap());
            f.put("parameters", st.filter().parameters().values());
            stages.add(f);
        }
        s.put("filters", stages);
        s.put("outputs", ResultFiles.describe(outDir, files));
        Files.writeString(outDir.resolve("summary.json"), Json.write(s) + "\n");
        return s;
    }
}
