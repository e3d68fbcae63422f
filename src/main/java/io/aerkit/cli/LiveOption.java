package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.aedat4.Compression;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.io.dvnet.LatencyStats;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.io.dvnet.StreamOut;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The live-stream options of run and view (docs/formats.md, "DV network streams"): how a
 * {@code tcp://} or {@code unix:} input is read, and the {@code --stream-out} servers.
 */
final class LiveOption {
    @picocli.CommandLine.Mixin
    LiveInputOptions input = new LiveInputOptions();

    @Option(names = "--stream-out", paramLabel = "[KIND=]ADDRESS",
            description = {"Serve the chain's passed events as a DV network stream (dv-processing's NetworkReader, DV read it):",
                    "tcp://127.0.0.1:PORT or unix:/path; KIND frames=, imu= or triggers= serves that stream instead (repeatable)."})
    List<String> streamOut = new ArrayList<>();

    @Option(names = "--stream-out-compression", defaultValue = "NONE",
            description = "Packet compression of --stream-out: NONE (default, as DV's network servers), LZ4, LZ4_HIGH, ZSTD, ZSTD_HIGH.")
    String streamOutCompression;

    @Option(names = "--stream-out-wait", paramLabel = "CLIENTS", defaultValue = "0",
            description = "Wait until this many clients connected to every --stream-out server before the first packet (default: ${DEFAULT-VALUE}).")
    int waitClients;

    /** The reading options; a bad value is bad usage. */
    LiveOptions options() {
        return UsageException.check(input::parse);
    }

    /** Checks --stream-out and its compression before any work; bad usage otherwise. */
    void check() {
        UsageException.check(() -> {
            for (String s : streamOut) StreamOut.check(s);
            Compression.parse(streamOutCompression);
            if (waitClients < 0) throw new IllegalArgumentException("--stream-out-wait must be >= 0");
        });
    }

    /** The hooks of one replay: --stream-out servers, latency of live input. */
    Replay.LiveHooks hooks(PrintWriter err) {
        return new Hooks(err);
    }

    private final class Hooks implements Replay.LiveHooks {
        private final PrintWriter err;
        private final LatencyStats latency = new LatencyStats();
        private StreamOut out;

        Hooks(PrintWriter err) { this.err = err; }

        @Override
        public void opened(RecordingReader reader) throws IOException {
            if (streamOut.isEmpty()) return;
            out = StreamOut.open(streamOut, reader.geometry(), Compression.parse(streamOutCompression));
            for (DvStreamServer s : out.servers()) {
                err.println("aerkit: serving " + s.kind().word() + " on " + s.address());
            }
            err.flush();
            if (waitClients > 0) {
                for (DvStreamServer s : out.servers()) {
                    while (s.clientCount() < waitClients) {
                        try {
                            Thread.sleep(10);
                        } catch (InterruptedException e) {
                            Thread.currentThread().interrupt();
                            throw new java.io.InterruptedIOException("interrupted while waiting for clients of " + s.address());
                        }
                    }
                }
            }
        }

        @Override
        public void passed(EventPacket p) {
            if (out != null) out.events(p);
        }

        @Override
        public void processed(Batch b, RecordingReader reader) {
            if (out != null) out.aux(b);
            if (reader instanceof DvStreamReader d) latency.add(System.nanoTime() - d.lastArrivalNanos());
        }

        @Override
        public Map<String, Object> summary(RecordingReader reader) {
            Map<String, Object> m = new LinkedHashMap<>();
            if (reader instanceof DvStreamReader d) {
                m.put("overflow", input.overflowWord());
                m.put("connections", d.connectionReport());
                m.put("latency_arrival_to_output", latency.summary());
            }
            if (out != null) {
                out.close(StreamOut.CLOSE_WAIT_MS * 2 + 5000); // each client gets what is queued for it first: the report is final
                m.put("stream_out", out.report());
            }
            return m;
        }

        @Override
        public void close() {
            if (out != null) out.close(2000);
        }
    }
}
