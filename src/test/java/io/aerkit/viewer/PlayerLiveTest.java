package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.aedat4.Compression;
import io.aerkit.io.dvnet.DvAddress;
import io.aerkit.io.dvnet.DvStreamReader;
import io.aerkit.io.dvnet.DvStreamServer;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.SimulatedRecording;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedDeque;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The viewer's playback on a live stream (headless: the Player without a window): a generator
 * stream served by aerkit's server plays as it arrives, with no duration and no seeking, and
 * {@code view --stream-out} serves exactly the events the viewer's chain passed.
 */
class PlayerLiveTest {
    @Test
    void aLiveStreamPlaysAsItArrivesAndIsServedOn() throws Exception {
        EventPacket sent = new EventPacket();
        List<Batch> batches = new java.util.ArrayList<>();
        SensorGeometry g;
        try (SimulatedRecording r = new SimulatedRecording(new Simulator(Scenes.create("rotating-bar")), null, 300_000)) {
            g = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) {
                sent.addAll(b.events());
                batches.add(b);
                b = new Batch();
            }
        }
        DvStreamServer server = new DvStreamServer(DvAddress.parse("tcp://127.0.0.1:0"), DvStreamServer.Kind.EVENTS, g, Compression.LZ4);
        int outPort;
        try (java.net.ServerSocket s = new java.net.ServerSocket(0)) {
            outPort = s.getLocalPort();
        }
        ConcurrentLinkedDeque<Snapshot> snaps = new ConcurrentLinkedDeque<>();
        Player player = new Player(snaps::add, new Sources(java.util.Map.of(), LiveOptions.DEFAULT.withReconnectSeconds(0)));
        try {
            FilterChain chain = FilterRegistry.discover().chain("refractory", List.of());
            player.setChain(chain, null);
            player.setStreamOut(List.of("tcp://127.0.0.1:" + outPort), Compression.NONE);
            // opening waits for the first packet: send it from another thread
            Thread feeder = new Thread(() -> {
                try {
                    while (server.clientCount() < 1) Thread.sleep(2);
                    server.send(batches.get(0), batches.get(0).events());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
            feeder.start();
            player.open(Path.of(server.address().toString())).get(20, TimeUnit.SECONDS);
            feeder.join();
            EventPacket served = new EventPacket();
            Thread client = new Thread(() -> {
                try (DvStreamReader r = new DvStreamReader("tcp://127.0.0.1:" + outPort, ReadOptions.DEFAULT,
                        LiveOptions.DEFAULT.withReconnectSeconds(0).withStallSeconds(30))) {
                    Batch b = new Batch();
                    while (r.read(b)) served.addAll(b.events());
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                }
            });
            client.start();
            // the player's server has its client before the rest is sent (the first packet went before it connected)
            long deadline = System.nanoTime() + 20_000_000_000L;
            while (player.eventsIn() < batches.get(0).events().size() && System.nanoTime() < deadline) Thread.sleep(5);
            while (player.streamOutClients() < 1 && System.nanoTime() < deadline) Thread.sleep(5);
            for (Batch b : batches.subList(1, batches.size())) server.send(b, b.events());
            server.close(10_000);
            deadline = System.nanoTime() + 30_000_000_000L;
            while (!(snaps.peekLast() != null && snaps.peekLast().atEnd()) && System.nanoTime() < deadline) Thread.sleep(10);
            Snapshot end = snaps.peekLast();
            assertTrue(end != null && end.atEnd(), "the player reached the end of the stream");
            assertEquals(sent.size(), player.eventsIn(), "every event sent was played");
            assertEquals("DV-NET", end.format());
            player.seek(1000);
            Thread.sleep(200);
            assertTrue(snaps.peekLast().message() != null && snaps.peekLast().message().contains("a live stream cannot seek"), String.valueOf(snaps.peekLast().message()));
            player.close(); // closes the stream-out server: the client's stream ends
            client.join(30_000);
            // what refractory passes of the events after the first packet, fed in the same packets
            FilterChain ref = FilterRegistry.discover().chain("refractory", List.of());
            ref.initialize(g, null);
            EventPacket passed = new EventPacket();
            for (int i = 0; i < batches.size(); i++) {
                boolean record = i > 0;
                ref.process(batches.get(i), p -> { if (record) passed.addAll(p); });
            }
            assertTrue(passed.contentEquals(served), "served " + served.size() + " of the " + passed.size() + " events passed after the client connected");
        } finally {
            player.close();
            server.close(0);
        }
    }
}
