package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.FilterChain;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.function.Consumer;

/**
 * The playback thread: reads the recording, runs the filter chain, accumulates the display image
 * and hands immutable {@link Snapshot}s to a sink (the window) at most ~30 times a second. Every
 * change of the reader or the chain's structure is a command queued to this thread, so filters
 * only ever run here; parameters and enabled flags are volatile and are changed directly.
 *
 * <p>Pacing: each batch (the reader cuts 1 ms slices) is due at {@code (t − t_anchor) / speed}
 * after the wall-clock anchor; the thread sleeps until then. When it cannot keep up, the lag is
 * reported in the snapshot rather than events being skipped.
 */
public final class Player implements AutoCloseable {
    /** Reader slice: small enough for smooth slow motion, large enough to cost nothing at 10 M events/s. */
    static final long READ_SLICE_US = 1000;
    private static final long PUBLISH_NANOS = 33_000_000L;
    private static final long NONE = Long.MIN_VALUE;

    private final ConcurrentLinkedQueue<Runnable> commands = new ConcurrentLinkedQueue<>();
    private final Object wake = new Object();
    private final Thread thread;
    private final Consumer<Snapshot> sink;
    private final ResultStore results = new ResultStore();
    private final List<CompletableFuture<Snapshot>> waiting = new ArrayList<>();

    private volatile double speed = 1.0;
    private volatile long windowUs = 20_000;
    private volatile EventImage.Mode mode = EventImage.Mode.SLICE;
    private volatile boolean showFrames = true;
    private volatile boolean closed;

    private volatile FilterChain chain = new FilterChain();
    private RecordingReader reader;
    /** Decodes ahead while playing; null when stopped (then this thread may use the reader). */
    private Prefetcher prefetch;
    private volatile Path path;
    private String message;
    private EventImage image;
    private final Batch batch = new Batch();
    private boolean pending;
    /** Volatile: the duration scan reads it to stay out of playback's way. */
    private volatile boolean playing;
    private boolean atEnd;
    private boolean dirty = true;
    private long firstUs;
    private long nowUs;
    private long runTargetUs = NONE;
    private volatile long durationUs = -1;
    /** Wall time (ns) of the last moment playback waited for the clock or for a command; the duration scan gives way while it is old. */
    private volatile long lastIdleNanos = System.nanoTime();
    private final PlaybackClock clock = new PlaybackClock();
    private long lastPublishNanos;
    private volatile long eventsIn;
    private final RateMeter rates = new RateMeter();
    private final Opener opener;
    /** The open source is a live stream (played as it arrives; no seeking, no duration scan). */
    private boolean live;
    /** {@code --stream-out} of view: the servers' specs (empty: none), and the servers of the open source. */
    private volatile List<String> streamOutSpecs = List.of();
    private volatile io.aerkit.io.aedat4.Compression streamOutCompression = io.aerkit.io.aedat4.Compression.NONE;
    private volatile io.aerkit.io.dvnet.StreamOut streamOut;
    /** {@code --calib}: takes precedence over the recording's calibration; null when not given. */
    private volatile io.aerkit.camera.CameraCalibration calibrationOverride;
    /** The calibration of the chain file loaded from the menu (playback thread only); null: none. */
    private io.aerkit.camera.CameraCalibration chainCalibration;

    public Player(Consumer<Snapshot> sink) { this(sink, new Sources()); }

    public Player(Consumer<Snapshot> sink, Opener opener) {
        this.sink = sink;
        this.opener = opener;
        thread = new Thread(this::loop, "aerkit-playback");
        thread.setDaemon(true);
        thread.start();
    }

    private void submit(Runnable r) {
        commands.add(r);
        synchronized (wake) { wake.notifyAll(); }
    }

    /** Opens a recording (closing the current one); errors appear in the snapshot and in the future. */
    public CompletableFuture<Void> open(Path file) {
        CompletableFuture<Void> done = new CompletableFuture<>();
        submit(() -> {
            try {
                doOpen(file);
                done.complete(null);
            } catch (IOException | RuntimeException e) {
                message = file + ": " + (e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName());
                dirty = true;
                done.completeExceptionally(e);
            }
        });
        return done;
    }

    public void play() { submit(() -> { if (reader != null && !atEnd) { playing = true; reanchor(); } dirty = true; }); }
    public void pause() { submit(() -> { playing = false; dirty = true; }); }
    public void togglePlay() { submit(() -> { if (playing) playing = false; else if (reader != null && !atEnd) { playing = true; reanchor(); } dirty = true; }); }

    /** Advances by one display window and pauses. */
    public void step() { submit(() -> { if (reader != null) { playing = false; runTargetUs = nowUs + windowUs; } }); }

