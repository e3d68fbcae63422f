package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.aedat4.Aedat4Stream;
import io.aerkit.io.aedat4.Aedat4Writer;
import io.aerkit.io.aedat4.Compression;
import io.aerkit.io.dvnet.DvAddress;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.io.dvnet.LatencyStats;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;

/**
 * {@code aerkit bench live}: a DV network stream on loopback into a chain. A server (aerkit's own,
 * or dv-processing's {@code NetworkWriter} through src/test/python/dvp_network.py) sends random
 * events on a DAVIS346-sized sensor, one packet per {@code --packet-us} of event time, paced to
 * {@code --rate} events per second of wall time (or as fast as it can: {@code --rate max}); the
 * client feeds the chain packet by packet. Reports the throughput (events from the first packet's
 * arrival to the last output) and the latency from each packet's arrival to the chain's output.
 *
 * <p>With {@code --input FILE} the events are a recording's instead (read once into memory with
 * {@link Formats#open}, its sensor geometry): cut into packets of the same number of events
 * (the remainder of the recording left out), repeated with timestamps shifted by the span of
 * the packets used, as many times as the requested amount of events needs.
 *
 * <p>What aerkit's server does (it runs in this JVM, on the same CPUs as the client and the
 * chain): by default it sends <em>pre-encoded</em> packets, as a separate server process (DV, a
 * camera) would cost the client's host nothing. Before the timed part, the packets of a ring of
 * at least 128 packets (a whole number of repetitions of the pool; the whole run when it is
 * shorter) are encoded once each through {@link Aedat4Stream.Encoder} (uncompressed AEDAT 4.0
 * EVTS, 32,768 events at most per packet). During the run the sender thread hands these same
 * arrays to {@link DvStreamServer#sendEncoded}; when the ring wraps, the slot about to be resent
 * gets its 8-byte timestamps rewritten in place ({@link Aedat4Stream.Encoder#shiftEventTimestamps}:
 * one add per event, after the sender has waited until no client still holds that slot's bytes)
 * and nothing else. The server's per-packet cost is then that rewrite, a queue hand-off and the
 * client thread's socket write. With {@code --server-encodes} it encodes every packet as it
 * sends, through {@link DvStreamServer#send} (as {@code stream-out} does), as before.
 *
 * <p>Exit status 0 only when every event sent arrived and the chain's output count equals that
 * of the same chain over the same packets in memory.
 */
@Command(name = "live", mixinStandardHelpOptions = true, description = "Latency and throughput of a live DV network stream on loopback through a chain.")
final class LiveBench implements Callable<Integer> {
    @Option(names = {"-c", "--chain"}, defaultValue = "refractory", description = "Chain (default: ${DEFAULT-VALUE}).")
    String chain;

    @Option(names = "--rate", defaultValue = "1000000", description = "Events per second the server sends, or 'max' (default: ${DEFAULT-VALUE}).")
    String rate;

    @Option(names = "--seconds", defaultValue = "5", description = "Seconds of stream (event time) (default: ${DEFAULT-VALUE}).")
    double seconds;

    @Option(names = "--packet-us", defaultValue = "1000", description = "Event time per packet, µs, with --rate N (default: ${DEFAULT-VALUE}; with max: 32768 events per packet).")
    long packetUs;

    @Option(names = "--server", defaultValue = "aerkit", description = "aerkit (its own server) or dvp (dv-processing's NetworkWriter, needs python3 with dv_processing) (default: ${DEFAULT-VALUE}).")
    String server;

    @Option(names = "--input", paramLabel = "FILE", description = "Stream the events of this recording (read into memory, repeated with shifted timestamps) instead of random events.")
    Path input;

    @Option(names = "--server-encodes", description = "aerkit's server encodes each packet as it sends it (default: packets are encoded once before the timed part and resent as bytes, as by a separate server process).")
    boolean serverEncodes;

    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    private static final SensorGeometry RANDOM_SENSOR = new SensorGeometry(346, 260, "bench");
    /** Pre-encoded packets kept at least (a whole number of repetitions of the pool). */
    private static final int RING_PACKETS = 128;

