package io.aerkit.cli;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.ResultKind;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The parts of {@code aerkit run}'s replay that another runner of the same chains reuses so that
 * its output folders hold the same files with the same content: the inputs a directory expands to
 * and their folder names, the result files' names, the summary.json members. The Flink job
 * (module aerkit-flink) reads, filters and writes on its own task threads and composes its files
 * from these.
 */
public final class ReplayParts {
    private ReplayParts() { }

    /** One recording and the name of its output folder (its path relative to the argument's root). */
    public record Input(Path path, String relativeName) { }

    /** The recordings that {@code aerkit run ARG...} replays, in its order. */
    public static List<Input> expand(List<String> args) throws IOException {
        InputExpander ex = new InputExpander();
        for (String a : args) ex.add(a);
        List<Input> r = new ArrayList<>();
        for (InputExpander.Input in : ex.inputs()) r.add(new Input(in.path(), in.relativeName()));
        return r;
    }

    /** One result file: what a stage's kind is written to, relative to the output folder. */
    public record ResultFile(FilterChain.Stage stage, ResultKind<?> kind, String relativePath) { }

    /**
     * The result files of a chain, in chain order: each kind into its fixed file name, or, when two
     * stages emit the same kind, into {@code <stage-label>/<file>}.
     */
    public static List<ResultFile> resultFiles(FilterChain chain) {
        Map<String, Integer> kindCount = new HashMap<>();
        for (FilterChain.Stage s : chain.stages()) {
            for (ResultKind<?> k : s.filter().results().kinds()) kindCount.merge(k.fileName(), 1, Integer::sum);
        }
        List<ResultFile> r = new ArrayList<>();
        for (FilterChain.Stage s : chain.stages()) {
            for (ResultKind<?> k : s.filter().results().kinds()) {
                r.add(new ResultFile(s, k, kindCount.get(k.fileName()) > 1 ? s.label() + "/" + k.fileName() : k.fileName()));
            }
        }
        return r;
    }

    /** The input's size and modification time (summary.json members that --resume compares). */
    public static Map<String, Object> fingerprint(Path input) { return BatchRunner.fingerprint(input); }

    /**
     * summary.json's {@code settings_sha256}, which --resume compares too: SHA-256 over what decides
     * a recording's result files besides the recording, the chain in ChainFile form (every filter,
     * flag and parameter value), the read options (format options in name order) and the
     * calibration given for every input (null: none). Rendering options are not in it.
     */
    public static String settingsDigest(String chainFileText, io.aerkit.io.ReadOptions options, io.aerkit.camera.CameraCalibration calibration) {
        String text = chainFileText + "\nmaxEvents " + options.maxEvents() + "\nsliceUs " + options.sliceUs()
                + "\nformat options " + new java.util.TreeMap<>(options.formatOptions())
                + "\ncalib " + (calibration == null ? "none" : calibration + " #" + calibration.hashCode());
        try {
            byte[] h = java.security.MessageDigest.getInstance("SHA-256").digest(text.getBytes(java.nio.charset.StandardCharsets.UTF_8));
            return java.util.HexFormat.of().formatHex(h);
        } catch (java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * True when a reader's error ends the recording without spoiling what was read (a file cut
     * short after at least one complete event, or only the index missing).
     */
    public static boolean endsTheResult(RecordingFormatException e, long eventsRead) { return Replay.endsTheResult(e, eventsRead); }

    /** Fails naming {@code name} and the filter when a stage that needs APS frames got none. */
    public static void requireFrames(String name, FilterChain chain, long frames) { Replay.requireFrames(name, chain, frames); }

    /** The summary members describing the reader: format, camera, size, drops, adjustments, calibration. */
    public static Map<String, Object> readerInfo(RecordingReader reader, SensorGeometry g, CameraCalibration calib) {
        return readerInfo(reader.format(), g, reader.dropped().asMap(), reader.adjusted().asMap(), calib);
    }

    /** The same from the reader's format name, drop and adjustment counts. */
    public static Map<String, Object> readerInfo(String format, SensorGeometry g, Map<String, Long> dropped, Map<String, Long> adjusted,
                                                 CameraCalibration calib) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("format", format);
        m.put("camera", g.camera());
        m.put("width", g.width());
        m.put("height", g.height());
        m.put("dropped", dropped);
        if (!adjusted.isEmpty()) m.put("adjusted", adjusted);
        if (calib != null) m.put("calibration", CalibrationOption.describe(calib.withSizeOf(g)));
        return m;
    }

