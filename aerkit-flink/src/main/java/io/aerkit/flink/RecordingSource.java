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

    private final List<RecordingSplit> splits;
    private final double reconnectSeconds;
    private final int maxEvents;
    /** The --calib calibration, as {@link BatchCodec} bytes (a calibration is not Serializable). */
    private final byte[] calibrationBytes;

    /**
     * @param maxEvents   events per batch (aerkit run reads {@link ReadOptions#DEFAULT})
     * @param calibration the calibration of --calib for every recording (before each one's own), or null
     */
    public RecordingSource(List<ReplayParts.Input> inputs, int maxEvents, CameraCalibration calibration) {
        this(inputs, List.of(), 0, maxEvents, calibration);
    }

    /**
     * Recordings and live DV network streams ({@code tcp://HOST:PORT}, {@code unix:/path}, or several
     * servers of one camera joined by commas, as {@code aerkit run --input} takes them): one split
     * per camera, read until its stream ends, its output folder named after the address
     * ({@link #folderName}).
     *
     * @param reconnectSeconds how long a stream's reader tries to reconnect to a server that went
     *                         away before it ends the stream (aerkit run's --reconnect-s)
     */
    public RecordingSource(List<ReplayParts.Input> inputs, List<String> streams, double reconnectSeconds, int maxEvents,
                           CameraCalibration calibration) {
        List<RecordingSplit> s = new ArrayList<>();
        for (ReplayParts.Input in : inputs) s.add(new RecordingSplit(in.path().toString(), in.relativeName(), 0));
        for (String a : streams) {
            if (!isStream(a)) throw new IllegalArgumentException(a + ": not a DV network stream (tcp://HOST:PORT or unix:/path)");
            s.add(new RecordingSplit(a, folderName(a), 0));
        }
        this.splits = s;
        this.reconnectSeconds = reconnectSeconds;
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
        return new Reader(ctx, new ReadOptions(maxEvents, 0), c, LiveOptions.DEFAULT.withReconnectSeconds(reconnectSeconds));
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

    /** Reads its splits one after the other, one chunk per {@link #pollNext}. */
    static final class Reader implements SourceReader<Chunk, RecordingSplit> {
        private final SourceReaderContext ctx;
        private final ReadOptions options;
        private final CameraCalibration calibration;
        private final LiveOptions live;
        private final Deque<RecordingSplit> pending = new ArrayDeque<>();
        private boolean noMoreSplits;
        private CompletableFuture<Void> available = new CompletableFuture<>();
        private Open current;

        Reader(SourceReaderContext ctx, ReadOptions options, CameraCalibration calibration, LiveOptions live) {
            this.ctx = ctx;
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
                    e.put("dropped", reader.dropped().asMap());
                    e.put("adjusted", reader.adjusted().asMap());
                }
                emitted++;
                return new Chunk(split.relativeName, Chunk.END, seq, Long.MIN_VALUE,
                        Json.write(e).getBytes(java.nio.charset.StandardCharsets.UTF_8));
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
            if (current == null) {
                RecordingSplit s = pending.poll();
                if (s == null) {
                    if (noMoreSplits) return InputStatus.END_OF_INPUT;
                    available = new CompletableFuture<>();
                    return InputStatus.NOTHING_AVAILABLE;
                }
                current = new Open(s, output);
                current.open();
            }
            Chunk c = current.next();
            if (c != null) current.out.collect(c, c.timeUs);
            if (c == null || c.kind == Chunk.END) {
                current.close();
                output.releaseOutputForSplit(current.split.splitId());
                current = null;
                if (pending.isEmpty() && !noMoreSplits) ctx.sendSplitRequest();
            }
            return InputStatus.MORE_AVAILABLE;
        }

        @Override
        public List<RecordingSplit> snapshotState(long checkpointId) {
            List<RecordingSplit> r = new ArrayList<>();
            if (current != null) r.add(new RecordingSplit(current.split.path, current.split.relativeName, current.emitted));
            r.addAll(pending);
            return r;
        }

        @Override
        public CompletableFuture<Void> isAvailable() { return available; }

        @Override
        public void addSplits(List<RecordingSplit> splits) {
            pending.addAll(splits);
            available.complete(null);
        }

        @Override
        public void notifyNoMoreSplits() {
            noMoreSplits = true;
            available.complete(null);
        }

        @Override
        public void close() {
            if (current != null) current.close();
        }
    }
}
