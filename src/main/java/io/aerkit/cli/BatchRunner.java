package io.aerkit.cli;

import io.aerkit.io.Json;
import io.aerkit.io.ReadOptions;
import io.aerkit.pipeline.FilterChain;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Supplier;

/**
 * Replays many recordings with {@code jobs} in parallel, each file in time order on one thread
 * with its own chain, each into its own output folder. A file that fails is recorded with its error
 * and does not stop the others; a file cut short is a result with status "truncated". With
 * {@code resume}, inputs whose folder holds a summary for the same unchanged input are skipped.
 */
final class BatchRunner {
    /** The outcome of one input. */
    record Outcome(InputExpander.Input input, Path outDir, String status, Map<String, Object> summary, String error, double seconds) { }

    private final Supplier<FilterChain> chains;
    private final ReadOptions options;
    private final int jobs;
    private final boolean resume;
    private final Replay.Extras extras;
    private final io.aerkit.camera.CameraCalibration calibration;

    BatchRunner(Supplier<FilterChain> chains, ReadOptions options, int jobs, boolean resume, Replay.Extras extras) {
        this(chains, options, jobs, resume, extras, null);
    }

    /** @param calibration the camera calibration of --calib for every input (before each recording's own), or null */
    BatchRunner(Supplier<FilterChain> chains, ReadOptions options, int jobs, boolean resume, Replay.Extras extras,
                io.aerkit.camera.CameraCalibration calibration) {
        this.calibration = calibration;
        this.chains = chains;
        this.options = options;
        this.jobs = jobs;
        this.resume = resume;
        this.extras = extras;
    }

