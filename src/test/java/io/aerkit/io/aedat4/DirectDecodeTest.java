package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The live client decodes packets where the socket read them, in a direct buffer; the file reader
 * decodes from a heap array. Both go through the same packet decoder: these tie the two paths
 * (the branch-free valid path and the filtered path that drops and counts) to the same events and
 * the same drop counts, and to the events encoded.
 */
class DirectDecodeTest {
    private static final SensorGeometry G = new SensorGeometry(346, 260, "t");

    /** What a decoder made of a run of packets: the events and the drop counts. */
    private record Decoded(EventPacket events, DropCounts drops) { }

    private static Aedat4Stream.Header header(Compression c) throws Exception {
        byte[] h = Aedat4Stream.serverHeader("EVTS", "events", G, c);
        return Aedat4Stream.Header.parse(Arrays.copyOfRange(h, 4, h.length), h.length - 4);
    }

    private static List<byte[]> encode(EventPacket ev, Compression c) {
        List<byte[]> pieces = new ArrayList<>();
        try (Aedat4Stream.Encoder enc = new Aedat4Stream.Encoder(c)) {
            enc.events(ev, pieces::add);
        }
        return pieces;
    }

    /** Decodes every packet (framed, as a server sends them) from a heap copy, or from a direct buffer. */
    private static Decoded decode(List<byte[]> packets, Compression c, boolean direct) throws Exception {
        DropCounts drops = new DropCounts();
        Batch b = new Batch();
        try (Aedat4Stream.Decoder dec = new Aedat4Stream.Decoder(header(c), drops)) {
            for (byte[] p : packets) {
                int size = ByteBuffer.wrap(p).order(ByteOrder.LITTLE_ENDIAN).getInt(4);
                if (direct) {
                    // a body in the middle of a larger direct buffer, as in the client's read buffer
                    ByteBuffer in = ByteBuffer.allocateDirect(size + 64);
                    in.put(32, p, 8, size);
                    dec.decode(0, in.slice(32, size).order(ByteOrder.LITTLE_ENDIAN), size, b);
                } else {
                    dec.decode(0, ByteBuffer.wrap(Arrays.copyOfRange(p, 8, 8 + size)).order(ByteOrder.LITTLE_ENDIAN), size, b);
                }
            }
        }
        return new Decoded(b.events(), drops);
    }

    private static EventPacket valid(int n, long t0) {
        EventPacket ev = new EventPacket(n);
        for (int i = 0; i < n; i++) ev.add(t0 + i * 3L, (i * 7) % 346, (i * 11) % 260, i % 3 == 0);
        return ev;
    }

    @Test
    void validPacketsDecodeToTheEventsSentOnBothPaths() throws Exception {
        for (Compression c : new Compression[]{Compression.NONE, Compression.LZ4}) {
            EventPacket ev = valid(70_000, 5_000); // three packets of at most 32,768
            List<byte[]> ps = encode(ev, c);
            assertEquals(3, ps.size());
            Decoded heap = decode(ps, c, false);
            Decoded direct = decode(ps, c, true);
            assertTrue(ev.contentEquals(heap.events()), c + ": heap path");
            assertTrue(ev.contentEquals(direct.events()), c + ": direct path");
            assertEquals(0, heap.drops().total());
            assertEquals(0, direct.drops().total());
        }
    }

    @Test
    void eventsOutsideTheSensorOrOutOfOrderAreDroppedAndCountedAlikeOnBothPaths() throws Exception {
        // packet 1: valid; packet 2: 3 outside the sensor (x 346, y 260, x -1) and 2 older than
        // the event before them; packet 3 starts before packet 2 ended (counted across packets)
        EventPacket p1 = valid(1000, 10_000);
        EventPacket p2 = new EventPacket(1000);
        EventPacket expected = p1.copy();
        long t = 20_000;
        for (int i = 0; i < 1000; i++, t += 5) {
            int x = (i * 13) % 346;
            int y = (i * 17) % 260;
            if (i == 100) x = 346;
            if (i == 200) y = 260;
            if (i == 300) x = -1;
            long ti = (i == 400 || i == 401) ? t - 1_000 : t;
            p2.add(ti, x, y, i % 2 == 0);
            if (i != 100 && i != 200 && i != 300 && i != 400 && i != 401) expected.add(ti, x, y, i % 2 == 0);
        }
        EventPacket p3 = new EventPacket(10);
        for (int i = 0; i < 10; i++) {
            long ti = t - 30 + i * 10L; // the first three are older than p2's last
            p3.add(ti, i, i, true);
            if (ti >= t - 5) expected.add(ti, i, i, true);
        }
        List<byte[]> ps = new ArrayList<>();
        for (EventPacket p : List.of(p1, p2, p3)) ps.addAll(encode(p, Compression.NONE));
        Decoded heap = decode(ps, Compression.NONE, false);
        Decoded direct = decode(ps, Compression.NONE, true);
        assertTrue(expected.contentEquals(heap.events()), "heap path: " + heap.events().size() + " of " + expected.size());
        assertTrue(expected.contentEquals(direct.events()), "direct path: " + direct.events().size() + " of " + expected.size());
        assertEquals(3, heap.drops().get("outside_sensor"));
        assertEquals(5, heap.drops().get("out_of_order"));
        assertEquals(heap.drops().asMap(), direct.drops().asMap());
    }

    @Test
    void anEventOlderThanTheOneBeforeItAtAChunkBoundaryIsCaught() throws Exception {
        // the direct path decodes 1,024 events at a time: the order check must span the chunks
        for (int at : new int[]{1023, 1024, 2048}) {
            EventPacket ev = new EventPacket(3000);
            EventPacket expected = new EventPacket(3000);
            for (int i = 0; i < 3000; i++) {
                long t = 1_000 + 10L * i - (i == at ? 15 : 0);
                ev.add(t, i % 346, i % 260, true);
                if (i != at) expected.add(t, i % 346, i % 260, true);
            }
            List<byte[]> ps = encode(ev, Compression.NONE);
            Decoded heap = decode(ps, Compression.NONE, false);
            Decoded direct = decode(ps, Compression.NONE, true);
            assertTrue(expected.contentEquals(heap.events()), "heap path, event " + at);
            assertTrue(expected.contentEquals(direct.events()), "direct path, event " + at);
            assertEquals(1, direct.drops().get("out_of_order"), "event " + at);
            assertEquals(heap.drops().asMap(), direct.drops().asMap());
        }
    }

    @Test
    void aVectorReachingPastTheBodyIsAFormatProblemOnBothPaths() throws Exception {
        byte[] p = encode(valid(1000, 0), Compression.NONE).get(0);
        int size = ByteBuffer.wrap(p).order(ByteOrder.LITTLE_ENDIAN).getInt(4);
        // the body cut short by 100 bytes, its framing saying so: the event vector now ends past it
        byte[] cut = Arrays.copyOf(p, p.length - 100);
        ByteBuffer.wrap(cut).order(ByteOrder.LITTLE_ENDIAN).putInt(4, size - 100);
        Aedat4Stream.FormatProblem heap = assertThrows(Aedat4Stream.FormatProblem.class, () -> decode(List.of(cut), Compression.NONE, false));
        Aedat4Stream.FormatProblem direct = assertThrows(Aedat4Stream.FormatProblem.class, () -> decode(List.of(cut), Compression.NONE, true));
        assertEquals(heap.getMessage(), direct.getMessage());
        assertTrue(heap.getMessage().startsWith("corrupt packet FlatBuffer"), heap.getMessage());
    }
}
