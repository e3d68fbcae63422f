package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.dvnet.DvAddress;
import io.aerkit.io.dvnet.DvBadPeerTestAccess;
import io.aerkit.io.dvnet.DvLoopbackTestAccess;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.io.aedat4.Compression;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@code aerkit run} on live streams without Python: aerkit's own server feeds a generator
 * recording to {@code run --input tcp://...} (the file's results), {@code run --stream-out} is read
 * back by aerkit's client, a stream cut inside a packet is a truncated result, and Ctrl-C (SIGTERM
 * here, the same shutdown path) still writes every result of what was received.
 */
class LiveRunCliTest {
    @TempDir Path tmp;

    private Path simulate() {
        Path f = tmp.resolve("bar.aedat4");
        CliTest.Out o = CliTest.cli("simulate", "rotating-bar", "--out", f.toString(), "--truth", tmp.resolve("bar.json").toString(), "--duration", "0.3");
        assertEquals(0, o.code(), o.err());
        return f;
    }

    /** The file's batches, as aerkit reads them. */
    private static List<Batch> batches(Path f) throws Exception {
        List<Batch> l = new ArrayList<>();
        try (RecordingReader r = Formats.open(f, ReadOptions.byCount(5000))) {
            Batch b = new Batch();
            while (r.read(b)) {
                l.add(b);
                b = new Batch();
            }
        }
        return l;
    }

    private static SensorGeometry geometry(Path f) throws Exception {
        try (RecordingReader r = Formats.open(f)) {
            return r.geometry();
        }
    }

    /** Serves the file's events, frames and IMU from three servers to one client each, in a thread. */
    private static Thread feed(List<DvStreamServer> servers, List<Batch> bs) {
        Thread t = new Thread(() -> {
            try {
                for (DvStreamServer s : servers) DvLoopbackTestAccess.awaitClients(s, 1);
            } catch (InterruptedException e) {
                return;
            }
            for (Batch b : bs) for (DvStreamServer s : servers) s.send(b, b.events());
            for (DvStreamServer s : servers) s.close(10_000);
        });
        t.start();
        return t;
    }

