package io.aerkit.flink;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.cli.ReplayParts;
import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.Json;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.pipeline.StateWriter;
import org.apache.flink.api.connector.source.Boundedness;
import org.apache.flink.api.connector.source.ReaderOutput;
import org.apache.flink.api.connector.source.Source;
import org.apache.flink.api.connector.source.SourceOutput;
import org.apache.flink.api.connector.source.SourceReader;
import org.apache.flink.api.connector.source.SourceReaderContext;
import org.apache.flink.api.connector.source.SplitEnumerator;
import org.apache.flink.api.connector.source.SplitEnumeratorContext;
import org.apache.flink.core.io.InputStatus;
import org.apache.flink.core.io.SimpleVersionedSerializer;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;

/**
 * A Flink source over recordings (and live DV network streams): one split per recording, read with aerkit's readers
 * (any format {@link Formats} detects) batch by batch, each batch a {@link Chunk} whose event
 * time is its last event's timestamp (watermarks are generated per split, i.e. per recording,
 * whose clocks are unrelated). A reader works on one recording at a time and asks the enumerator
 * for the next when it is done, so recordings spread over the source's parallel readers.
 *
 * <p>A split's state is how many chunks it emitted; restored, the reader opens the recording
 * again and skips them (aerkit's readers batch a file the same way every time), so nothing is
 * emitted twice or lost.
 */
public final class RecordingSource implements Source<Chunk, RecordingSplit, List<RecordingSplit>> {
    private static final long serialVersionUID = 1L;

    /**
     * The job's max parallelism (its number of key groups): a reader stamps its chunks with a key
     * of its own subtask's key groups ({@link #routeKey}), so the chain operator, chained to the
     * source without a shuffle, holds the keyed state of the recordings its reader reads.
     */
    public static final int MAX_PARALLELISM = 128;

    /** The smallest non-negative key that Flink's key groups place on subtask {@code index} of {@code parallelism}. */
    static int routeKey(int index, int parallelism) {
        for (int k = 0; ; k++) {
            if (org.apache.flink.runtime.state.KeyGroupRangeAssignment.assignKeyToParallelOperator(k, MAX_PARALLELISM, parallelism) == index) return k;
        }
    }

    private final List<RecordingSplit> splits;
    /** How a live stream is read. */
    private final LiveOptions live;
    private final int maxEvents;
    /** The --calib calibration, as {@link BatchCodec} bytes (a calibration is not Serializable). */
    private final byte[] calibrationBytes;

    /**
     * @param maxEvents   events per batch (aerkit run reads {@link ReadOptions#DEFAULT})
     * @param calibration the calibration of --calib for every recording (before each one's own), or null
     */
    public RecordingSource(List<ReplayParts.Input> inputs, int maxEvents, CameraCalibration calibration) {
        this(inputs, List.of(), LiveOptions.DEFAULT, maxEvents, calibration);
    }

    /**
     * Recordings and live DV network streams ({@code tcp://HOST:PORT}, {@code unix:/path}, or several
     * servers of one camera joined by commas, as {@code aerkit run --input} takes them): one split
     * per camera, read until its stream ends, its output folder named after the address
     * ({@link #folderName}).
     *
     * @param live how a stream is read ({@code aerkit run}'s --live-overflow, --live-queue,
     *             --reconnect-s, --stall-s)
     */
    public RecordingSource(List<ReplayParts.Input> inputs, List<String> streams, LiveOptions live, int maxEvents,
                           CameraCalibration calibration) {
        List<RecordingSplit> s = new ArrayList<>();
        for (ReplayParts.Input in : inputs) s.add(new RecordingSplit(in.path().toString(), in.relativeName(), 0));
        for (String a : streams) {
            if (!isStream(a)) throw new IllegalArgumentException(a + ": not a DV network stream (tcp://HOST:PORT or unix:/path)");
            s.add(new RecordingSplit(a, folderName(a), 0));
        }
        this.splits = s;
        this.live = live;
        this.maxEvents = maxEvents;
        StateWriter w = new StateWriter();
        BatchCodec.writeCalibration(w, calibration);
        this.calibrationBytes = w.toByteArray();
    }

    /** True for a live DV network stream's address (one server or several joined by commas). */
    public static boolean isStream(String input) {
        return input.startsWith("tcp://") || input.startsWith("unix:");
    }

    /** The output folder of a stream: its address with every character but letters, digits, '.', '-' as '_'. */
    public static String folderName(String address) {
        return address.replaceAll("[^A-Za-z0-9.-]", "_");
    }

    /** Bounded over recordings; with a live stream, unbounded (it ends when every stream ended). */
    @Override
    public Boundedness getBoundedness() {
        for (RecordingSplit s : splits) if (isStream(s.path)) return Boundedness.CONTINUOUS_UNBOUNDED;
        return Boundedness.BOUNDED;
    }