    @Override
    public Integer call() throws Exception {
        boolean max = rate.equalsIgnoreCase("max");
        long perSecond = max ? 0 : UsageException.check(() -> {
            long r = Math.round(Double.parseDouble(rate));
            if (r < 1000 || r > 1_000_000_000L) throw new IllegalArgumentException("--rate must be 1000..1e9 events/s or max, not " + rate);
            return r;
        });
        if (!(seconds > 0 && seconds <= 600)) throw new CommandLine.ParameterException(spec.commandLine(), "--seconds must be in (0, 600]");
        if (!server.equals("aerkit") && !server.equals("dvp")) throw new CommandLine.ParameterException(spec.commandLine(), "--server must be aerkit or dvp");
        if (server.equals("dvp") && max) throw new CommandLine.ParameterException(spec.commandLine(), "--server dvp paces from a file: give --rate N");
        FilterChain fc = UsageException.check(() -> FilterRegistry.discover().chain(chain, List.of()));
        int perPacket0 = max ? 32_768 : (int) Math.max(1, perSecond * packetUs / 1_000_000);
        long total = max ? Math.round(seconds * 50e6) : Math.round(seconds * perSecond);
        long t0 = 1_700_000_000_000_000L;
        // a pool of packets, reused with later timestamps: packet k is ps[k % pool] shifted by (k / pool) * cycle
        List<EventPacket> ps = new ArrayList<>();
        SensorGeometry g;
        long cycle0;
        if (input == null) {
            g = RANDOM_SENSOR;
            Random rnd = new Random(1);
            int pool = (int) Math.min(Math.max(1, total / perPacket0), 256);
            long span = max ? 1000 : packetUs;
            for (int k = 0; k < pool; k++) {
                EventPacket p = new EventPacket(perPacket0);
                for (int i = 0; i < perPacket0; i++) p.add(t0 + k * span + (long) i * span / perPacket0, rnd.nextInt(g.width()), rnd.nextInt(g.height()), rnd.nextBoolean());
                ps.add(p);
            }
            cycle0 = pool * span;
        } else {
            EventPacket all = new EventPacket(1 << 16);
            try (io.aerkit.io.RecordingReader rr = Formats.open(input)) {
                g = rr.geometry();
                Batch b = new Batch();
                while (rr.read(b)) all.addAll(b.events());
            }
            if (all.isEmpty()) throw new CommandLine.ParameterException(spec.commandLine(), input + ": no events");
            perPacket0 = Math.min(perPacket0, all.size());
            long first = all.firstTimestamp();
            for (int k = 0; (k + 1) * perPacket0 <= all.size() && (long) k * perPacket0 < total; k++) {
                EventPacket p = all.slice(k * perPacket0, (k + 1) * perPacket0).copy();
                long[] tp = p.timestamps();
                for (int i = 0; i < p.size(); i++) tp[p.offset() + i] += t0 - first;
                ps.add(p);
            }
            cycle0 = ps.get(ps.size() - 1).lastTimestamp() - t0 + 1;
        }
        final int perPacket = perPacket0;
        final long cycle = cycle0;
        final int pool = ps.size();
        final int packets = (int) Math.max(1, total / perPacket);
        final SensorGeometry G = g;
        final boolean preEncoded = server.equals("aerkit") && !serverEncodes;
        Process py = null;
        DvStreamServer own = null;
        String address;
        Path file = null;
        Thread sender = null;
        long[] sendSeconds = new long[1];
        if (server.equals("dvp")) {
            file = Files.createTempFile("aerkit-live-bench", ".aedat4");
            try (Aedat4Writer w = new Aedat4Writer(file, new WriteOptions(G, "NONE"))) {
                Batch b = new Batch();
                for (int k = 0; k < packets; k++) {
                    b.clear();
                    EventPacket p = ps.get(k % pool);
                    long shift = (long) (k / pool) * cycle;
                    for (int i = 0; i < p.size(); i++) b.events().add(p.t(i) + shift, p.x(i), p.y(i), p.on(i));
                    w.write(b);
                }
            }
            int port;
            try (java.net.ServerSocket s = new java.net.ServerSocket(0)) {
                port = s.getLocalPort();
            }
            Path script = Path.of(System.getProperty("aerkit.home", "."), "src", "test", "python", "dvp_network.py");
            if (!Files.isRegularFile(script)) throw new IOException(script + ": not found (bench live --server dvp runs it from the aerkit source tree)");
            py = new ProcessBuilder("python3", script.toString(), "pace", Integer.toString(port), file.toString())
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD).redirectError(ProcessBuilder.Redirect.PIPE).start();
            java.io.BufferedReader err = new java.io.BufferedReader(new java.io.InputStreamReader(py.getErrorStream(), java.nio.charset.StandardCharsets.UTF_8));
            String line = err.readLine();
            if (!"listening".equals(line)) throw new IOException("dvp_network.py pace did not start: " + line);
            address = "tcp://127.0.0.1:" + port;
        } else {
            own = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, G, Compression.NONE);
            address = own.address().toString();
        }
        // pre-encoded: ring slot j holds packet j (then j + ring, j + 2 ring, ...) as the framed packets the server sends
        final int ring = preEncoded ? (int) Math.min(packets, (long) pool * ((RING_PACKETS + pool - 1) / pool)) : 0;
        final List<List<java.nio.ByteBuffer>> encoded = new ArrayList<>();
        final int[][] pieceEvents = new int[ring][];
        if (preEncoded) {
            try (Aedat4Stream.Encoder enc = new Aedat4Stream.Encoder(Compression.NONE)) {
                for (int j = 0; j < ring; j++) {
                    EventPacket q = ps.get(j % pool).copy();
                    shift(List.of(q), (long) (j / pool) * cycle);
                    // in direct buffers, as a server process would write them: no copy into a temporary native buffer
                    List<java.nio.ByteBuffer> pieces = new ArrayList<>();
                    enc.events(q, a -> pieces.add(java.nio.ByteBuffer.allocateDirect(a.length).put(a).flip()));
                    encoded.add(pieces);
                    pieceEvents[j] = new int[pieces.size()];
                    for (int i = 0; i < pieces.size(); i++) pieceEvents[j][i] = Math.min(Aedat4Stream.EVENTS_PER_PACKET, q.size() - i * Aedat4Stream.EVENTS_PER_PACKET);
                }
            }
        }
        final long ringShift = preEncoded ? (long) (ring / pool) * cycle : 0;
        LiveOptions lo = new LiveOptions(LiveOptions.Overflow.BLOCK, 64, 0, 10, 20);
        LatencyStats latency = new LatencyStats();
        long events = 0;
        long passed = 0;
        long first = 0;
        long last = 0;
        Map<String, Long> drops;
        ThreadCpuMeter cpu = null;
        try (DvStreamReader r = new DvStreamReader(address, new ReadOptions(1 << 16, 0), lo)) {
            fc.initialize(r.geometry(), null);
            cpu = new ThreadCpuMeter();
            if (own != null) {
                DvStreamServer s = own;
                while (s.clientCount() < 1) Thread.sleep(1);
                sender = new Thread(() -> {
                    long start = System.nanoTime();
                    long delivered = 0; // framed packets handed to the server so far
                    long[] lastPiece = new long[ring]; // the sequence number of each ring slot's last piece
                    for (int k = 0; k < packets; k++) {
                        EventPacket p = ps.get(k % pool);
                        if (preEncoded && k >= ring) {
                            // resend slot k % ring with later timestamps once no client still holds its bytes:
                            // a queue of q packets means every piece older than the last q + 1 was written out
                            int slot = k % ring;
                            while (s.longestQueue() >= delivered - lastPiece[slot] - 1) java.util.concurrent.locks.LockSupport.parkNanos(500_000);
                            for (java.nio.ByteBuffer piece : encoded.get(slot)) Aedat4Stream.Encoder.shiftEventTimestamps(piece, ringShift);
                        } else if (!preEncoded && k > 0 && k % pool == 0) {
                            shift(ps, cycle);
                        }
                        if (!max) {
                            long due = start + Math.round(k * (double) perPacket / perSecond * 1e9);
                            long wait;
                            while ((wait = due - System.nanoTime()) > 0) {
                                java.util.concurrent.locks.LockSupport.parkNanos(Math.min(wait, 200_000));
                            }
                        }
                        // as fast as the client takes them: aerkit's server would drop for a client this slow
                        // (a queue of 64 packets holds tens of ms: waking every 1 ms keeps it full at a
                        // fraction of the CPU that a 50 µs poll took from the client on 2 cores)
                        if (max) while (s.longestQueue() > 64) java.util.concurrent.locks.LockSupport.parkNanos(1_000_000);
                        if (preEncoded) {
                            int slot = k % ring;
                            List<java.nio.ByteBuffer> pieces = encoded.get(slot);
                            for (int i = 0; i < pieces.size(); i++) s.sendEncoded(pieces.get(i), pieceEvents[slot][i]);
                            delivered += pieces.size();
                            lastPiece[slot] = delivered - 1;
                        } else {
                            s.send(null, p);
                        }
                    }
                    sendSeconds[0] = System.nanoTime() - start;
                    s.close(60_000);
                }, "aerkit-bench-sender");
                sender.start();
            }
            long[] got = drive(r, fc, latency);
            cpu.stop();
            events = got[0];
            passed = got[1];
            first = got[2];
            last = got[3];
            drops = new LinkedHashMap<>(r.dropped().asMap());
        } finally {
            if (sender != null) sender.join(60_000);
            if (py != null) {
                py.waitFor(30, TimeUnit.SECONDS);
                py.destroy();
            }
            if (file != null) Files.deleteIfExists(file);
        }
        double secs = (last - first) / 1e9;
        // the same chain over the same packets in memory, in the same minutes: what the network path adds
        FilterChain alone = UsageException.check(() -> FilterRegistry.discover().chain(chain, List.of()));
        alone.initialize(G, null);
        long[] sink = new long[1];
        long shift0 = ps.get(0).firstTimestamp() - t0;
        shift(ps, -shift0); // back to the first timestamps
        long a0 = System.nanoTime();
        for (int k = 0; k < packets; k++) {
            if (k > 0 && k % pool == 0) shift(ps, cycle);
            sink[0] += alone.process(ps.get(k % pool)).size();
        }
        double aloneSecs = (System.nanoTime() - a0) / 1e9;
        Map<String, Object> res = new LinkedHashMap<>();
        res.put("server", server);
        res.put("server_encodes", server.equals("dvp") ? "dv-processing" : preEncoded ? "no (pre-encoded once, " + ring + " packets, timestamps rewritten)" : "yes (each packet as it is sent)");
        res.put("input", input == null ? "random events" : input.toString());
        res.put("sensor", G.width() + "x" + G.height());
        res.put("chain", chain);
        res.put("rate", max ? "max" : perSecond);
        res.put("events_per_packet", perPacket);
        res.put("events", events);
        res.put("events_out", passed);
        res.put("seconds", secs);
        res.put("mev_per_s", secs > 0 ? events / secs / 1e6 : 0.0);
        res.put("latency_arrival_to_output", latency.summary());
        res.put("chain_alone_mev_per_s", (double) packets * perPacket / aloneSecs / 1e6);
        res.put("chain_alone_events_out", sink[0]);
        res.put("dropped", drops);
        // CPU time of the live part (connected until the last output), less load-sensitive than wall time
        Map<String, Object> c = new LinkedHashMap<>();
        double mev = Math.max(events, 1) / 1e6;
        double clientChain = cpu.seconds("main", "aerkit-live");
        c.put("wall_s", Math.round(cpu.wallSeconds() * 1e4) / 1e4);
        c.put("process_s", Math.round(cpu.processSeconds() * 1e4) / 1e4);
        c.put("client_and_chain_s", Math.round(clientChain * 1e4) / 1e4);
        c.put("process_ms_per_mev", Math.round(cpu.processSeconds() / mev * 1e6) / 1e3);
        c.put("client_and_chain_ms_per_mev", Math.round(clientChain / mev * 1e6) / 1e3);
        c.put("threads_s", cpu.byRole());
        c.put("jit_compile_s", cpu.jitSeconds());
        c.put("gc_s", cpu.gcSeconds());
        res.put("cpu", c);
        if (json) {
            spec.commandLine().getOut().println(io.aerkit.io.Json.writeLine(res));
        } else {
            Map<String, Object> l = latency.summary();
            spec.commandLine().getOut().printf(Locale.ROOT, "live %s → %s, %s: %,d events in %.3f s = %.2f M events/s (the chain alone on the same packets: %.2f); latency arrival→output median %s ms, p99 %s ms, max %s ms; CPU per M events: %.2f ms client+chain, %.2f ms whole process%s%n",
                    server, chain, max ? "as fast as possible" : String.format(Locale.ROOT, "%,d events/s", perSecond), events, secs,
                    events / Math.max(secs, 1e-9) / 1e6, (double) packets * perPacket / aloneSecs / 1e6, l.get("median_ms"), l.get("p99_ms"), l.get("max_ms"),
                    clientChain / mev * 1e3, cpu.processSeconds() / mev * 1e3, drops.isEmpty() ? "" : "; dropped " + drops);
        }
        // every event sent arrived (block mode loses nothing), and the chain passed what it passes in memory
        boolean ok = events == (long) packets * perPacket && passed == sink[0];
        if (!ok) spec.commandLine().getErr().printf(Locale.ROOT, "bench live: %d events of %d arrived; the chain passed %d, alone %d%n", events, (long) packets * perPacket, passed, sink[0]);
        return ok ? 0 : 1;
    }

    /**
     * The timed loop: reads the stream into the chain until it ends; {events, events out, first
     * arrival, last output (System.nanoTime)}. A method of its own, so the JIT compiles this loop
     * and not {@link #call} (over 3 KB of bytecode: compiling it with OSR took the 2 vCPUs for
     * a good part of the timed run).
     */
    private static long[] drive(DvStreamReader r, FilterChain fc, LatencyStats latency) throws IOException {
        Batch b = new Batch();
        long[] out = new long[4];
        java.util.function.Consumer<EventPacket> sink = p -> out[1] += p.size();
        while (r.read(b)) {
            if (out[2] == 0) out[2] = r.lastArrivalNanos();
            out[0] += b.events().size();
            fc.process(b, sink);
            out[3] = System.nanoTime();
            latency.add(out[3] - r.lastArrivalNanos());
        }
        return out;
    }

    /** Adds {@code d} to every timestamp of {@code ps}. */
    private static void shift(List<EventPacket> ps, long d) {
        for (EventPacket q : ps) {
            long[] tq = q.timestamps();
            for (int i = q.offset(), end = i + q.size(); i < end; i++) tq[i] += d;
        }
    }
}
