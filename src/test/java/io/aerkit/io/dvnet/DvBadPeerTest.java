package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Stream;
import io.aerkit.io.aedat4.Compression;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Servers that misbehave: a wrong header, a packet cut in half, a packet of an undeclared stream
 * or of the wrong FlatBuffer type, a huge declared size, a stall. Each is a clear error naming the
 * stream, its byte offset and the problem, after every event before the fault was returned; none
 * makes the reader allocate what the peer only claims.
 */
class DvBadPeerTest {
    static final SensorGeometry G = new SensorGeometry(128, 128, "bad_peer_test");

    /** A one-client server on a free loopback port that sends {@code bytes}, then (unless it stalls) closes. */
    static final class Peer implements AutoCloseable {
        final ServerSocket server;
        final Thread thread;

        Peer(byte[] bytes, long holdOpenMs) throws IOException {
            server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
            thread = new Thread(() -> {
                try (Socket s = server.accept()) {
                    OutputStream o = s.getOutputStream();
                    o.write(bytes);
                    o.flush();
                    Thread.sleep(holdOpenMs);
                } catch (IOException | InterruptedException ignored) {
                    // the test ended
                }
            });
            thread.setDaemon(true);
            thread.start();
        }

        String address() { return "tcp://127.0.0.1:" + server.getLocalPort(); }

        @Override
        public void close() throws IOException {
            thread.interrupt();
            server.close();
        }
    }

    static byte[] header() { return Aedat4Stream.serverHeader("EVTS", "events", G, Compression.NONE); }

    /** Two good packets of 1000 events each. */
    static EventPacket events() {
        EventPacket e = new EventPacket();
        for (int i = 0; i < 2000; i++) e.add(1000 + i, i % 128, (i / 128) % 128, i % 3 == 0);
        return e;
    }

