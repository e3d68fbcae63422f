package io.aerkit.flink;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.cli.ReplayParts;
import io.aerkit.cli.SupportMeasures;
import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Json;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import org.apache.flink.api.common.state.MapState;
import org.apache.flink.api.common.state.MapStateDescriptor;
import org.apache.flink.api.common.typeinfo.BasicTypeInfo;
import org.apache.flink.api.common.typeinfo.PrimitiveArrayTypeInfo;
import org.apache.flink.runtime.state.StateInitializationContext;
import org.apache.flink.runtime.state.StateSnapshotContext;
import org.apache.flink.streaming.api.operators.AbstractStreamOperator;
import org.apache.flink.streaming.api.operators.OneInputStreamOperator;
import org.apache.flink.streaming.runtime.streamrecord.StreamRecord;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The filter chain as a keyed, stateful Flink operator: one chain per recording, fed that
 * recording's chunks in time order. The key is the reading subtask's ({@link Chunk#route}), so the
 * operator runs chained to the source without a shuffle; under it, a map holds each recording's state. Its results become result-file rows for the sink, in
 * the files {@code aerkit run} writes (same names, same headers, same rows); at the recording's end
 * it composes the same summary.json.
 *
 * <p>State: each recording in progress keeps, in Flink's keyed state, its chain's
 * {@link FilterChain#saveState} (every filter's own snapshot, which the conformance suite tests
 * for every filter), the segment-support measures, the counts and the bytes written per file.
 * The live chains stay on the heap between checkpoints; at a checkpoint each is written into its
 * key's state, and after a restore a recording's chain is rebuilt from it when its next chunk
 * arrives. Restoring never replays a result: the source resumes after the last chunk the state
 * has seen.
 */
public final class ChainOperator extends AbstractStreamOperator<Rows> implements OneInputStreamOperator<Chunk, Rows> {
    private static final long serialVersionUID = 1L;

    /** How many times an instance in this JVM started from a checkpoint (tests read it). */
    public static final AtomicInteger RESTORES = new AtomicInteger();
    /** How many recordings in progress were rebuilt from their keyed state in this JVM (tests read it). */
    public static final AtomicInteger RESUMED = new AtomicInteger();
    /** The recordings rebuilt from their keyed state in this JVM (tests read it). */
    public static final java.util.Set<String> RESUMED_RECORDINGS = java.util.concurrent.ConcurrentHashMap.newKeySet();

    /**
     * The keyed state of a recording whose chain failed: its summary.json ("failed") is written,
     * its chain dropped, and the rest of its chunks (until its END) are ignored, also after a restore.
     */
    private static final byte[] FAILED = new StateWriter().tag("aerkit-flink-failed/1").toByteArray();

    private final String chainText;
    /** under the key of a reader's subtask (Chunk.route): recording → its saved chain and counts, or {@link #FAILED} */
    private transient MapState<String, byte[]> state;
    private transient Map<String, Live> live;
    private transient FilterRegistry registry;
    private transient Batch batch;

    /** @param chainText the chain in {@link ChainFile}'s form (filters, enabled flags, parameter values) */
    public ChainOperator(String chainText) {
        this(chainText, null);
    }

    /**
     * @param settingsDigest {@link ReplayParts#settingsDigest} of the job (chain, read options,
     *                       calibration), added to every recording's summary as aerkit run adds it; null: none
     */
    public ChainOperator(String chainText, String settingsDigest) {
        this.chainText = chainText;
        this.settingsDigest = settingsDigest;
    }

    private final String settingsDigest;

    /** A file's fingerprint with the job's settings digest, as aerkit run writes them (a live stream has neither). */
    private Map<String, Object> withSettings(Map<String, Object> fp) {
        if (fp.isEmpty() || settingsDigest == null) return fp;
        Map<String, Object> m = new LinkedHashMap<>(fp);
        m.put("settings_sha256", settingsDigest);
        return m;
    }

    @Override
    public void initializeState(StateInitializationContext context) throws Exception {
        super.initializeState(context);
        state = getKeyedStateStore().getMapState(new MapStateDescriptor<>("aerkit-recordings", BasicTypeInfo.STRING_TYPE_INFO,
                PrimitiveArrayTypeInfo.BYTE_PRIMITIVE_ARRAY_TYPE_INFO));
        if (context.isRestored()) RESTORES.incrementAndGet();
    }

    @Override
    public void open() throws Exception {
        super.open();
        live = new LinkedHashMap<>();
        registry = FilterRegistry.discover(ChainOperator.class.getClassLoader());
        batch = new Batch();
    }

    @Override
    public void snapshotState(StateSnapshotContext context) throws Exception {
        super.snapshotState(context);
        Object key = getCurrentKey();
        for (Map.Entry<String, Live> e : live.entrySet()) {
            setCurrentKey(e.getValue().route);
            state.put(e.getKey(), e.getValue().save());
        }
        if (key != null) setCurrentKey(key);
    }

    @Override
    public void processElement(StreamRecord<Chunk> record) throws Exception {
        Chunk c = record.getValue();
        Live l = live.get(c.recording);
        if (l == null && c.kind != Chunk.HEADER) {
            byte[] saved = state.get(c.recording);
            if (saved != null && java.util.Arrays.equals(saved, FAILED)) {
                // its chain failed (and was reported): nothing more to do but forget it at its end
                if (c.kind == Chunk.END) state.remove(c.recording);
                return;
            }
            if (saved != null) {
                l = new Live(c.recording, saved);
                l.route = c.route;
                RESUMED.incrementAndGet();
                RESUMED_RECORDINGS.add(c.recording);
                live.put(c.recording, l);
            }
        }
        List<Rows> out = new ArrayList<>();
        switch (c.kind) {
            case Chunk.HEADER -> {
                l = new Live(c.recording, c.data, null);
                l.route = c.route;
                live.put(c.recording, l);
                l.open(out);
            }
            case Chunk.BATCH -> {
                if (l == null) throw new IllegalStateException(c.recording + ": chunk " + c.seq + " without the recording's header or state");
                l.batch(c, out);
            }
            case Chunk.END -> {
                if (l == null) {
                    // the recording could not be opened: no header came
                    l = new Live(c.recording, null, null);
                }
                l.end(c, out);
                live.remove(c.recording);
                state.remove(c.recording);
            }
            default -> throw new IllegalStateException("unknown chunk kind " + c.kind);
        }
        if (l.failed && live.remove(c.recording) != null) state.put(c.recording, FAILED);
        for (Rows r : out) output.collect(new StreamRecord<>(r));
    }

    /** One recording in progress: its chain, what it counted, what it wrote. */
    private final class Live {
        final String key;
        /** the key its chunks come with (and its state is kept under) */
        int route;
        final byte[] header;
        String name;
        SensorGeometry g;
        CameraCalibration calib;
        Map<String, Object> fingerprint = Map.of();
        FilterChain chain;
        SupportMeasures measures;
        final ReplayParts.Counts counts = new ReplayParts.Counts();
        /** result file → bytes written, in chain order */
        final Map<String, Long> bytes = new LinkedHashMap<>();
        final Map<String, StringBuilder> pending = new LinkedHashMap<>();
        long nanos;
        /** set when the chain failed: the summary is written, the rest of the recording is ignored */
        boolean failed;

        /** A recording starting with {@code header} (null: it could not be opened). */
        Live(String key, byte[] header, Void unused) {
            this.key = key;
            this.header = header;
            if (header != null) build();
        }

        /** A recording restored from its state. */
        Live(String key, byte[] saved) {
            this.key = key;
            StateReader r = new StateReader(saved, "recording " + key);
            r.expectTag("aerkit-flink-recording/1");
            this.header = r.byteArray();
            build();
            counts.events = r.i64();
            counts.eventsOut = r.i64();
            counts.frames = r.i64();
            counts.imu = r.i64();
            counts.triggers = r.i64();
            counts.tFirst = r.i64();
            counts.tLast = r.i64();
            nanos = r.i64();
            failed = r.bool();
            int n = r.i32();
            for (int i = 0; i < n; i++) bytes.put(r.string(), r.i64());
            chain.restoreState(new StateReader(r.byteArray(), "chain of " + key));
            StateReader m = new StateReader(r.byteArray(), "support measures of " + key);
            measures.restoreState(m);
            m.end();
            r.end();
        }

        byte[] save() {
            StateWriter w = new StateWriter();
            w.tag("aerkit-flink-recording/1").bytes(header);
            w.i64(counts.events).i64(counts.eventsOut).i64(counts.frames).i64(counts.imu).i64(counts.triggers);
            w.i64(counts.tFirst).i64(counts.tLast).i64(nanos).bool(failed);
            w.i32(bytes.size());
            bytes.forEach((f, n) -> w.string(f).i64(n));
            StateWriter cs = new StateWriter();
            chain.saveState(cs);
            w.bytes(cs.toByteArray());
            StateWriter ms = new StateWriter();
            measures.saveState(ms);
            w.bytes(ms.toByteArray());
            return w.toByteArray();
        }

        /** The chain from the header: built, initialised for the sensor, its results subscribed. */
        @SuppressWarnings("unchecked")
        private void build() {
            StateReader r = new StateReader(header, "header of " + key);
            r.expectTag("header/1");
            name = r.string();
            g = BatchCodec.readGeometry(r);
            calib = BatchCodec.readCalibration(r);
            fingerprint = (Map<String, Object>) Json.parse(r.string(), "fingerprint of " + key);
            r.end();
            chain = ChainFile.parse(chainText, "the job's chain", registry);
            chain.initialize(g, calib);
            for (ReplayParts.ResultFile f : ReplayParts.resultFiles(chain)) {
                StringBuilder sb = new StringBuilder();
                pending.put(f.relativePath(), sb);
                subscribe(f.stage(), f.kind(), sb);
            }
            measures = new SupportMeasures(chain, g);
        }

        private <R extends Result> void subscribe(FilterChain.Stage s, ResultKind<R> k, StringBuilder sb) {
            s.filter().results().subscribe(k, result -> k.appendRows(result, sb));
        }

        void open(List<Rows> out) {
            for (ReplayParts.ResultFile f : ReplayParts.resultFiles(chain)) {
                String h = f.kind().header().isEmpty() ? "" : f.kind().header() + "\n";
                bytes.put(f.relativePath(), (long) utf8Length(h));
                out.add(new Rows(key, Rows.OPEN, f.relativePath(), h));
            }
        }

        void batch(Chunk c, List<Rows> out) {
            if (failed) return;
            long t0 = System.nanoTime();
            try {
                BatchCodec.decode(c.data, batch, key + " chunk " + c.seq);
                counts.events += batch.events().size();
                counts.frames += batch.frames().size();
                counts.imu += batch.imu().size();
                counts.triggers += batch.triggers().size();
                if (!batch.events().isEmpty()) {
                    counts.tFirst = Math.min(counts.tFirst, batch.events().firstTimestamp());
                    counts.tLast = Math.max(counts.tLast, batch.events().lastTimestamp());
                }
                chain.process(batch, measures.isEmpty() ? p -> counts.eventsOut += p.size() : p -> {
                    counts.eventsOut += p.size();
                    measures.events(p);
                });
            } catch (RuntimeException e) {
                fail(e, out);
                return;
            } finally {
                nanos += System.nanoTime() - t0;
            }
            flush(out);
        }

        void end(Chunk c, List<Rows> out) {
            if (failed) return;
            @SuppressWarnings("unchecked")
            Map<String, Object> e = (Map<String, Object>) Json.parse(new String(c.data, StandardCharsets.UTF_8), "end of " + key);
            if (e.containsKey("error")) {
                out.add(failed(name != null ? name : e.get("input"), e.get("error"),
                        fingerprint.isEmpty() && e.get("fingerprint") instanceof Map<?, ?> f ? castMap(f) : fingerprint, e.get("events_before_error")));
                return;
            }
            long t0 = System.nanoTime();
            Map<String, Object> support = Map.of();
            try {
                chain.finish();
                ReplayParts.requireFrames(name, chain, counts.frames);
                if (!measures.isEmpty()) support = measures.finish();
            } catch (RuntimeException ex) {
                fail(ex, out);
                return;
            } finally {
                nanos += System.nanoTime() - t0;
            }
            flush(out);
            @SuppressWarnings("unchecked")
            Map<String, Object> status = (Map<String, Object>) e.get("status");
            @SuppressWarnings("unchecked")
            Map<String, Long> dropped = (Map<String, Long>) e.get("dropped");
            @SuppressWarnings("unchecked")
            Map<String, Long> adjusted = (Map<String, Long>) e.get("adjusted");
            Map<String, Object> info = ReplayParts.readerInfo((String) e.get("format"), g, dropped, adjusted, calib);
            Map<String, Object> outputs = new LinkedHashMap<>(bytes);
            Map<String, Object> s = ReplayParts.summary(name, status, withSettings(fingerprint), info, counts, nanos / 1e9, chain, outputs,
                    new ReplayParts.Extras(List.of(), List.of(), Map.of(), support));
            out.add(new Rows(key, Rows.SUMMARY, "summary.json", Json.write(s) + "\n"));
        }

        private void fail(RuntimeException e, List<Rows> out) {
            flush(out);
            failed = true;
            out.add(failed(name, ReplayParts.message(e), fingerprint, counts.events));
        }

        /** summary.json of a recording that failed, as aerkit run writes it ({@code eventsBefore} null: it could not be opened). */
        private Rows failed(Object input, Object error, Map<String, Object> fp, Object eventsBefore) {
            Map<String, Object> s = new LinkedHashMap<>();
            s.put("input", input);
            s.put("status", "failed");
            s.put("error", error);
            s.putAll(withSettings(fp));
            if (eventsBefore != null) s.put("events_before_error", eventsBefore);
            return new Rows(key, Rows.SUMMARY, "summary.json", Json.write(s) + "\n");
        }

        private void flush(List<Rows> out) {
            for (Map.Entry<String, StringBuilder> e : pending.entrySet()) {
                StringBuilder sb = e.getValue();
                if (sb.length() == 0) continue;
                String text = sb.toString();
                sb.setLength(0);
                bytes.merge(e.getKey(), (long) utf8Length(text), Long::sum);
                out.add(new Rows(key, Rows.APPEND, e.getKey(), text));
            }
        }
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> castMap(Map<?, ?> m) { return (Map<String, Object>) m; }

    private static int utf8Length(String s) {
        int n = 0;
        for (int i = 0; i < s.length(); i++) {
            char ch = s.charAt(i);
            if (ch < 0x80) n++;
            else if (ch < 0x800) n += 2;
            else if (Character.isHighSurrogate(ch)) { n += 4; i++; }
            else n += 3;
        }
        return n;
    }
}
