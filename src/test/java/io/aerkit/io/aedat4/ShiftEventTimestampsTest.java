package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

/** Encoder.shiftEventTimestamps: an encoded EVTS packet decodes to the same events, every timestamp moved by the shift. */
class ShiftEventTimestampsTest {
    @Test
    void shiftsEveryTimestampAndNothingElse() throws Exception {
        SensorGeometry g = new SensorGeometry(346, 260, "t");
        EventPacket ev = new EventPacket(1000);
        for (int i = 0; i < 1000; i++) ev.add(5_000 + i * 3L, (i * 7) % 346, (i * 11) % 260, i % 3 == 0);
        List<byte[]> pieces = new ArrayList<>();
        try (Aedat4Stream.Encoder enc = new Aedat4Stream.Encoder(Compression.NONE)) {
            enc.events(ev, pieces::add);
        }
        assertEquals(1, pieces.size());
        byte[] p = pieces.get(0);
        assertEquals(1000, Aedat4Stream.Encoder.shiftEventTimestamps(p, 1_000_000));
        byte[] h = Aedat4Stream.serverHeader("EVTS", "events", g, Compression.NONE);
        Aedat4Stream.Header header = Aedat4Stream.Header.parse(java.util.Arrays.copyOfRange(h, 4, h.length), h.length - 4);
        DropCounts drops = new DropCounts();
        Batch b = new Batch();
        try (Aedat4Stream.Decoder dec = new Aedat4Stream.Decoder(header, drops)) {
            int size = ByteBuffer.wrap(p).order(ByteOrder.LITTLE_ENDIAN).getInt(4);
            dec.decode(0, ByteBuffer.wrap(p, 8, size).slice().order(ByteOrder.LITTLE_ENDIAN), size, b);
        }
        EventPacket out = b.events();
        assertEquals(1000, out.size());
        for (int i = 0; i < 1000; i++) {
            assertEquals(ev.t(i) + 1_000_000, out.t(i));
            assertEquals(ev.x(i), out.x(i));
            assertEquals(ev.y(i), out.y(i));
            assertEquals(ev.on(i), out.on(i));
        }
        assertThrows(IllegalArgumentException.class, () -> Aedat4Stream.Encoder.shiftEventTimestamps(new byte[8], 1));
    }
}
