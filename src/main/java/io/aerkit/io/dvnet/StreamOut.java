package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.aedat4.Compression;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The servers of {@code --stream-out}: each spec {@code [KIND=]ADDRESS} (KIND events, frames, imu
 * or triggers; events when omitted) is one {@link DvStreamServer}, as DV serves one stream per
 * server. The chain's passed events go to the events servers, the batch's frames, IMU samples
 * and triggers to theirs. Used from the chain's thread.
 */
public final class StreamOut implements AutoCloseable {
    private final List<DvStreamServer> servers = new ArrayList<>();

    private boolean closed;

    private StreamOut() { }

    /** Checks a spec without opening anything; IllegalArgumentException with the reason. */
    public static void check(String spec) {
        parse(spec);
    }

    private static Object[] parse(String spec) {
        String s = spec.trim();
        DvStreamServer.Kind kind = DvStreamServer.Kind.EVENTS;
        int eq = s.indexOf('=');
        if (eq > 0 && !DvAddress.isLive(s.substring(0, eq))) {
            kind = DvStreamServer.Kind.parse(s.substring(0, eq).trim());
            s = s.substring(eq + 1).trim();
        }
        return new Object[]{kind, DvAddress.parse(s)};
    }

    /** Opens a server for each spec, for a sensor {@code g}; nothing stays open when one fails. */
    public static StreamOut open(List<String> specs, SensorGeometry g, Compression compression) throws IOException {
        return open(specs, g, compression, CLOSE_WAIT_MS);
    }

    /**
     * How long, at the end, each client may take to close its side first: dv-processing's
     * NetworkReader drops what it has queued but not handed out when the server closes first.
     */
    public static final long CLOSE_WAIT_MS = 2000;

    /** As above, with the clients' close wait (0: none). */
    public static StreamOut open(List<String> specs, SensorGeometry g, Compression compression, long closeWaitMs) throws IOException {
        StreamOut o = new StreamOut();
        try {
            for (String spec : specs) {
                Object[] p = parse(spec);
                o.servers.add(new DvStreamServer((DvAddress) p[1], (DvStreamServer.Kind) p[0], g, compression, closeWaitMs));
            }
        } catch (IOException | RuntimeException e) {
            o.close(0);
            throw e;
        }
        return o;
    }

    public List<DvStreamServer> servers() { return servers; }

    /** Sends an output packet of the chain (valid only during the call) to the events servers. */
    public void events(EventPacket passed) {
        for (DvStreamServer s : servers) if (s.kind() == DvStreamServer.Kind.EVENTS) s.send(null, passed);
    }

    /** Sends the batch's frames, IMU samples and triggers to their servers. */
    public void aux(Batch b) {
        for (DvStreamServer s : servers) if (s.kind() != DvStreamServer.Kind.EVENTS) s.send(b, null);
    }

    /** Per server: address, kind, packets, and per client what was sent and dropped. */
    public List<Map<String, Object>> report() {
        List<Map<String, Object>> l = new ArrayList<>();
        for (DvStreamServer s : servers) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("address", s.address().toString());
            m.put("stream", s.kind().word());
            m.put("packets", s.packets());
            m.put("clients", s.clientReport());
            l.add(m);
        }
        return l;
    }

    /** Closes every server, giving each client up to {@code lingerMs} to receive what is queued for it. */
    public void close(long lingerMs) {
        if (closed) return;
        closed = true;
        for (DvStreamServer s : servers) s.close(lingerMs);
    }

    @Override
    public void close() { close(2000); }
}
