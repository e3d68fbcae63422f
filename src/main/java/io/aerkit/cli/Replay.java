package io.aerkit.cli;

import io.aerkit.io.Json;
import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.Result;
import io.aerkit.render.SliceRenderer;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Replays one recording through a chain: reader → chain → result files, optional PNG renders at
 * chosen times, then summary.json. The chain is initialised with the recording's sensor. Results
 * carry the recording's own timestamps. Memory: one batch, the chain's state and a sensor map per
 * render, whatever the file size. A recording cut short (see {@link #endsTheResult}) is a result:
 * its summary says {@code "status": "truncated"} with where and why, and how many events were read.
 */
final class Replay {
    /** Optional extras: render PNGs at these times (seconds after the first event) with this event window. */
    record Extras(List<Double> renderAtSeconds, long renderWindowUs, int renderScale, boolean plots) {
        static final Extras NONE = new Extras(List.of(), 10_000, 3, false);
    }

    /** A replay that failed part-way: the message, and how far it got. */
    static final class Failure extends IOException {
        final long eventsBefore;

        Failure(Throwable cause, long eventsBefore) {
            super(Main.message(cause), cause);
            this.eventsBefore = eventsBefore;
        }
    }

    private Replay() { }

    /**
     * Fails, naming {@code name} and the filter, when a recording gave no frames to an enabled
     * stage that needs them (a frame-seeded tracker): run, eval and bench all check it here.
     */
    static void requireFrames(String name, FilterChain chain, long frames) {
        if (frames > 0) return;
        for (FilterChain.Stage st : chain.stages()) {
            if (st.enabled() && st.filter().needsFrames()) {
                throw new IllegalArgumentException(name + ": the recording has no APS frames, and " + st.filter().name() + " needs them to find its features"
                        + " (a DAVIS recording with frames: AEDAT 4.0 with a FRME stream, AEDAT 2.0/3.1 with APS samples, or an ECD folder with images/)");
            }
        }
    }

    /** Hooks of a live run ({@code aerkit run --input tcp://...}); null for a file. */
    interface LiveHooks {
        /** The stream is open (its sensor known): open the --stream-out servers. */
        void opened(RecordingReader reader) throws IOException;

        /** Each output packet of the chain (valid only during the call). */
        void passed(io.aerkit.event.EventPacket p);

        /** After each batch went through the chain. */
        void processed(Batch b, RecordingReader reader);

        /** The summary's "live" member. */
        Map<String, Object> summary(RecordingReader reader);

        void close();
    }

    /** Opens what a replay reads. */
    interface Opener {
        RecordingReader open(ReadOptions options) throws IOException;
    }

    static Map<String, Object> run(Path input, FilterChain chain, Path outDir, ReadOptions options) throws IOException {
        return run(input, chain, outDir, options, Extras.NONE, BatchRunner.fingerprint(input), n -> { }, null);
    }

    /** Runs the replay and returns the summary (also written to {@code outDir/summary.json}). */
    /** @param progress told the number of events of each batch as it is read (for progress displays) */
    /** @param calibration the camera calibration of --calib (null: the recording's, if it carries one) */
    static Map<String, Object> run(Path input, FilterChain chain, Path outDir, ReadOptions options, Extras extras,
                                   Map<String, Object> fingerprint, java.util.function.LongConsumer progress,
                                   io.aerkit.camera.CameraCalibration calibration) throws IOException {
        return run(input.toString(), input, o -> Formats.open(input, o), chain, outDir, options, extras, fingerprint, progress, calibration, null);
    }

    /**
     * The replay of what {@code opener} opens, named {@code name} in the summary ({@code input}:
     * the file, or null for a live stream), with the hooks of a live run (or null).
     */
    static Map<String, Object> run(String name, Path input, Opener opener, FilterChain chain, Path outDir, ReadOptions options, Extras extras,
                                   Map<String, Object> fingerprint, java.util.function.LongConsumer progress,
                                   io.aerkit.camera.CameraCalibration calibration, LiveHooks live) throws IOException {
        try {
            return runOnce(name, input, opener, chain, outDir, options, extras, fingerprint, progress, calibration, live);
        } finally {
            if (live != null) live.close();
        }
    }

    private static Map<String, Object> runOnce(String name, Path input, Opener opener, FilterChain chain, Path outDir, ReadOptions options, Extras extras,
                                   Map<String, Object> fingerprint, java.util.function.LongConsumer progress,
                                   io.aerkit.camera.CameraCalibration calibration, LiveHooks live) throws IOException {
        long t0 = System.nanoTime();
        long[] counts = new long[5]; // events, events out, frames, imu, triggers
        long[] tFirstLast = {Long.MAX_VALUE, Long.MIN_VALUE};
        Map<String, Object> readerInfo = new LinkedHashMap<>();
        List<Path> files;
        List<String> renders = new ArrayList<>();
        List<String> plotFiles = List.of();
        Map<String, Object> histograms = Map.of();
        Map<String, Object> support = Map.of();
        RecordingFormatException stop = null;
        try (RecordingReader reader = opener.open(options)) {
            SensorGeometry g = reader.geometry();
            io.aerkit.camera.CameraCalibration calib = calibration != null ? calibration : reader.calibration().orElse(null);
            chain.initialize(g, calib);
            if (live != null) live.opened(reader);
            Renders r = extras.renderAtSeconds().isEmpty() ? null : new Renders(chain, g, extras, outDir, live);
            ResultPlots plots = extras.plots() ? new ResultPlots(chain) : null;
            SupportMeasures measures = new SupportMeasures(chain, g);
            java.util.function.Consumer<io.aerkit.event.EventPacket> out = measures.isEmpty()
                    ? p -> counts[1] += p.size() : p -> { counts[1] += p.size(); measures.events(p); };
            if (r != null) r.out = out;
            Batch batch = new Batch();
            try (ResultFiles rf = new ResultFiles(chain, outDir)) {
                try {
                    try {
                        readAll(reader, batch, chain, r, counts, progress, tFirstLast, out, live);
                    } catch (RecordingFormatException e) {
                        if (!endsTheResult(e, counts[0])) throw e;
                        stop = e; // a recording cut short or without its index: what was read is the result
                    }
                    chain.finish();
                    if (r != null) r.finish();
                    requireFrames(name, chain, counts[2]);
                    if (!measures.isEmpty()) support = measures.finish();
                } catch (IOException | RuntimeException e) {
                    throw new Failure(e, counts[0]);
                }
                files = rf.files();
            }
            if (r != null) renders.addAll(r.written);
            if (plots != null && !plots.isEmpty()) {
                plotFiles = plots.write(outDir, input != null ? input.getFileName().toString() : name);
                histograms = plots.data();
            }
            readerInfo.putAll(ReplayParts.readerInfo(reader, g, calib));
            if (live != null) readerInfo.put("live", live.summary(reader));
        }
        double wall = (System.nanoTime() - t0) / 1e9;
        ReplayParts.Counts c = new ReplayParts.Counts();
        c.events = counts[0];
        c.eventsOut = counts[1];
        c.frames = counts[2];
        c.imu = counts[3];
        c.triggers = counts[4];
        c.tFirst = tFirstLast[0];
        c.tLast = tFirstLast[1];
        Map<String, Object> s = ReplayParts.summary(name, ReplayParts.statusMembers(stop, input, counts[0]), fingerprint, readerInfo, c, wall, chain,
                ResultFiles.describe(outDir, files), new ReplayParts.Extras(renders, plotFiles, histograms, support));
        Files.writeString(outDir.resolve("summary.json"), Json.write(s) + "\n");
        return s;
    }

    /** "truncated at byte 1234 (line 3 of events.txt): reason", from a summary's truncation member. */
    static String truncationText(Map<?, ?> t) {
        String where = t.get("line") == null ? "" : " (line " + t.get("line") + (t.get("file") == null ? "" : " of " + Path.of(t.get("file").toString()).getFileName()) + ")";
        String reason = String.valueOf(t.get("reason"));
        return "truncated at byte " + t.get("offset") + where + ": " + (reason.startsWith("truncated: ") ? reason.substring(11) : reason);
    }

    /** Reads every batch through the chain (and the renders), counting events, frames, IMU samples, triggers and the time range. */
    private static void readAll(RecordingReader reader, Batch batch, FilterChain chain, Renders r, long[] counts,
                                java.util.function.LongConsumer progress, long[] tFirstLast,
                                java.util.function.Consumer<io.aerkit.event.EventPacket> out, LiveHooks live) throws IOException {
        while (reader.read(batch)) {
            counts[0] += batch.events().size();
            progress.accept(batch.events().size());
            counts[2] += batch.frames().size();
            counts[3] += batch.imu().size();
            counts[4] += batch.triggers().size();
            if (!batch.events().isEmpty()) {
                tFirstLast[0] = Math.min(tFirstLast[0], batch.events().firstTimestamp());
                tFirstLast[1] = Math.max(tFirstLast[1], batch.events().lastTimestamp());
            }
            if (r != null) r.process(batch, counts);
            else if (live == null) chain.process(batch, out);
            else chain.process(batch, p -> {
                out.accept(p);
                live.passed(p);
            });
            if (live != null) live.processed(batch, reader);
        }
    }

    /**
     * True when a reader's error ends the recording without spoiling what was read: a file cut
     * short after at least one complete event, or every event read and only the index missing. A
     * file with no complete event, and any other damage, is a failure.
     */
    static boolean endsTheResult(RecordingFormatException e, long eventsRead) {
        return e.kind() == RecordingFormatException.Kind.INDEX_UNREADABLE
                || e.kind() == RecordingFormatException.Kind.TRUNCATED && eventsRead > 0;
    }

    /**
     * Splits batches at the render times so that each picture shows the events of the window before
     * its time and, per stage and result type, the latest result at or before it.
     */
    private static final class Renders {
        private final FilterChain chain;
        private final LiveHooks live;
        private final SliceRenderer renderer;
        private final Extras extras;
        private final Path dir;
        private final List<Double> times;
        private final Map<String, Map<Class<?>, Result>> latest = new LinkedHashMap<>();
        private final Batch head = new Batch();
        private final Batch tail = new Batch();
        private final List<String> written = new ArrayList<>();
        private long origin = Long.MIN_VALUE;
        /** Counts (and measures) the chain's output; set by the replay. */
        java.util.function.Consumer<io.aerkit.event.EventPacket> out = p -> { };
        private int next;

        Renders(FilterChain chain, SensorGeometry g, Extras extras, Path outDir, LiveHooks live) {
            this.live = live;
            this.chain = chain;
            this.renderer = new SliceRenderer(g);
            this.extras = extras;
            this.dir = outDir.resolve("render");
            this.times = extras.renderAtSeconds().stream().sorted().toList();
            for (FilterChain.Stage s : chain.stages()) {
                Map<Class<?>, Result> m = new LinkedHashMap<>();
                latest.put(s.label(), m);
                s.filter().results().subscribeAll(r -> m.put(r.getClass(), r));
            }
        }

        void process(Batch b, long[] counts) throws IOException {
            if (origin == Long.MIN_VALUE && !b.isEmpty()) origin = b.firstTimestamp();
            Batch rest = b;
            while (next < times.size() && !rest.isEmpty()) {
                long t = origin + Math.round(times.get(next) * 1e6);
                if (rest.firstTimestamp() > t) { render(t); continue; }
                if (rest.lastTimestamp() <= t) break;
                Batch h = rest == head ? new Batch() : head;
                Batch tl = rest == tail ? new Batch() : tail;
                split(rest, t, h, tl);
                feed(h, counts);
                render(t);
                rest = tl;
            }
            feed(rest, counts);
        }

        private void feed(Batch b, long[] counts) {
            chain.process(b, p -> {
                out.accept(p);
                renderer.add(p);
                if (live != null) live.passed(p);
            });
        }

        void finish() throws IOException {
            while (next < times.size()) render(origin + Math.round(times.get(next) * 1e6));
        }

        private void render(long t) throws IOException {
            double sec = times.get(next++);
            for (FilterChain.Stage s : chain.stages()) {
                List<Result> rs = new ArrayList<>();
                for (Result r : latest.get(s.label()).values()) if (r.timeUs() <= t) rs.add(r);
                Path f = dir.resolve(String.format(Locale.ROOT, "%s_%.3fs.png", s.label(), sec));
                SliceRenderer.writePng(renderer.render(t, extras.renderWindowUs(), extras.renderScale(), rs), f);
                written.add(dir.getParent().relativize(f).toString());
            }
            if (chain.size() == 0) {
                Path f = dir.resolve(String.format(Locale.ROOT, "events_%.3fs.png", sec));
                SliceRenderer.writePng(renderer.render(t, extras.renderWindowUs(), extras.renderScale(), List.of()), f);
                written.add(dir.getParent().relativize(f).toString());
            }
        }

        /** Everything with time ≤ t into h, the rest into tl. */
        private static void split(Batch b, long t, Batch h, Batch tl) {
            h.clear();
            tl.clear();
            int cut = b.events().lowerBound(t + 1);
            h.events().addAll(b.events().slice(0, cut));
            tl.events().addAll(b.events().slice(cut, b.events().size()));
            for (var f : b.frames()) (f.timestampUs() <= t ? h : tl).frames().add(f);
            for (int i = 0; i < b.imu().size(); i++) (b.imu().t(i) <= t ? h : tl).imu().addFrom(b.imu(), i);
            for (int i = 0; i < b.triggers().size(); i++) (b.triggers().t(i) <= t ? h : tl).triggers().add(b.triggers().t(i), b.triggers().type(i));
        }
    }
}