    /** One readable line for an exception, as {@code aerkit run} reports it. */
    public static String message(Throwable t) { return Main.message(t); }

    /**
     * The "status" member and, for a recording that ended early ({@code stop}, or null), its
     * "truncation" or "note" member. {@code input} is the file (null for a live stream).
     */
    public static Map<String, Object> statusMembers(RecordingFormatException stop, Path input, long eventsRead) {
        Map<String, Object> s = new LinkedHashMap<>();
        boolean truncated = stop != null && stop.kind() == RecordingFormatException.Kind.TRUNCATED;
        s.put("status", truncated ? "truncated" : "ok");
        if (truncated) {
            Map<String, Object> t = new LinkedHashMap<>();
            if (input == null) t.put("stream", stop.source());
            else if (!stop.file().equals(input)) t.put("file", stop.file().toString());
            t.put("offset", stop.offset());
            if (stop.line() >= 0) t.put("line", stop.line());
            t.put("reason", stop.problem());
            t.put("events_read", eventsRead);
            s.put("truncation", t);
        } else if (stop != null) {
            s.put("note", "the file's index is missing or unreadable (byte " + stop.offset() + ": " + stop.problem() + "); no events were lost, every packet was read");
        }
        return s;
    }

    /** What a replay counted: events in and out, frames, IMU samples, triggers and the events' time range. */
    public static final class Counts {
        public long events;
        public long eventsOut;
        public long frames;
        public long imu;
        public long triggers;
        public long tFirst = Long.MAX_VALUE;
        public long tLast = Long.MIN_VALUE;
    }

    /** Extras of a summary that only some replays have (renders, plots, segment support); empty when none. */
    public record Extras(List<String> renders, List<String> plots, Map<String, Object> histograms, Map<String, Object> support) {
        public static final Extras NONE = new Extras(List.of(), List.of(), Map.of(), Map.of());
    }

    /**
     * summary.json of one replay, member for member as {@code aerkit run} writes it.
     *
     * @param status  from {@link #statusMembers}
     * @param outputs result file (relative path) → its size in bytes, in chain order
     * @param wall    the replay's wall-clock seconds (the timing members derive from it and from the stages' times)
     */
    public static Map<String, Object> summary(String name, Map<String, Object> status, Map<String, Object> fingerprint,
                                              Map<String, Object> readerInfo, Counts c, double wall, FilterChain chain,
                                              Map<String, Object> outputs, Extras extras) {
        Map<String, Object> s = new LinkedHashMap<>();
        s.put("input", name);
        s.putAll(status);
        s.putAll(fingerprint);
        s.putAll(readerInfo);
        s.put("events", c.events);
        s.put("frames", c.frames);
        s.put("imu", c.imu);
        s.put("triggers", c.triggers);
        s.put("t_first_us", c.events > 0 ? c.tFirst : null);
        s.put("t_last_us", c.events > 0 ? c.tLast : null);
        s.put("events_out", c.eventsOut);
        s.put("wall_seconds", wall);
        s.put("events_per_second", wall > 0 ? c.events / wall : 0.0);
        double recordingS = c.events > 1 ? (c.tLast - c.tFirst) / 1e6 : 0;
        // recording time over processing time: above 1, the chain keeps up with the sensor
        s.put("real_time_factor", wall > 0 ? recordingS / wall : 0.0);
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
            f.put("real_time_factor", st.nanos() > 0 ? recordingS / (st.nanos() / 1e9) : 0.0);
            f.put("dropped", st.filter().dropped().asMap());
            f.put("parameters", st.filter().parameters().values());
            stages.add(f);
        }
        s.put("filters", stages);
        s.put("outputs", outputs);
        if (!extras.renders().isEmpty()) s.put("renders", extras.renders());
        if (!extras.plots().isEmpty()) s.put("plots", extras.plots());
        if (!extras.histograms().isEmpty()) s.put("segment_length_histograms", extras.histograms());
        if (!extras.support().isEmpty()) s.put("segment_support", extras.support());
        return s;
    }

    /** The summary.json members whose values depend on timing, which no two runs share. */
    public static final List<String> TIMING_MEMBERS = List.of("wall_seconds", "events_per_second", "real_time_factor");

    /** The same, in each element of "filters". */
    public static final List<String> STAGE_TIMING_MEMBERS = List.of("seconds", "events_per_second", "real_time_factor");
}