    @Override
    public SourceReader<Chunk, RecordingSplit> createReader(SourceReaderContext ctx) {
        CameraCalibration c = BatchCodec.readCalibration(new io.aerkit.pipeline.StateReader(calibrationBytes, "--calib"));
        return new Reader(ctx, new ReadOptions(maxEvents, 0), c, live);
    }

    @Override
    public SplitEnumerator<RecordingSplit, List<RecordingSplit>> createEnumerator(SplitEnumeratorContext<RecordingSplit> ctx) {
        return new Enumerator(ctx, new ArrayList<>(splits));
    }

    @Override
    public SplitEnumerator<RecordingSplit, List<RecordingSplit>> restoreEnumerator(SplitEnumeratorContext<RecordingSplit> ctx,
                                                                                   List<RecordingSplit> remaining) {
        return new Enumerator(ctx, new ArrayList<>(remaining));
    }

    @Override
    public SimpleVersionedSerializer<RecordingSplit> getSplitSerializer() { return new RecordingSplit.Serializer(); }

    @Override
    public SimpleVersionedSerializer<List<RecordingSplit>> getEnumeratorCheckpointSerializer() { return new RecordingSplit.ListSerializer(); }

    /** Hands out the recordings one at a time, to whichever reader asks; takes back those of a failed reader. */
    static final class Enumerator implements SplitEnumerator<RecordingSplit, List<RecordingSplit>> {
        private final SplitEnumeratorContext<RecordingSplit> ctx;
        private final Deque<RecordingSplit> remaining;

        Enumerator(SplitEnumeratorContext<RecordingSplit> ctx, List<RecordingSplit> remaining) {
            this.ctx = ctx;
            this.remaining = new ArrayDeque<>(remaining);
        }

        @Override
        public void start() { }

        @Override
        public void handleSplitRequest(int subtask, String host) {
            RecordingSplit s = remaining.poll();
            if (s != null) ctx.assignSplit(s, subtask);
            else ctx.signalNoMoreSplits(subtask);
        }

        @Override
        public void addSplitsBack(List<RecordingSplit> back, int subtask) {
            for (int i = back.size() - 1; i >= 0; i--) remaining.addFirst(back.get(i));
        }

        @Override
        public void addReader(int subtask) { }

        @Override
        public List<RecordingSplit> snapshotState(long checkpointId) { return new ArrayList<>(remaining); }

        @Override
        public void close() { }
    }

    /**
     * Reads its splits one after the other, one chunk per {@link #pollNext}. A recording is read on
     * the task's thread (a file does not block). A live stream is read by a thread of its own
     * ({@link LiveFetch}: connecting and waiting for packets block) into a bounded queue of
     * {@link #LIVE_QUEUE_CHUNKS} chunks; {@link #pollNext} takes from it and says
     * NOTHING_AVAILABLE when it is empty, {@link #isAvailable} completes when a chunk arrives, so
     * an idle or unreachable camera holds back neither checkpoint barriers nor cancellation. When
     * the chain is slower than the camera, the queue fills, the thread stops reading, and the
     * stream's own queue (LiveOptions.queuePackets) fills: then the connection blocks or drops
     * and counts, per LiveOptions.overflow, as {@code aerkit run --live-overflow} does.
     */
    static final class Reader implements SourceReader<Chunk, RecordingSplit> {
        /** chunks a live stream's thread may hold ready for the task */
        static final int LIVE_QUEUE_CHUNKS = 4;
        private final SourceReaderContext ctx;
        /** the key of this reader's chunks ({@link #routeKey}) */
        private final int route;
        private final ReadOptions options;
        private final CameraCalibration calibration;
        private final LiveOptions live;
        private final Deque<RecordingSplit> pending = new ArrayDeque<>();
        private boolean noMoreSplits;
        /** guards {@link #available} between the task's thread and a live stream's thread */
        private final Object lock = new Object();
        private volatile CompletableFuture<Void> available = new CompletableFuture<>();
        private Open current;
        /** the thread reading {@link #current} when it is a live stream, else null */
        private LiveFetch fetch;
        private ReaderOutput<Chunk> currentOutput;
        /** of a live stream: the last chunk emitted (its seq) and the reader's drops when it was read */
        private long liveNext;
        private Map<String, Long> liveDrops = Map.of();

        Reader(SourceReaderContext ctx, ReadOptions options, CameraCalibration calibration, LiveOptions live) {
            this.ctx = ctx;
            this.route = routeKey(ctx.getIndexOfSubtask(), ctx.currentParallelism());
            this.live = live;
            this.options = options;
            this.calibration = calibration;
        }

