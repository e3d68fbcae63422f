package io.aerkit.flink;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Json;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.aedat4.Compression;
import io.aerkit.io.dvnet.DvAddress;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.io.dvnet.LiveOptions;
import org.apache.flink.api.common.eventtime.Watermark;
import org.apache.flink.api.connector.source.ReaderOutput;
import org.apache.flink.api.connector.source.SourceEvent;
import org.apache.flink.api.connector.source.SourceOutput;
import org.apache.flink.api.connector.source.SourceReaderContext;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.core.io.InputStatus;
import org.apache.flink.metrics.groups.SourceReaderMetricGroup;
import org.apache.flink.util.UserCodeClassLoader;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The source's reader on a live DV stream, driven as Flink's task thread drives it: polling
 * returns at once while the camera is silent (the stream is read by a thread of its own), and a
 * reader restored from a checkpointed split adds its drops to the split's, so the END's counts
 * are the whole stream's.
 */
class LiveReaderTest {
    static final SensorGeometry SENSOR = new SensorGeometry(64, 48, "test");

    /** The context of a reader that is subtask 0 of 1; it counts split requests. */
    static final class Context implements SourceReaderContext {
        int splitRequests;

        @Override public SourceReaderMetricGroup metricGroup() { throw new UnsupportedOperationException("no metrics in this test"); }
        @Override public Configuration getConfiguration() { return new Configuration(); }
        @Override public String getLocalHostName() { return "localhost"; }
        @Override public int getIndexOfSubtask() { return 0; }
        @Override public int currentParallelism() { return 1; }
        @Override public void sendSplitRequest() { splitRequests++; }
        @Override public void sendSourceEventToCoordinator(SourceEvent e) { }
        @Override public UserCodeClassLoader getUserCodeClassLoader() { throw new UnsupportedOperationException("no class loader in this test"); }
    }

    /** Collects what the reader emits, for every split alike. */
    static final class Output implements ReaderOutput<Chunk> {
        final List<Chunk> chunks = new ArrayList<>();

        @Override public void collect(Chunk c) { chunks.add(c); }
        @Override public void collect(Chunk c, long t) { chunks.add(c); }
        @Override public void emitWatermark(Watermark w) { }
        @Override public void markIdle() { }
        @Override public void markActive() { }
        @Override public SourceOutput<Chunk> createOutputForSplit(String id) { return this; }
        @Override public void releaseOutputForSplit(String id) { }
    }

    /** {@code n} events at 1 µs steps from {@code t0}. */
    static Batch events(long t0, int n) {
        Batch b = new Batch();
        for (int i = 0; i < n; i++) b.events().add(t0 + i, i % SENSOR.width(), (i / SENSOR.width()) % SENSOR.height(), (i & 1) == 0);
        return b;
    }

    /** Sends {@code n} events from {@code t0} (one packet: fewer than the server cuts a packet at). */
    static void send(DvStreamServer server, long t0, int n) {
        Batch b = events(t0, n);
        server.send(b, b.events());
    }