    @Test
    void threeJavaServersGiveTheFileResults() throws Exception {
        Path file = simulate();
        SensorGeometry g = geometry(file);
        List<DvStreamServer> servers = new ArrayList<>();
        for (DvStreamServer.Kind k : List.of(DvStreamServer.Kind.EVENTS, DvStreamServer.Kind.FRAMES, DvStreamServer.Kind.IMU)) {
            servers.add(new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), k, g, Compression.LZ4));
        }
        String spec = servers.get(0).address() + "," + servers.get(1).address() + "," + servers.get(2).address();
        Thread t = feed(servers, batches(file));
        Path live = tmp.resolve("live");
        CliTest.Out r = CliTest.cli("run", "--input", spec, "--chain", "ba,elised", "--reconnect-s", "0", "--out", live.toString(), "-q");
        t.join();
        assertEquals(0, r.code(), r.err());
        Path fromFile = tmp.resolve("file");
        assertEquals(0, CliTest.cli("run", "--input", file.toString(), "--chain", "ba,elised", "--out", fromFile.toString(), "-q").code());
        assertArrayEquals(Files.readAllBytes(fromFile.resolve("segments.csv")), Files.readAllBytes(live.resolve("segments.csv")));
        Map<String, Object> a = SummaryFiles.readFlat(fromFile.resolve("summary.json"));
        Map<String, Object> b = SummaryFiles.readFlat(live.resolve("summary.json"));
        for (String k : List.of("events", "events_out", "frames", "imu", "t_first_us", "t_last_us")) assertEquals(a.get(k), b.get(k), k);
        assertTrue(((Number) a.get("frames")).longValue() > 0 && ((Number) a.get("imu")).longValue() > 0, "the recording has frames and IMU");
    }

    @Test
    void streamOutServesThePassedEventsToSeveralClients() throws Exception {
        Path file = simulate();
        int port = LiveStreamInteropTest.freePort();
        Path out = tmp.resolve("served");
        CliTest.Out[] run = new CliTest.Out[1];
        Thread aerkit = new Thread(() -> run[0] = CliTest.cli("run", "--input", file.toString(), "--chain", "refractory", "--out", out.toString(),
                "--stream-out", "tcp://127.0.0.1:" + port, "--stream-out-wait", "2", "--stream-out-compression", "ZSTD", "-q"));
        aerkit.start();
        LiveOptions lo = LiveOptions.DEFAULT.withReconnectSeconds(20);
        // two clients (the connect retries until the server listens)
        List<EventPacket> got = new ArrayList<>();
        List<Thread> clients = new ArrayList<>();
        for (int c = 0; c < 2; c++) {
            EventPacket e = new EventPacket();
            got.add(e);
            Thread th = new Thread(() -> {
                try (DvStreamReader r = new DvStreamReader("tcp://127.0.0.1:" + port, ReadOptions.DEFAULT, lo.withReconnectSeconds(0).withStallSeconds(30))) {
                    Batch b = new Batch();
                    while (r.read(b)) e.addAll(b.events());
                } catch (Exception x) {
                    throw new IllegalStateException(x);
                }
            });
            clients.add(th);
        }
        waitListening(port);
        for (Thread th : clients) th.start();
        for (Thread th : clients) th.join(60_000);
        aerkit.join(60_000);
        assertEquals(0, run[0].code(), run[0].err());
        EventPacket passed = new EventPacket();
        io.aerkit.pipeline.FilterChain chain = io.aerkit.pipeline.FilterRegistry.discover().chain("refractory", List.of());
        try (RecordingReader r = Formats.open(file)) {
            chain.initialize(r.geometry(), null);
            Batch b = new Batch();
            while (r.read(b)) chain.process(b, passed::addAll);
        }
        for (EventPacket e : got) assertTrue(passed.contentEquals(e), "passed " + passed.size() + ", a client got " + e.size());
    }

    /** Waits until something listens on the port, without connecting (a connection would count as a client). */
    private static void waitListening(int port) throws Exception {
        long deadline = System.nanoTime() + 30_000_000_000L;
        while (System.nanoTime() < deadline) {
            try (java.net.ServerSocket s = new java.net.ServerSocket(port, 1, java.net.InetAddress.getLoopbackAddress())) {
                // still free
            } catch (java.io.IOException inUse) {
                return;
            }
            Thread.sleep(20);
        }
        throw new AssertionError("nothing listens on " + port);
    }

    @Test
    void aStreamCutInsideAPacketIsATruncatedResult() throws Exception {
        EventPacket e = new EventPacket();
        for (int i = 0; i < 2000; i++) e.add(1000 + i * 10L, i % 128, (i / 128) % 128, i % 2 == 0);
        List<byte[]> ps = DvBadPeerTestAccess.packets(e);
        byte[] cut = java.util.Arrays.copyOf(ps.get(1), 100);
        try (DvBadPeerTestAccess.Peer p = DvBadPeerTestAccess.peer(DvBadPeerTestAccess.concat(DvBadPeerTestAccess.header(), ps.get(0), cut))) {
            Path out = tmp.resolve("cut");
            CliTest.Out r = CliTest.cli("run", "--input", p.address(), "--chain", "refractory", "--reconnect-s", "0", "--out", out.toString(), "-q");
            assertEquals(0, r.code(), r.err());
            Map<String, Object> s = SummaryFiles.readFlat(out.resolve("summary.json"));
            assertEquals("truncated", s.get("status"));
            assertEquals(1000L, ((Number) s.get("events")).longValue());
            String text = Files.readString(out.resolve("summary.json"));
            assertTrue(text.contains("\"stream\": \"" + p.address() + "\""), text);
            assertTrue(text.contains("the connection ended 92 bytes into a packet of"), text);
        }
    }

    /**
     * Waits until no byte of the connections to {@code address}'s port is queued in the kernel
     * (the server's unacknowledged bytes and the client's unread ones, from /proc/net/tcp and tcp6),
     * three polls in a row; where /proc/net is not readable, 3 s (a guess, as the test used to make).
     */
    private static void awaitSocketsDrained(String address, long timeoutMs) throws Exception {
        int port = Integer.parseInt(address.substring(address.lastIndexOf(':') + 1));
        String hex = String.format(":%04X", port);
        long deadline = System.nanoTime() + timeoutMs * 1_000_000L;
        int quiet = 0;
        while (quiet < 3 && System.nanoTime() < deadline) {
            long queued = 0;
            boolean seen = false;
            for (String f : new String[] {"/proc/net/tcp", "/proc/net/tcp6"}) {
                Path pf = Path.of(f);
                if (!Files.isReadable(pf)) continue;
                for (String line : Files.readAllLines(pf)) {
                    String[] c = line.trim().split("\\s+");
                    if (c.length < 5 || !(c[1].endsWith(hex) || c[2].endsWith(hex)) || c[3].equals("0A")) continue;   // 0A: listening
                    seen = true;
                    String[] q = c[4].split(":");
                    queued += Long.parseLong(q[0], 16) + Long.parseLong(q[1], 16);
                }
            }
            if (!seen) {
                Thread.sleep(3000);
                return;
            }
            quiet = queued == 0 ? quiet + 1 : 0;
            Thread.sleep(50);
        }
    }

    @Test
    void sigtermEndsTheStreamAndWritesEveryResult() throws Exception {
        Path file = simulate();
        SensorGeometry g = geometry(file);
        DvStreamServer s = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, g, Compression.NONE);
        Path out = tmp.resolve("sigterm");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), "io.aerkit.cli.Main", "run", "--input", s.address().toString(),
                "--chain", "refractory,elised", "--out", out.toString()).redirectErrorStream(true).redirectOutput(tmp.resolve("log.txt").toFile()).start();
        try {
            DvLoopbackTestAccess.awaitClients(s, 1);
            List<Batch> bs = batches(file);
            long events = 0;
            for (Batch b : bs) {
                s.send(b, b.events());
                events += b.events().size();
            }
            // every packet is in the client's socket; the server stays up (a live camera)
            long deadline = System.nanoTime() + 20_000_000_000L;
            while (!((Long) s.clientReport().get(0).get("packets_sent")).equals(s.packets()) && System.nanoTime() < deadline) Thread.sleep(10);
            // let aerkit read it: SIGTERM ends the stream, and what is still in its socket then is not read
            awaitSocketsDrained(s.address().toString(), 60_000);
            p.destroy(); // SIGTERM: the JVM's shutdown path, as Ctrl-C's SIGINT
            assertTrue(p.waitFor(60, TimeUnit.SECONDS), "aerkit did not exit");
            Map<String, Object> sum = SummaryFiles.readFlat(out.resolve("summary.json"));
            assertTrue(sum != null, "no summary.json: " + Files.readString(tmp.resolve("log.txt")));
            assertTrue(sum.get("events") != null, Files.readString(out.resolve("summary.json")) + Files.readString(tmp.resolve("log.txt")));
            assertEquals(events, ((Number) sum.get("events")).longValue(), Files.readString(tmp.resolve("log.txt")));
            assertEquals("ok", sum.get("status"));
            assertTrue(Files.size(out.resolve("segments.csv")) > 100, "segments.csv is written");
        } finally {
            p.destroyForcibly();
            s.close(0);
        }
    }
}
