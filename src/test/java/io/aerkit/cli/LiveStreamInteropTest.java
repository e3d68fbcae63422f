package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.ServerSocket;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * aerkit against dv-processing's own network classes, on loopback: a Python {@code NetworkWriter}
 * serving a generator recording gives {@code aerkit run --input tcp://...} the file's events and
 * results, and {@code aerkit run --stream-out} is read by a Python {@code NetworkReader} as exactly
 * the events the chain passed. src/test/python/dvp_network.py is the Python side. Skipped when
 * {@code import dv_processing} fails (.ci/run installs it).
 */
class LiveStreamInteropTest {
    static final Path SCRIPT = Path.of("src", "test", "python", "dvp_network.py");
    @TempDir Path tmp;

    @BeforeAll
    static void needsDvProcessing() throws Exception {
        io.aerkit.io.aedat4.DvProcessing.assumeInstalled();
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0)) {
            return s.getLocalPort();
        }
    }

    /** A generator recording (rotating bar, 0.4 s) with its ground truth. */
    private Path simulate() {
        Path f = tmp.resolve("bar.aedat4");
        CliTest.Out o = CliTest.cli("simulate", "rotating-bar", "--out", f.toString(), "--truth", tmp.resolve("bar.json").toString(), "--duration", "0.4");
        assertEquals(0, o.code(), o.err());
        return f;
    }

    /** Starts {@code dvp_network.py serve WHERE FILE} and waits until its NetworkWriter listens. */
    private static Process serve(String where, Path file) throws IOException {
        Process p = new ProcessBuilder("python3", SCRIPT.toString(), "serve", where, file.toString()).start();
        BufferedReader err = new BufferedReader(new InputStreamReader(p.getErrorStream(), StandardCharsets.UTF_8));
        String line = err.readLine();
        assertEquals("listening", line, "dvp_network.py serve did not start");
        Thread drain = new Thread(() -> {
            try {
                while (err.readLine() != null) { /* status lines */ }
            } catch (IOException ignored) {
                // the process ended
            }
        });
        drain.setDaemon(true);
        drain.start();
        return p;
    }

    private static void finished(Process p) throws InterruptedException {
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "dvp_network.py did not finish");
        assertEquals(0, p.exitValue());
    }

    @Test
    @SuppressWarnings("unchecked")
    void networkWriterStreamGivesTheFileResults() throws Exception {
        Path file = simulate();
        int port = freePort();
        Process py = serve(Integer.toString(port), file);
        Path liveOut = tmp.resolve("live");
        CliTest.Out live = CliTest.cli("run", "--input", "tcp://127.0.0.1:" + port, "--chain", "refractory,elised", "--reconnect-s", "0",
                "--out", liveOut.toString(), "-q");
        finished(py);
        assertEquals(0, live.code(), live.err());
        Path fileOut = tmp.resolve("file");
        CliTest.Out f = CliTest.cli("run", "--input", file.toString(), "--chain", "refractory,elised", "--out", fileOut.toString(), "-q");
        assertEquals(0, f.code(), f.err());

        assertArrayEquals(Files.readAllBytes(fileOut.resolve("segments.csv")), Files.readAllBytes(liveOut.resolve("segments.csv")),
                "the live stream's segments are the file's");
        Map<String, Object> a = SummaryFiles.readFlat(fileOut.resolve("summary.json"));
        Map<String, Object> b = SummaryFiles.readFlat(liveOut.resolve("summary.json"));
        for (String k : List.of("events", "events_out", "t_first_us", "t_last_us", "width", "height")) assertEquals(a.get(k), b.get(k), k);
        assertEquals("ok", b.get("status"));
        assertEquals("DV-NET", b.get("format"));
        Map<String, Object> full = (Map<String, Object>) io.aerkit.io.Json.read(liveOut.resolve("summary.json"));
        List<Map<String, Object>> fa = (List<Map<String, Object>>) ((Map<String, Object>) io.aerkit.io.Json.read(fileOut.resolve("summary.json"))).get("filters");
        List<Map<String, Object>> fb = (List<Map<String, Object>>) full.get("filters");
        for (int i = 0; i < fa.size(); i++) {
            assertEquals(fa.get(i).get("events_in"), fb.get(i).get("events_in"));
            assertEquals(fa.get(i).get("events_out"), fb.get(i).get("events_out"));
        }
        assertTrue(full.get("live") instanceof Map, "the summary reports the connection and latency");
    }

    @Test
    void networkWriterOnAUnixSocketGivesExactlyTheFileEvents() throws Exception {
        Path file = simulate();
        Path sock = Path.of("/tmp", "aerkit-dvp-" + ProcessHandle.current().pid() + "-" + System.nanoTime() + ".sock");
        Process py = serve(sock.toString(), file);
        EventPacket got = new EventPacket();
        try (DvStreamReader r = new DvStreamReader("unix:" + sock, ReadOptions.DEFAULT, LiveOptions.DEFAULT.withReconnectSeconds(0))) {
            Batch b = new Batch();
            while (r.read(b)) got.addAll(b.events());
            assertEquals(0, r.dropped().total(), r.dropped().toString());
        } finally {
            finished(py);
            Files.deleteIfExists(sock);
        }
        EventPacket want = new EventPacket();
        try (RecordingReader r = Formats.open(file)) {
            Batch b = new Batch();
            while (r.read(b)) want.addAll(b.events());
        }
        assertTrue(want.size() > 10_000);
        assertTrue(want.contentEquals(got), "file " + want.size() + " events, stream " + got.size());
    }

    @Test
    void networkReaderReceivesExactlyTheEventsTheChainPassed() throws Exception {
        Path file = simulate();
        int port = freePort();
        Path out = tmp.resolve("served");
        CliTest.Out[] run = new CliTest.Out[1];
        Thread aerkit = new Thread(() -> run[0] = CliTest.cli("run", "--input", file.toString(), "--chain", "refractory", "--out", out.toString(),
                "--stream-out", "tcp://127.0.0.1:" + port, "--stream-out-wait", "1", "-q"));
        aerkit.start();
        Process py = new ProcessBuilder("python3", SCRIPT.toString(), "read", Integer.toString(port)).redirectError(ProcessBuilder.Redirect.DISCARD).start();
        String got = new String(py.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        finished(py);
        aerkit.join(60_000);
        assertEquals(0, run[0].code(), run[0].err());

        // what refractory passes, replayed here from the file
        FilterChain chain = FilterRegistry.discover().chain("refractory", List.of());
        EventPacket passed = new EventPacket();
        try (RecordingReader r = Formats.open(file)) {
            chain.initialize(r.geometry(), null);
            Batch b = new Batch();
            while (r.read(b)) chain.process(b, passed::addAll);
        }
        assertTrue(passed.size() > 10_000);
        assertEquals(digest(passed), got, Files.readString(out.resolve("summary.json")));
    }

    /** The digest dvp_network.py prints: "events N ON sha256(int64 t, int16 x, int16 y, uint8 p per event)". */
    static String digest(EventPacket e) throws Exception {
        ByteBuffer b = ByteBuffer.allocate(13 * e.size()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < e.size(); i++) b.putLong(e.t(i)).putShort((short) e.x(i)).putShort((short) e.y(i)).put((byte) (e.on(i) ? 1 : 0));
        String sha = HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(b.array()));
        return String.format(Locale.ROOT, "events %d %d %s", e.size(), e.countOn(), sha);
    }
}