    static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) throw new AssertionError("not within 10 s: " + what);
            Thread.sleep(5);
        }
    }

    /** Polls as the task thread does until nothing came for {@code quietMs}; the events of the batches taken. */
    static long drain(RecordingSource.Reader r, Output out, long quietMs) throws Exception {
        long events = 0;
        while (true) {
            int before = out.chunks.size();
            InputStatus st = r.pollNext(out);
            for (Chunk c : out.chunks.subList(before, out.chunks.size())) events += eventsIn(c);
            if (st == InputStatus.NOTHING_AVAILABLE) {
                CompletableFuture<Void> f = r.isAvailable();
                try {
                    f.get(quietMs, TimeUnit.MILLISECONDS);
                } catch (java.util.concurrent.TimeoutException quiet) {
                    return events;
                }
            }
            if (!out.chunks.isEmpty() && out.chunks.get(out.chunks.size() - 1).kind == Chunk.END) return events;
        }
    }

    static long eventsIn(Chunk c) {
        if (c.kind != Chunk.BATCH) return 0;
        Batch b = new Batch();
        BatchCodec.decode(c.data, b, "chunk " + c.seq);
        return b.events().size();
    }

    @Test
    void aSilentCameraDoesNotBlockPollingAndARestoredStreamKeepsCountingItsDrops() throws Exception {
        DvStreamServer server = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, SENSOR, Compression.NONE);
        String address = server.address().toString();
        // drop when full, a connection queue of 2 packets (one kept for the end), no reconnection
        LiveOptions live = new LiveOptions(LiveOptions.Overflow.DROP, 2, 0, 10, 20);
        try {
            Context ctx = new Context();
            Output out = new Output();
            RecordingSource.Reader r1 = new RecordingSource.Reader(ctx, new ReadOptions(65536, 0), null, live);
            r1.start();
            r1.addSplits(List.of(new RecordingSplit(address, RecordingSource.folderName(address), 0)));
            await(() -> {
                try {
                    r1.pollNext(out);
                } catch (Exception e) {
                    throw new AssertionError(e);
                }
                return !out.chunks.isEmpty();
            }, "the stream's header");
            assertEquals(Chunk.HEADER, out.chunks.get(0).kind);

            // the camera sends nothing: polling says so at once, and the reader is not available
            InputStatus idle = assertTimeoutPreemptively(Duration.ofSeconds(2), () -> r1.pollNext(out),
                    "pollNext returns while the camera is silent");
            assertEquals(InputStatus.NOTHING_AVAILABLE, idle);
            Thread.sleep(200);
            assertFalse(r1.isAvailable().isDone(), "no chunk, no availability");

            // 40 packets while the task does not poll: the reader's queues fill and the rest is dropped, counted
            await(() -> server.clientCount() == 1, "the reader's connection");
            for (int i = 0; i < 40; i++) LiveReaderTest.send(server, i * 1000L, 1000);
            await(() -> server.packets() >= 40, "40 packets sent");
            Thread.sleep(300);
            long received1 = drain(r1, out, 300);
            RecordingSplit.Serializer ser = new RecordingSplit.Serializer();
            List<RecordingSplit> state = r1.snapshotState(1);
            assertEquals(1, state.size());
            RecordingSplit s1 = ser.deserialize(ser.getVersion(), ser.serialize(state.get(0)));
            long dropped1 = s1.drops.getOrDefault("live_overflow_events", 0L);
            assertTrue(dropped1 > 0, "events were dropped in the first session: " + s1);
            assertEquals(40_000, received1 + dropped1, "every event sent was emitted or counted as dropped: " + s1);
            assertEquals(out.chunks.size(), s1.emitted, "the split counts the chunks emitted");
            assertTimeoutPreemptively(Duration.ofSeconds(3), r1::close, "the reader closes promptly");

            // restored from the checkpointed split: a new connection, the chunks go on, the drops add up
            Output out2 = new Output();
            RecordingSource.Reader r2 = new RecordingSource.Reader(new Context(), new ReadOptions(65536, 0), null, live);
            r2.start();
            r2.addSplits(List.of(s1));
            assertEquals(InputStatus.NOTHING_AVAILABLE, r2.pollNext(out2));
            // the server notices the first connection gone only when it writes to it: count every connection so far
            await(() -> server.clientReport().size() == 2, "the restored reader's connection");
            for (int i = 0; i < 30; i++) LiveReaderTest.send(server, 100_000 + i * 1000L, 1000);
            await(() -> server.packets() >= 70, "30 more packets sent");
            Thread.sleep(300);
            server.close(2000);
            long received2 = drain(r2, out2, 5000);
            Chunk first = out2.chunks.get(0);
            assertEquals(Chunk.BATCH, first.kind, "no second header after a restore");
            assertEquals(s1.emitted, first.seq, "the sequence goes on from the split's");
            Chunk end = out2.chunks.get(out2.chunks.size() - 1);
            assertEquals(Chunk.END, end.kind);
            Map<?, ?> e = (Map<?, ?>) Json.parse(new String(end.data, StandardCharsets.UTF_8));
            Map<?, ?> dropped = (Map<?, ?>) e.get("dropped");
            assertEquals(dropped1 + (30_000 - received2), ((Number) dropped.get("live_overflow_events")).longValue(),
                    "the END's drops are the first session's and the second's: " + e);
            r2.close();
        } finally {
            server.close(0);
        }
    }
}
