package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Compression;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * aerkit's DV network stream server and client against each other on loopback (no Python): what
 * the servers send arrives exactly, merged in time order from one server per stream, over TCP and
 * UNIX sockets, in every compression; --live-overflow drop counts what it drops; a lost server is
 * reconnected to, and one that comes back with another sensor is an error.
 */
class DvLoopbackTest {
    static final SensorGeometry G = new SensorGeometry(346, 260, "loopback_test");
    @TempDir Path tmp;

    /** Everything a test sends, cut into batches of 10 ms. */
    record Sent(List<Batch> batches, EventPacket events, List<Frame> frames, ImuPacket imu, TriggerPacket triggers) { }

    static Sent synthetic(long seed, int events) {
        Random rnd = new Random(seed);
        List<Batch> bs = new ArrayList<>();
        EventPacket all = new EventPacket(events);
        List<Frame> frames = new ArrayList<>();
        ImuPacket imu = new ImuPacket();
        TriggerPacket tr = new TriggerPacket();
        long t = 1_700_000_000_000_000L;
        Batch b = new Batch();
        long sliceEnd = t + 10_000;
        for (int i = 0; i < events; i++) {
            t += rnd.nextInt(10);
            if (t >= sliceEnd) {
                // the slice's frame, IMU samples and trigger, at times inside it
                long s = sliceEnd - 10_000;
                byte[] px = new byte[40 * 30];
                rnd.nextBytes(px);
                Frame f = Frame.of8Bit(s + 5000, s + 4000, s + 6000, 40, 30, 1, 3, 4, px);
                b.frames().add(f);
                frames.add(f);
                for (int k = 0; k < 10; k++) {
                    b.imu().add(s + k * 1000L, rnd.nextFloat(), rnd.nextFloat(), 1f, rnd.nextFloat(), 0f, -1f, 30f, 0f, 0f, 0f);
                }
                imu.addAll(b.imu());
                b.triggers().add(s + 7, rnd.nextInt(10));
                tr.add(s + 7, b.triggers().type(0));
                bs.add(b);
                b = new Batch();
                sliceEnd += 10_000;
            }
            int x = rnd.nextInt(G.width());
            int y = rnd.nextInt(G.height());
            boolean on = rnd.nextBoolean();
            b.events().add(t, x, y, on);
            all.add(t, x, y, on);
        }
        bs.add(b);
        return new Sent(bs, all, frames, imu, tr);
    }