    /** Seeks to {@code relUs} after the first timestamp (paused state is kept). */
    public void seek(long relUs) { submit(() -> doSeek(firstUs + Math.max(0, relUs))); }

    /**
     * Plays as fast as possible to {@code relUs} after the first timestamp, pauses there and
     * completes with the snapshot published at that point (or at the end of the recording).
     */
    public CompletableFuture<Snapshot> runTo(long relUs) {
        CompletableFuture<Snapshot> f = new CompletableFuture<>();
        submit(() -> {
            playing = false;
            runTargetUs = firstUs + relUs;
            waiting.add(f);
            if (reader == null || atEnd) finishWaiting(publish());
        });
        return f;
    }

    /** Plays from the current position to the end at the current speed; completes at the end. */
    public CompletableFuture<Snapshot> runToEndPlaying() {
        CompletableFuture<Snapshot> f = new CompletableFuture<>();
        submit(() -> {
            waiting.add(f);
            if (reader == null || atEnd) finishWaiting(publish());
            else { playing = true; reanchor(); clock.clearStatistics(); }
        });
        return f;
    }

    /** Runs {@code op} on the playback thread between batches (chain structure changes), then {@code after} on the EDT. */
    public void edit(Consumer<FilterChain> op, Runnable after) {
        submit(() -> {
            op.accept(chain);
            results.attach(chain);
            dirty = true;
            if (after != null) javax.swing.SwingUtilities.invokeLater(after);
        });
    }

    /**
     * The camera calibration given on the command line (null: none), used for the recordings opened
     * from now on instead of the one they carry.
     */
    public void setCalibration(io.aerkit.camera.CameraCalibration c) { calibrationOverride = c; }

    /** Replaces the chain (e.g. loaded from a chain file), initialising it for the open recording. */
    public void setChain(FilterChain c, Runnable after) { setChain(c, null, after); }

    /**
     * Replaces the chain with one loaded from a chain file whose {@code calib} line gave
     * {@code chainCalibration} (null: none). It applies after {@code --calib} and before the
     * recording's own, as on the command line. The new chain is initialised before it replaces the
     * old one: a chain that cannot start (undistort without a calibration) is reported and the
     * old chain stays.
     */
    public void setChain(FilterChain c, io.aerkit.camera.CameraCalibration chainCalibration, Runnable after) {
        submit(() -> {
            io.aerkit.camera.CameraCalibration cal = reader == null ? null : effectiveCalibration(chainCalibration);
            if (image != null) c.initialize(reader.geometry(), cal);
            this.chainCalibration = chainCalibration;
            chain = c;
            results.clear();
            results.attach(chain);
            dirty = true;
            if (after != null) javax.swing.SwingUtilities.invokeLater(after);
        });
    }

    private io.aerkit.camera.CameraCalibration effectiveCalibration(io.aerkit.camera.CameraCalibration fromChain) {
        io.aerkit.camera.CameraCalibration c = calibrationOverride != null ? calibrationOverride
                : fromChain != null ? fromChain : reader.calibration().orElse(null);
        chainRunsWith = c;
        return c;
    }

    /** The calibration the chain was last initialised with (null: none), for Export Chain. */
    private volatile io.aerkit.camera.CameraCalibration chainRunsWith;

    /** The camera calibration the chain runs with now: {@code --calib}, the chain file's, or the recording's; null when none. */
    public io.aerkit.camera.CameraCalibration calibration() { return chainRunsWith; }

    /**
     * Serves the chain's passed events (and frames, IMU, triggers by spec) as DV network streams
     * while a source plays ({@code view --stream-out}); applies from the next source opened.
     */
    public void setStreamOut(List<String> specs, io.aerkit.io.aedat4.Compression compression) {
        streamOutSpecs = List.copyOf(specs);
        streamOutCompression = compression;
    }

    /** Clients connected now to the {@code --stream-out} servers (any thread). */
    int streamOutClients() {
        io.aerkit.io.dvnet.StreamOut o = streamOut;
        int n = 0;
        if (o != null) for (io.aerkit.io.dvnet.DvStreamServer s : o.servers()) n += s.clientCount();
        return n;
    }

    /** Resets one stage's state and forgets its results. */
    public void resetStage(FilterChain.Stage s) { submit(() -> { s.filter().reset(); results.clearStage(s.label()); dirty = true; }); }

    /** The current chain (read-only use outside the playback thread: stages(), parameters, enabled flags). */
    public FilterChain chain() { return chain; }