    static List<byte[]> packets(EventPacket e) {
        List<byte[]> l = new ArrayList<>();
        try (Aedat4Stream.Encoder enc = new Aedat4Stream.Encoder(Compression.NONE)) {
            enc.events(e.slice(0, 1000), l::add);
            enc.events(e.slice(1000, 2000), l::add);
        }
        return l;
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte[] p : parts) o.writeBytes(p);
        return o.toByteArray();
    }

    static byte[] packetHeader(int stream, int size) {
        return ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN).putInt(stream).putInt(size).array();
    }

    static LiveOptions options() { return LiveOptions.DEFAULT.withReconnectSeconds(0).withStallSeconds(2); }

    /** Reads until the error; asserts the events before it were all returned. */
    static RecordingFormatException readToError(String address, EventPacket before, LiveOptions o) throws IOException {
        EventPacket got = new EventPacket();
        try (DvStreamReader r = new DvStreamReader(address, ReadOptions.DEFAULT, o)) {
            Batch b = new Batch();
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
                while (r.read(b)) got.addAll(b.events());
            });
            assertTrue(before.contentEquals(got), "the " + before.size() + " events before the fault are returned, got " + got.size());
            return e;
        }
    }

    @Test
    void aFileInsteadOfAStreamIsNotADvStream() throws Exception {
        byte[] file = "#!AER-DAT4.0\r\n".getBytes(StandardCharsets.US_ASCII);
        try (Peer p = new Peer(concat(file, header()), 2000)) {
            RecordingFormatException e = assertThrows(RecordingFormatException.class,
                    () -> new DvStreamReader(p.address(), ReadOptions.DEFAULT, options()).close());
            assertEquals(p.address() + ": byte 0: not a DV network stream: the header length is 1161896227 (a DV stream starts with the IOHeader's length, "
                    + "8..1048576; first bytes 23214145)", e.getMessage());
        }
    }

    @Test
    void aHeaderThatIsNotAnIoHeaderIsAnError() throws Exception {
        byte[] h = header();
        h[8] = 'X'; // the IOHE identifier
        try (Peer p = new Peer(h, 2000)) {
            RecordingFormatException e = assertThrows(RecordingFormatException.class,
                    () -> new DvStreamReader(p.address(), ReadOptions.DEFAULT, options()).close());
            assertTrue(e.getMessage().startsWith(p.address() + ": byte 8: not a DV network stream: corrupt IOHeader: FlatBuffer identifier 'XOHE', expected 'IOHE'"),
                    e.getMessage());
        }
    }

    @Test
    void aPacketCutInHalfKeepsTheEventsBefore() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        byte[] cut = java.util.Arrays.copyOf(ps.get(1), ps.get(1).length / 2);
        try (Peer p = new Peer(concat(header(), ps.get(0), cut), 0)) {
            RecordingFormatException x = readToError(p.address(), e.slice(0, 1000), options());
            assertEquals(RecordingFormatException.Kind.TRUNCATED, x.kind());
            long at = header().length + ps.get(0).length;
            assertEquals(p.address() + ": byte " + at + ": the connection ended " + (cut.length - 8) + " bytes into a packet of "
                    + (ps.get(1).length - 8) + " bytes (packet lost)", x.getMessage());
        }
    }

    @Test
    void aPacketOfAnUndeclaredStreamIsAnError() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        byte[] other = ps.get(1).clone();
        other[0] = 5;
        try (Peer p = new Peer(concat(header(), ps.get(0), other), 2000)) {
            RecordingFormatException x = readToError(p.address(), e.slice(0, 1000), options());
            assertEquals(RecordingFormatException.Kind.DAMAGED, x.kind());
            assertEquals(p.address() + ": byte " + (header().length + ps.get(0).length) + ": packet header names stream 5, which the stream's header "
                    + "does not declare (not a DV stream, or out of step)", x.getMessage());
        }
    }

    @Test
    void aPacketOfAnotherTypeIsAnError() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        byte[] imus = ps.get(1).clone();
        // the body's size-prefixed FlatBuffer: prefix (4), root offset (4), identifier
        System.arraycopy("IMUS".getBytes(StandardCharsets.US_ASCII), 0, imus, 8 + 8, 4);
        try (Peer p = new Peer(concat(header(), ps.get(0), imus), 2000)) {
            RecordingFormatException x = readToError(p.address(), e.slice(0, 1000), options());
            assertTrue(x.getMessage().startsWith(p.address() + ": byte " + (header().length + ps.get(0).length) + ": packet of stream 0, "
                    + (imus.length - 8) + " bytes: corrupt packet FlatBuffer: FlatBuffer identifier 'IMUS', expected 'EVTS'"), x.getMessage());
        }
    }

    @Test
    void aHugeDeclaredSizeIsRefusedBeforeAnyAllocation() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        try (Peer p = new Peer(concat(header(), ps.get(0), packetHeader(0, Integer.MAX_VALUE)), 2000)) {
            RecordingFormatException x = readToError(p.address(), e.slice(0, 1000), options());
            assertEquals(p.address() + ": byte " + (header().length + ps.get(0).length) + ": packet declares 2147483647 bytes, over the limit of 67108864",
                    x.getMessage());
        }
    }

    @Test
    void aClaimedSizeUnderTheLimitCostsOnlyWhatArrives() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        // 60 MiB claimed, 100 bytes sent, then the server stalls
        byte[] claim = concat(packetHeader(0, 60 << 20), new byte[100]);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) java.lang.management.ManagementFactory.getThreadMXBean();
        try (Peer p = new Peer(concat(header(), ps.get(0), claim), 5000)) {
            long before = totalAllocated(mx);
            long directBefore = directBytes();
            RecordingFormatException x = readToError(p.address(), e.slice(0, 1000), options().withStallSeconds(0.3));
            long allocated = totalAllocated(mx) - before;
            // the connection reads into a direct buffer: that must not grow to the claim either
            long direct = directBytes() - directBefore;
            assertEquals(RecordingFormatException.Kind.TRUNCATED, x.kind());
            assertTrue(x.getMessage().contains("the server stalled: no data for 0.3 s inside a packet"), x.getMessage());
            assertTrue(allocated < 16 << 20, "the reader's threads allocated " + allocated + " bytes for a packet that only claimed 60 MiB");
            assertTrue(direct < 16 << 20, "the reader took " + direct + " bytes of direct memory for a packet that only claimed 60 MiB");
        }
    }

    @Test
    void aStalledServerIsAnErrorAfterTheEventsBefore() throws Exception {
        EventPacket e = events();
        List<byte[]> ps = packets(e);
        try (Peer p = new Peer(concat(header(), ps.get(0), ps.get(1)), 10_000)) {
            long t0 = System.nanoTime();
            RecordingFormatException x = readToError(p.address(), e, options().withStallSeconds(0.3));
            double s = (System.nanoTime() - t0) / 1e9;
            assertEquals(p.address() + ": byte " + (header().length + ps.get(0).length + ps.get(1).length) + ": the server stalled: no data for 0.3 s",
                    x.getMessage());
            assertTrue(s < 5, "the stall is reported after the timeout, not when the server gives up: " + s + " s");
        }
    }

    /** Direct buffer memory in use now (not yet collected buffers included). */
    private static long directBytes() {
        for (java.lang.management.BufferPoolMXBean b : java.lang.management.ManagementFactory.getPlatformMXBeans(java.lang.management.BufferPoolMXBean.class)) {
            if (b.getName().equals("direct")) return b.getMemoryUsed();
        }
        throw new AssertionError("no direct buffer pool");
    }

    /** Bytes allocated so far by every live thread (the reader's connection threads among them). */
    private static long totalAllocated(com.sun.management.ThreadMXBean mx) {
        long sum = 0;
        for (long id : mx.getAllThreadIds()) {
            long a = mx.getThreadAllocatedBytes(id);
            if (a > 0) sum += a;
        }
        return sum;
    }
}