    static DvStreamServer serve(DvStreamServer.Kind k, Compression c) throws IOException {
        return new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), k, G, c);
    }

    static void awaitClients(DvStreamServer s, int n) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (s.clientCount() < n) {
            assertTrue(System.nanoTime() < deadline, "no client connected to " + s);
            Thread.sleep(5);
        }
    }

    static LiveOptions noReconnect() { return LiveOptions.DEFAULT.withReconnectSeconds(0); }

    /** Reads everything into one batch (events, frames, imu, triggers concatenated), checking time order per kind. */
    static Batch readAll(DvStreamReader r) throws IOException {
        Batch all = new Batch();
        Batch b = new Batch();
        while (r.read(b)) {
            if (!all.events().isEmpty() && !b.events().isEmpty()) assertTrue(b.events().firstTimestamp() >= all.events().lastTimestamp(), "events out of order");
            all.events().addAll(b.events());
            all.frames().addAll(b.frames());
            all.imu().addAll(b.imu());
            all.triggers().addAll(b.triggers());
        }
        return all;
    }

    static void assertSame(Sent s, Batch got) {
        assertTrue(s.events().contentEquals(got.events()), "events differ: sent " + s.events().size() + ", got " + got.events().size());
        assertEquals(s.frames().size(), got.frames().size(), "frames");
        for (int i = 0; i < s.frames().size(); i++) {
            Frame a = s.frames().get(i);
            Frame b = got.frames().get(i);
            assertEquals(a.timestampUs(), b.timestampUs());
            assertEquals(a.exposureStartUs(), b.exposureStartUs());
            assertEquals(a.exposureEndUs(), b.exposureEndUs());
            assertEquals(a.positionX(), b.positionX());
            assertArrayEquals(a.data8(), b.data8());
        }
        assertTrue(s.imu().contentEquals(got.imu()), "IMU samples differ");
        assertEquals(s.triggers().size(), got.triggers().size(), "triggers");
        for (int i = 0; i < s.triggers().size(); i++) {
            assertEquals(s.triggers().t(i), got.triggers().t(i));
            assertEquals(s.triggers().type(i), got.triggers().type(i));
        }
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void fourServersMergedArriveExactly(Compression c) throws Exception {
        Sent s = synthetic(c.ordinal(), 200_000);
        List<DvStreamServer> servers = new ArrayList<>();
        for (DvStreamServer.Kind k : DvStreamServer.Kind.values()) servers.add(serve(k, c));
        StringBuilder spec = new StringBuilder();
        for (DvStreamServer sv : servers) spec.append(spec.length() == 0 ? "" : ",").append(sv.address());
        try (DvStreamReader r = new DvStreamReader(spec.toString(), ReadOptions.DEFAULT, noReconnect())) {
            assertEquals(G, r.geometry());
            for (DvStreamServer sv : servers) awaitClients(sv, 1);
            Thread sender = new Thread(() -> {
                for (Batch b : s.batches()) for (DvStreamServer sv : servers) sv.send(b, b.events());
                for (DvStreamServer sv : servers) sv.close(5000);
            });
            sender.start();
            Batch got = readAll(r);
            sender.join();
            assertSame(s, got);
            assertEquals(0, r.dropped().total(), r.dropped().toString());
            for (DvStreamServer sv : servers) assertEquals(0L, sv.clientReport().get(0).get("packets_dropped"));
        }
    }

    @Test
    void unixSocketCarriesTheEvents() throws Exception {
        Sent s = synthetic(7, 100_000);
        Path sock = tmp.resolve("dv.sock");
        DvStreamServer sv = new DvStreamServer(DvAddress.parse("unix:" + sock), DvStreamServer.Kind.EVENTS, G, Compression.LZ4);
        try (DvStreamReader r = new DvStreamReader("unix:" + sock, ReadOptions.DEFAULT, noReconnect())) {
            awaitClients(sv, 1);
            for (Batch b : s.batches()) sv.send(b, b.events());
            sv.close(5000);
            Batch got = readAll(r);
            assertTrue(s.events().contentEquals(got.events()), "events differ over the UNIX socket");
            assertTrue(got.frames().isEmpty() && got.imu().isEmpty(), "an events server sends events only");
        }
    }

    @Test
    void dropModeCountsWhatTheSlowChainMissed() throws Exception {
        Sent s = synthetic(3, 300_000);
        DvStreamServer sv = serve(DvStreamServer.Kind.EVENTS, Compression.NONE);
        LiveOptions o = noReconnect().withOverflow(LiveOptions.Overflow.DROP).withQueuePackets(2);
        try (DvStreamReader r = new DvStreamReader(sv.address().toString(), ReadOptions.byCount(1000), o)) {
            awaitClients(sv, 1);
            for (Batch b : s.batches()) sv.send(b, b.events());
            sv.close(5000);
            Batch b = new Batch();
            long got = 0;
            long last = Long.MIN_VALUE;
            while (r.read(b)) {
                got += b.events().size();
                assertTrue(b.events().firstTimestamp() >= last);
                last = b.events().lastTimestamp();
                Thread.sleep(2); // a chain slower than the stream
            }
            long dropped = r.dropped().get("live_overflow_events");
            assertTrue(r.dropped().get("live_overflow_packets") > 0, "a 2-packet queue behind a slow chain drops: " + r.dropped());
            assertEquals(s.events().size(), got + dropped, "every event is either delivered or counted as dropped");
        }
    }

    @Test
    void aClientThatDoesNotReadNeverBlocksTheServerNorTheOthers() throws Exception {
        Sent s = synthetic(8, 1_000_000);
        DvStreamServer sv = serve(DvStreamServer.Kind.EVENTS, Compression.NONE);
        // a client that connects and never reads a byte
        try (java.net.Socket stuck = new java.net.Socket("127.0.0.1", sv.address().port());
             DvStreamReader r = new DvStreamReader(sv.address().toString(), ReadOptions.DEFAULT, noReconnect())) {
            awaitClients(sv, 2);
            EventPacket got = new EventPacket();
            Thread reader = new Thread(() -> {
                try {
                    Batch b = new Batch();
                    while (r.read(b)) got.addAll(b.events());
                } catch (IOException e) {
                    throw new IllegalStateException(e);
                }
            });
            reader.start();
            // 1,000 packets of 1,000 events: far more than the stuck client's queue and socket buffers hold
            // paced to the reading client (whose own queue would overflow in a burst), never to the stuck one
            long k = 0;
            for (Batch b : s.batches()) {
                for (int i = 0; i < b.events().size(); i += 1000) {
                    // (paced to the reading client itself: early on the stuck one's socket buffers take
                    // hundreds of packets, and pacing to the most-sent client let the reader's queue overflow)
                    while (k - sentToOthers(sv, stuck.getLocalPort()) > 100) Thread.sleep(1);
                    sv.send(null, b.events().slice(i, Math.min(b.events().size(), i + 1000)));
                    k++;
                }
            }
            long sent = sv.packets();
            // the reading client has everything before the server closes
            long deadline = System.nanoTime() + 30_000_000_000L;
            while (got.size() < s.events().size() && System.nanoTime() < deadline) Thread.sleep(5);
            List<java.util.Map<String, Object>> clients = sv.clientReport();
            sv.close(500);
            reader.join(30_000);
            assertTrue(s.events().contentEquals(got), "the reading client got every event: " + got.size() + " of " + s.events().size());
            long dropped = 0;
            long delivered = 0;
            for (java.util.Map<String, Object> c : clients) {
                dropped += (Long) c.get("packets_dropped");
                delivered += (Long) c.get("packets_dropped") == 0 ? 1 : 0;
            }
            assertTrue(dropped > 0, "the stuck client's packets are dropped and counted: " + clients);
            assertEquals(1, delivered, "only the stuck client dropped: " + clients);
            assertTrue(sent >= 1000, "every packet was handed to the clients: " + sent);
        }
    }

    /** Packets sent to the clients other than the one at local port {@code port} (the most of them). */
    private static long sentToOthers(DvStreamServer sv, int port) {
        long m = 0;
        for (java.util.Map<String, Object> c : sv.clientReport()) {
            if (!String.valueOf(c.get("peer")).endsWith(":" + port)) m = Math.max(m, (Long) c.get("packets_sent"));
        }
        return m;
    }

    @Test
    void blockModeLosesNothingBehindASlowChain() throws Exception {
        Sent s = synthetic(4, 100_000);
        DvStreamServer sv = serve(DvStreamServer.Kind.EVENTS, Compression.NONE);
        LiveOptions o = noReconnect().withQueuePackets(1);
        try (DvStreamReader r = new DvStreamReader(sv.address().toString(), ReadOptions.byCount(1000), o)) {
            awaitClients(sv, 1);
            for (Batch b : s.batches()) sv.send(b, b.events());
            sv.close(10_000);
            Batch all = new Batch();
            Batch b = new Batch();
            while (r.read(b)) {
                all.events().addAll(b.events());
                Thread.sleep(1);
            }
            assertTrue(s.events().contentEquals(all.events()));
            assertEquals(0, r.dropped().total());
        }
    }

    @Test
    void aLostServerIsReconnectedAndEventsBeforeAreKept() throws Exception {
        Sent s = synthetic(5, 100_000);
        int half = s.batches().size() / 2;
        DvStreamServer a = serve(DvStreamServer.Kind.EVENTS, Compression.NONE);
        DvAddress at = a.address();
        LiveOptions o = LiveOptions.DEFAULT.withReconnectSeconds(5);
        try (DvStreamReader r = new DvStreamReader(at.toString(), ReadOptions.DEFAULT, o)) {
            awaitClients(a, 1);
            for (Batch b : s.batches().subList(0, half)) a.send(b, b.events());
            a.close(5000);
            DvStreamServer b2 = new DvStreamServer(at, DvStreamServer.Kind.EVENTS, G, Compression.NONE);
            Thread sender = new Thread(() -> {
                try {
                    awaitClients(b2, 1);
                } catch (InterruptedException e) {
                    return;
                }
                for (Batch b : s.batches().subList(half, s.batches().size())) b2.send(b, b.events());
                b2.close(5000);
            });
            sender.start();
            EventPacket got = new EventPacket();
            Batch b = new Batch();
            while (got.size() < s.events().size() && r.read(b)) got.addAll(b.events());
            sender.join();
            assertTrue(s.events().contentEquals(got), "sent " + s.events().size() + ", got " + got.size());
            assertEquals(1, r.connectionReport().get(0).get("reconnects"));
            r.stop(); // as Ctrl-C: the stream ends at once (instead of retrying for 5 s)
            assertEquals(false, r.read(b));
        }
    }

    @Test
    void aServerBackWithAnotherSensorIsAnError() throws Exception {
        Sent s = synthetic(6, 20_000);
        DvStreamServer a = serve(DvStreamServer.Kind.EVENTS, Compression.NONE);
        DvAddress at = a.address();
        try (DvStreamReader r = new DvStreamReader(at.toString(), ReadOptions.DEFAULT, LiveOptions.DEFAULT.withReconnectSeconds(5))) {
            awaitClients(a, 1);
            for (Batch b : s.batches()) a.send(b, b.events());
            a.close(5000);
            DvStreamServer other = new DvStreamServer(at, DvStreamServer.Kind.EVENTS, new SensorGeometry(640, 480, "other"), Compression.NONE);
            try {
                EventPacket got = new EventPacket();
                Batch b = new Batch();
                RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
                    while (r.read(b)) got.addAll(b.events());
                });
                assertTrue(e.getMessage().startsWith(at + ": "), e.getMessage());
                assertTrue(e.getMessage().contains("the sensor changed from 346x260 'loopback_test' to 640x480 'other'"), e.getMessage());
                assertTrue(s.events().contentEquals(got), "the events before the fault are kept");
            } finally {
                other.close(0);
            }
        }
    }
}