        /** The recording being read: its reader, where it is, what it counted. */
        private final class Open {
            final RecordingSplit split;
            /** a live stream: opened again after a restore, it goes on from what arrives then (a socket cannot be replayed) */
            final boolean stream;
            /** the file (null for a stream) */
            final Path file;
            final SourceOutput<Chunk> out;
            final Batch batch = new Batch();
            RecordingReader reader;
            long emitted;
            long events;
            boolean ended;
            /** The error that ended it early: a failure, or a truncation with its summary members. */
            Map<String, Object> end = new LinkedHashMap<>();

            Open(RecordingSplit split, ReaderOutput<Chunk> output) {
                this.split = split;
                this.stream = isStream(split.path);
                this.file = stream ? null : Path.of(split.path);
                this.out = output.createOutputForSplit(split.splitId());
                this.emitted = 0;
            }

            /** Opens the recording and skips the chunks a restored split had emitted. */
            void open() {
                try {
                    if (stream) {
                        reader = new DvStreamReader(split.path, options, live);
                        emitted = split.emitted; // restored: the header was sent, the batches go on from now
                        return;
                    }
                    reader = Formats.open(file, options);
                    for (long i = 1; i < split.emitted && !ended; i++) {
                        if (!readBatch()) ended = true;
                        emitted++;
                    }
                    if (split.emitted > 0) emitted++; // the header
                } catch (IOException | RuntimeException e) {
                    fail(e, false);
                }
            }

            /** Reads the next batch; false at the end (or on an error, recorded in {@link #end}). */
            boolean readBatch() {
                try {
                    if (reader.read(batch)) {
                        events += batch.events().size();
                        return true;
                    }
                    end.put("status", ReplayParts.statusMembers(null, file, events));
                } catch (RecordingFormatException e) {
                    if (ReplayParts.endsTheResult(e, events)) end.put("status", ReplayParts.statusMembers(e, file, events));
                    else fail(e, true);
                } catch (IOException | RuntimeException e) {
                    fail(e, true);
                }
                return false;
            }

            void fail(Exception e, boolean reading) {
                end.clear();
                end.put("input", split.path);
                end.put("error", ReplayParts.message(e));
                end.put("fingerprint", stream ? Map.of() : ReplayParts.fingerprint(file));
                if (reading) end.put("events_before_error", events);
                ended = true;
            }

            /** The next chunk, or null when the recording is done. */
            Chunk next() {
                long seq = emitted;
                if (seq == 0 && reader != null && end.isEmpty()) {
                    emitted++;
                    return new Chunk(split.relativeName, Chunk.HEADER, seq, Long.MIN_VALUE, header());
                }
                if (ended && end == null) return null;
                if (!ended && readBatch()) {
                    emitted++;
                    long t = batch.isEmpty() ? Long.MIN_VALUE : batch.lastTimestamp();
                    return new Chunk(split.relativeName, Chunk.BATCH, seq, t, BatchCodec.encode(batch));
                }
                ended = true;
                Map<String, Object> e = end;
                end = null;
                if (reader != null && !e.containsKey("error")) {
                    e.put("format", reader.format());
                    e.put("dropped", drops());
                    e.put("adjusted", reader.adjusted().asMap());
                }
                emitted++;
                return new Chunk(split.relativeName, Chunk.END, seq, Long.MIN_VALUE,
                        Json.write(e).getBytes(java.nio.charset.StandardCharsets.UTF_8));
            }

            /** What the reader dropped, with what it had dropped before a restore (the split's). */
            Map<String, Long> drops() {
                Map<String, Long> d = new java.util.TreeMap<>(split.drops);
                if (reader != null) reader.dropped().asMap().forEach((k, n) -> d.merge(k, n, Long::sum));
                return d;
            }

            private byte[] header() {
                StateWriter w = new StateWriter();
                w.tag("header/1").string(split.path);
                BatchCodec.writeGeometry(w, reader.geometry());
                BatchCodec.writeCalibration(w, calibration != null ? calibration : reader.calibration().orElse(null));
                w.string(Json.write(stream ? Map.of() : ReplayParts.fingerprint(file)));
                return w.toByteArray();
            }

            void close() {
                if (reader == null) return;
                try {
                    reader.close();
                } catch (IOException ignored) {
                    // the recording was read to its end (or its error is reported); closing it changes nothing
                }
                reader = null;
            }
        }

        @Override
        public void start() { ctx.sendSplitRequest(); }

        @Override
        public InputStatus pollNext(ReaderOutput<Chunk> output) {
            currentOutput = output;
            if (current == null) {
                RecordingSplit s = pending.poll();
                if (s == null) {
                    if (noMoreSplits) return InputStatus.END_OF_INPUT;
                    available = new CompletableFuture<>();
                    return InputStatus.NOTHING_AVAILABLE;
                }
                current = new Open(s, output);
                if (current.stream) {
                    liveNext = s.emitted;
                    liveDrops = s.drops;
                    fetch = new LiveFetch(current);
                    fetch.thread.start();
                } else {
                    current.open();
                }
            }
            if (fetch != null) return pollLive();
            Chunk c = current.next();
            if (c != null) {
                c.route = route;
                current.out.collect(c, c.timeUs);
            }
            if (c == null || c.kind == Chunk.END) done();
            return InputStatus.MORE_AVAILABLE;
        }