    /** Playback speed factor; {@link Double#POSITIVE_INFINITY} for as fast as possible. */
    public void setSpeed(double s) { speed = s; submit(this::reanchor); }
    public double speed() { return speed; }
    public void setWindowUs(long us) { windowUs = Math.max(1, us); submit(() -> dirty = true); }
    public long windowUs() { return windowUs; }
    public void setMode(EventImage.Mode m) { mode = m; submit(() -> dirty = true); }
    public EventImage.Mode mode() { return mode; }
    public void setShowFrames(boolean b) { showFrames = b; submit(() -> dirty = true); }
    public boolean showFrames() { return showFrames; }
    /** The largest lag behind the wall clock seen while playing at a finite speed (µs). */
    public long maxLagUs() { return clock.maxLagUs(); }
    public long eventsIn() { return eventsIn; }
    /** How often playback fell more than 1 s behind and restarted its clock (see {@link #maxLagUs}). */
    public long stalls() { return clock.stalls(); }

    @Override
    public void close() {
        submit(() -> { closed = true; closeReader(); });
        try { thread.join(2000); } catch (InterruptedException e) { Thread.currentThread().interrupt(); }
    }

    private void loop() {
        while (true) {
            Runnable c;
            while ((c = commands.poll()) != null) {
                try {
                    c.run();
                } catch (RuntimeException e) {
                    // a chain edit that fails (a filter that cannot start, e.g. undistort without a
                    // calibration) is reported in the status line; playback goes on
                    message = e.getMessage() != null ? e.getMessage() : e.toString();
                    dirty = true;
                }
            }
            if (closed) return;
            boolean running = reader != null && !atEnd && (playing || runTargetUs != NONE);
            if (!running) {
                if (dirty) publish();
                sleepNanos(100_000_000L);
                continue;
            }
            Batch b;
            if (pending) {
                b = batch;
                pending = false;
            } else {
                if (prefetch == null) prefetch = new Prefetcher(reader);
                try {
                    b = prefetch.take(20);
                } catch (InterruptedException e) {
                    return;
                }
                if (b == null) continue;   // decoding is behind: look at the commands, then wait again
                if (prefetch.isEnd(b)) {
                    endOfRecording(prefetch.error());
                    continue;
                }
            }
            try {
                process(b);
            } catch (RuntimeException e) {
                // a failing plug-in must not take the window down: stop here and say which filter broke
                playing = false;
                runTargetUs = NONE;
                message = culprit(e) + " failed at t = " + Timeline.seconds(b.lastTimestamp() - firstUs) + ": " + e
                        + (e.getStackTrace().length > 0 ? " at " + e.getStackTrace()[0] : "");
                finishWaiting(publish());
                continue;
            } finally {
                if (b != batch) prefetch.recycle(b);
            }
            if (runTargetUs != NONE && nowUs >= runTargetUs) {
                runTargetUs = NONE;
                finishWaiting(publish());
                continue;
            }
            if (playing) pace();
            if (System.nanoTime() - lastPublishNanos >= PUBLISH_NANOS) publish();
        }
    }

    private void process(Batch b) {
        eventsIn += b.events().size();
        rates.countInput(b.events().size());
        io.aerkit.io.dvnet.StreamOut out = streamOut;
        if (out == null) chain.process(b, image::accumulate);
        else {
            chain.process(b, p -> {
                image.accumulate(p);
                out.events(p);
            });
            out.aux(b);
        }
        for (Frame f : b.frames()) image.acceptFrame(f);
        long last = b.lastTimestamp();
        if (last != Long.MIN_VALUE && last > nowUs) nowUs = last;
        dirty = true;
    }

    /** The stage whose filter class appears in the stack trace (plug-ins are not known by name here). */
    private String culprit(RuntimeException e) {
        for (StackTraceElement el : e.getStackTrace()) {
            for (FilterChain.Stage s : chain.stages()) {
                if (el.getClassName().equals(s.filter().getClass().getName())) return "filter " + s.label();
            }
        }
        return "a filter";
    }

    private void pace() {
        if (live) return; // a live stream arrives in real time: show it as it comes
        long wait = clock.untilDue(nowUs, speed);
        while (wait > 0 && commands.isEmpty() && !closed) {
            sleepNanos(Math.min(wait, 20_000_000L));
            wait = clock.untilDue(nowUs, speed);
        }
    }

    private void reanchor() { clock.restart(nowUs); }

    private void sleepNanos(long nanos) {
        lastIdleNanos = System.nanoTime();
        synchronized (wake) {
            if (!commands.isEmpty()) return;
            try {
                wake.wait(Math.max(1, nanos / 1_000_000L), (int) (nanos % 1_000_000L));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                closed = true;
            }
        }
    }