    List<Outcome> run(List<InputExpander.Input> inputs, Path outRoot, boolean singleInPlace, Progress progress) throws InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Math.min(jobs, inputs.size())), r -> {
            Thread t = new Thread(r, "aerkit-job");
            t.setDaemon(true);
            return t;
        });
        long totalBytes = 0;
        for (InputExpander.Input in : inputs) totalBytes += size(in.path());
        progress.start(inputs.size(), totalBytes);
        List<Future<Outcome>> futures = new ArrayList<>();
        for (InputExpander.Input in : inputs) {
            Path dir = singleInPlace ? outRoot : outRoot.resolve(in.relativeName());
            futures.add(pool.submit(() -> runOne(in, dir, progress)));
        }
        List<Outcome> outcomes = new ArrayList<>();
        try {
            for (Future<Outcome> f : futures) {
                try {
                    outcomes.add(f.get());
                } catch (java.util.concurrent.ExecutionException e) {
                    throw new IllegalStateException("job crashed: " + e.getCause(), e.getCause());
                }
            }
        } finally {
            pool.shutdownNow();
        }
        progress.finish();
        return outcomes;
    }

    private Outcome runOne(InputExpander.Input in, Path dir, Progress progress) {
        long bytes = size(in.path());
        Map<String, Object> fingerprint = fingerprint(in.path());
        fingerprint.put("settings_sha256", settingsDigest());
        if (resume) {
            Map<String, Object> previous = SummaryFiles.readFlat(dir.resolve("summary.json"));
            // skipped only when the input and everything else that decides the outputs are as before
            if (previous != null && fingerprint.get("input_bytes").equals(previous.get("input_bytes"))
                    && fingerprint.get("input_modified_ms").equals(previous.get("input_modified_ms"))
                    && fingerprint.get("settings_sha256").equals(previous.get("settings_sha256"))) {
                Object status = previous.getOrDefault("status", "ok");
                progress.fileDone(in, bytes, "skipped");
                return new Outcome(in, dir, "ok".equals(status) ? "skipped" : "truncated".equals(status) ? "skipped-truncated" : "skipped-failed",
                        previous, (String) previous.get("error"), 0);
            }
        }
        long t0 = System.nanoTime();
        try {
            Files.createDirectories(dir);
            Files.deleteIfExists(dir.resolve("summary.json"));
            Map<String, Object> s = Replay.run(in.path(), chains.get(), dir, options, extras, fingerprint, progress::events, calibration);
            double secs = (System.nanoTime() - t0) / 1e9;
            String status = (String) s.get("status");
            progress.fileDone(in, bytes, status);
            return new Outcome(in, dir, status, s, null, secs);
        } catch (Exception | OutOfMemoryError e) {
            double secs = (System.nanoTime() - t0) / 1e9;
            String msg = Main.message(e);
            Map<String, Object> s = new LinkedHashMap<>();
            s.put("input", in.path().toString());
            s.put("status", "failed");
            s.put("error", msg);
            s.putAll(fingerprint);
            if (e instanceof Replay.Failure f) s.put("events_before_error", f.eventsBefore);
            try {
                Files.createDirectories(dir);
                Files.writeString(dir.resolve("summary.json"), Json.write(s) + "\n");
            } catch (IOException ignored) {
                // the failure is still reported in the overall summary
            }
            progress.fileDone(in, bytes, "failed");
            return new Outcome(in, dir, "failed", s, msg, secs);
        }
    }

    private String settings;

    /** {@link ReplayParts#settingsDigest} of this run (the chain, read options and --calib). */
    private synchronized String settingsDigest() {
        if (settings == null) settings = ReplayParts.settingsDigest(io.aerkit.pipeline.ChainFile.format(chains.get()), options, calibration);
        return settings;
    }

    static Map<String, Object> fingerprint(Path p) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("input_bytes", size(p));
        long mod;
        try { mod = Files.getLastModifiedTime(p).toMillis(); } catch (IOException e) { mod = -1; }
        m.put("input_modified_ms", mod);
        return m;
    }

    static long size(Path p) {
        try {
            if (Files.isDirectory(p)) {
                try (var s = Files.walk(p)) {
                    return s.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
                }
            }
            return Files.size(p);
        } catch (IOException e) {
            return 0;
        }
    }

    /**
     * Progress on a terminal: one line redrawn in place twice a second (files done, events/s, ETA
     * from the bytes of the finished files); elsewhere one plain log line per finished file.
     */
    static final class Progress {
        private final PrintWriter out;
        private final boolean terminal;
        private final boolean quiet;
        private final AtomicInteger done = new AtomicInteger();
        private final AtomicLong events = new AtomicLong();
        private final AtomicLong bytesDone = new AtomicLong();
        private java.util.concurrent.ScheduledExecutorService ticker;
        private int total;
        private long totalBytes;
        private long t0;

        Progress(PrintWriter out, boolean terminal, boolean quiet) {
            this.out = out;
            this.terminal = terminal;
            this.quiet = quiet;
        }

        void start(int files, long bytes) {
            total = files;
            totalBytes = bytes;
            t0 = System.nanoTime();
            if (terminal && !quiet) {
                ticker = Executors.newSingleThreadScheduledExecutor(r -> {
                    Thread t = new Thread(r, "aerkit-progress");
                    t.setDaemon(true);
                    return t;
                });
                ticker.scheduleAtFixedRate(this::draw, 500, 500, java.util.concurrent.TimeUnit.MILLISECONDS);
            }
        }

        /** Events read so far, from any job. */
        void events(long n) { events.addAndGet(n); }

        synchronized void fileDone(InputExpander.Input in, long bytes, String status) {
            done.incrementAndGet();
            bytesDone.addAndGet(bytes);
            if (quiet) return;
            if (terminal) {
                draw();
            } else {
                out.printf(Locale.ROOT, "[%d/%d] %s %s (%.1f M events/s overall, ETA %s)%n", done.get(), total, status,
                        in.relativeName(), rate() / 1e6, formatEta(eta()));
                out.flush();
            }
        }

        private double seconds() { return (System.nanoTime() - t0) / 1e9; }

        private double rate() {
            double s = seconds();
            return s > 0 ? events.get() / s : 0;
        }

        private double eta() {
            long b = bytesDone.get();
            return b > 0 && totalBytes > b ? seconds() * (totalBytes - b) / b : (b >= totalBytes ? 0 : Double.NaN);
        }

        private synchronized void draw() {
            int width = 30;
            int d = done.get();
            int filled = total == 0 ? width : (int) Math.round(width * (double) d / total);
            out.printf(Locale.ROOT, "\r[%s%s] %d/%d files  %,d events  %.1f M events/s  ETA %s   ", "#".repeat(filled),
                    " ".repeat(width - filled), d, total, events.get(), rate() / 1e6, formatEta(eta()));
            out.flush();
        }

        void finish() {
            if (ticker != null) ticker.shutdownNow();
            if (terminal && !quiet) {
                draw();
                out.println();
                out.flush();
            }
        }

        private static String formatEta(double s) {
            if (Double.isNaN(s)) return "?";
            long x = Math.round(s);
            return x >= 3600 ? String.format(Locale.ROOT, "%dh%02dm", x / 3600, (x % 3600) / 60)
                    : String.format(Locale.ROOT, "%dm%02ds", x / 60, x % 60);
        }
    }
}