        /** The next chunk of the live stream, if its thread has one ready. */
        private InputStatus pollLive() {
            LiveFetch.Item it = fetch.queue.poll();
            if (it == null) {
                synchronized (lock) {
                    if (fetch.queue.isEmpty() && !fetch.ended) {
                        available = new CompletableFuture<>();
                        return InputStatus.NOTHING_AVAILABLE;
                    }
                }
                it = fetch.queue.poll();
            }
            if (it == null) { // the thread ended without an END: it was stopped
                done();
                return InputStatus.MORE_AVAILABLE;
            }
            it.chunk().route = route;
            current.out.collect(it.chunk(), it.chunk().timeUs);
            liveNext = it.chunk().seq + 1;
            liveDrops = it.drops();
            if (it.chunk().kind == Chunk.END) done();
            return InputStatus.MORE_AVAILABLE;
        }

        /** The current split is done: its reader closed (its thread ended), the next one asked for. */
        private void done() {
            if (fetch != null) fetch.stop();
            else current.close();
            fetch = null;
            currentOutput.releaseOutputForSplit(current.split.splitId());
            current = null;
            if (pending.isEmpty() && !noMoreSplits) ctx.sendSplitRequest();
        }

        /** Completes the availability future (a chunk is ready, a split came, the stream ended). Any thread. */
        private void wakeUp() {
            synchronized (lock) {
                available.complete(null);
            }
        }

        /**
         * Reads a live stream on a thread of its own: connects, then reads batch after batch into
         * {@link #queue} (waiting while it is full) until the stream ends, is stopped, or fails
         * (then the END chunk carries the error).
         */
        private final class LiveFetch implements Runnable {
            /** a chunk and the reader's drop counts (with the split's) right after it was read */
            record Item(Chunk chunk, Map<String, Long> drops) { }

            final Open open;
            final java.util.concurrent.ArrayBlockingQueue<Item> queue = new java.util.concurrent.ArrayBlockingQueue<>(LIVE_QUEUE_CHUNKS);
            final Thread thread;
            volatile boolean stopped;
            volatile boolean ended;

            LiveFetch(Open open) {
                this.open = open;
                this.thread = new Thread(this, "aerkit live " + open.split.path);
                thread.setDaemon(true);
            }

            @Override
            public void run() {
                try {
                    open.open();
                    while (!stopped) {
                        Chunk c = open.next();
                        if (c == null) break;
                        if (!put(new Item(c, c.kind == Chunk.HEADER ? open.split.drops : open.drops()))) break;
                        if (c.kind == Chunk.END) break;
                    }
                } catch (RuntimeException e) {
                    if (!stopped) {
                        // next() reports reading errors in its END; anything else ends the stream with it
                        open.fail(e, true);
                        Chunk c = open.next();
                        if (c != null) put(new Item(c, open.split.drops));
                    }
                } finally {
                    open.close();
                    ended = true;
                    wakeUp();
                }
            }

            /** Queues the item, waiting while the queue is full; false when stopped meanwhile. */
            private boolean put(Item it) {
                try {
                    while (!stopped) {
                        if (queue.offer(it, 50, java.util.concurrent.TimeUnit.MILLISECONDS)) {
                            wakeUp();
                            return true;
                        }
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                return false;
            }

            /** Ends the thread (any state: connecting, reading, waiting to queue) and waits briefly for it. */
            void stop() {
                stopped = true;
                RecordingReader r = open.reader;
                if (r instanceof DvStreamReader d) d.stop();
                thread.interrupt();
                try {
                    thread.join(1000);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                // a thread still connecting closes its reader itself when the connect returns (run's finally)
            }
        }

        @Override
        public List<RecordingSplit> snapshotState(long checkpointId) {
            List<RecordingSplit> r = new ArrayList<>();
            if (current != null && fetch != null) r.add(new RecordingSplit(current.split.path, current.split.relativeName, liveNext, liveDrops));
            else if (current != null) r.add(new RecordingSplit(current.split.path, current.split.relativeName, current.emitted));
            r.addAll(pending);
            return r;
        }

        @Override
        public CompletableFuture<Void> isAvailable() { return available; }

        @Override
        public void addSplits(List<RecordingSplit> splits) {
            pending.addAll(splits);
            wakeUp();
        }

        @Override
        public void notifyNoMoreSplits() {
            noMoreSplits = true;
            wakeUp();
        }

        @Override
        public void close() {
            if (fetch != null) fetch.stop();
            else if (current != null) current.close();
        }
    }
}