    private void endOfRecording(String error) {
        atEnd = true;
        playing = false;
        runTargetUs = NONE;
        if (error != null) message = path + ": " + error;
        chain.finish();
        if (durationUs < 0) durationUs = nowUs - firstUs;
        finishWaiting(publish());
    }

    private void finishWaiting(Snapshot s) {
        for (CompletableFuture<Snapshot> f : waiting) f.complete(s);
        waiting.clear();
    }

    private void doOpen(Path file) throws IOException {
        closeReader();
        image = null;
        path = file;
        message = null;
        live = opener.isLive(file);
        // a live stream is read packet by packet (the reader returns what arrived), not in slices
        reader = opener.open(file, live ? ReadOptions.byCount(1 << 16) : new ReadOptions(1 << 16, READ_SLICE_US));
        SensorGeometry g = reader.geometry();
        image = new EventImage(g);
        if (!streamOutSpecs.isEmpty()) streamOut = io.aerkit.io.dvnet.StreamOut.open(streamOutSpecs, g, streamOutCompression);
        // --calib first, then the loaded chain file's calib line, then what the recording carries, else none
        chain.initialize(g, effectiveCalibration(chainCalibration));
        results.clear();
        results.attach(chain);
        atEnd = false;
        playing = false;
        pending = reader.read(batch);
        firstUs = pending ? batch.firstTimestamp() : 0;
        nowUs = firstUs;
        rates.restart(firstUs);
        eventsIn = 0;
        clock.clearStatistics();
        atEnd = !pending;
        if (live) {
            durationUs = -1; // the timeline grows with the stream
            playing = pending;
            reanchor();
        } else {
            startDurationScan(file);
        }
        dirty = true;
    }

    private void doSeek(long targetUs) {
        if (reader == null) return;
        if (live) {
            message = path + ": a live stream cannot seek";
            dirty = true;
            return;
        }
        stopPrefetch();
        try {
            if (reader.canSeek()) {
                reader.seek(targetUs);
                pending = false;
            } else {
                // no index: re-open and skip whole batches (unfiltered) up to the target
                reader.close();
                reader = opener.open(path, new ReadOptions(1 << 16, READ_SLICE_US));
                pending = false;
                while (reader.read(batch)) {
                    if (batch.lastTimestamp() >= targetUs) { pending = true; break; }
                }
            }
            atEnd = false;
            chain.reset();
            image.clear();
            results.clear();
            nowUs = targetUs;
            rates.restart(targetUs);
            reanchor();
            message = null;
        } catch (IOException | RuntimeException e) {
            message = path + ": seek failed: " + e.getMessage();
        }
        dirty = true;
    }

    private void stopPrefetch() {
        if (prefetch == null) return;
        prefetch.stop();
        prefetch = null;
    }

    private void closeReader() {
        // a live stream's read waits for the next packet: end the stream first so that the prefetch thread returns
        if (reader instanceof io.aerkit.io.dvnet.DvStreamReader d) d.stop();
        stopPrefetch();
        if (streamOut != null) {
            streamOut.close(io.aerkit.io.dvnet.StreamOut.CLOSE_WAIT_MS * 2 + 1000);
            streamOut = null;
        }
        if (reader == null) return;
        try { reader.close(); } catch (IOException ignored) {
            // closing a read-only file cannot lose data; nothing to report
        }
        reader = null;
    }

    private void startDurationScan(Path file) {
        durationUs = opener.knownDurationUs(file);
        if (durationUs >= 0) return;
        long first = firstUs;
        // the scan gives way while playback runs or has not idled for 200 ms (see DurationScan)
        DurationScan.start(opener, file, () -> path == file,
                () -> playing || System.nanoTime() - lastIdleNanos > 200_000_000L,
                last -> durationUs = last - first);
    }

    private Snapshot publish() {
        lastPublishNanos = System.nanoTime();
        dirty = false;
        Snapshot s;
        if (image == null) {
            s = new Snapshot(null, path == null ? "" : path.getFileName().toString(), "", 0, -1, false, false, 0, 0,
                    List.of(), List.of(), message);
        } else {
            List<Snapshot.StageStat> stats = rates.measure(chain, nowUs);
            Set<String> disabled = new HashSet<>();
            for (Snapshot.StageStat st : stats) if (!st.enabled()) disabled.add(st.label());
            long trail = Math.max(50_000, 5 * windowUs);
            s = new Snapshot(image.render(nowUs, windowUs, mode, showFrames), path.getFileName().toString(), reader.format(),
                    nowUs - firstUs, durationUs, playing, atEnd, rates.inputRate(), playing ? clock.lagUs() : 0,
                    stats, results.overlays(nowUs, trail, disabled, image.width(), image.height()), message);
        }
        sink.accept(s);
        return s;
    }
}
