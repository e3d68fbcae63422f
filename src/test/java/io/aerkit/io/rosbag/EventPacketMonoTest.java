package io.aerkit.io.rosbag;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.io.ReadOptions;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * event_camera_msgs/EventPacket with the {@code mono} encoding (libcaer_driver's): messages built
 * here in ROS 1 serialisation from known events, with the word layout of the encoding (t after
 * time_base in ns in bits 0–31, x 32–47, y 48–62, polarity 63), decode to exactly those events.
 */
class EventPacketMonoTest {
    private static final int W = 346, H = 260;

    /** One event word: dt ns, x, y, polarity. */
    private static long word(long dtNs, int x, int y, int p) {
        return ((long) p << 63) | ((long) y << 48) | ((long) x << 32) | dtNs;
    }

    private static byte[] message(long timeBaseNs, boolean bigEndian, long[] words, int extraBytes) {
        ByteBuffer ev = ByteBuffer.allocate(words.length * 8 + extraBytes).order(bigEndian ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN);
        for (long w : words) ev.putLong(w);
        byte[] enc = "mono".getBytes(StandardCharsets.US_ASCII);
        byte[] frame = "cam".getBytes(StandardCharsets.US_ASCII);
        ByteBuffer b = ByteBuffer.allocate(64 + ev.capacity()).order(ByteOrder.LITTLE_ENDIAN);
        b.putInt(7).putInt(1).putInt(0).putInt(frame.length).put(frame);   // header: seq, stamp, frame_id
        b.putInt(H).putInt(W);
        b.putLong(3).putLong(timeBaseNs);
        b.putInt(enc.length).put(enc);
        b.put((byte) (bigEndian ? 1 : 0));
        b.putInt(ev.capacity()).put(ev.array());
        byte[] out = new byte[b.position()];
        System.arraycopy(b.array(), 0, out, 0, out.length);
        return out;
    }

    private static Batch decode(DropCounts dropped, byte[]... messages) throws Exception {
        RosTopics topics = new RosTopics(ReadOptions.DEFAULT, dropped, "test");
        Batch out = new Batch();
        for (byte[] m : messages) topics.message("/events", RosTopics.EVENT_PACKET, ByteBuffer.wrap(m), 0, m.length, false, out);
        return out;
    }

    @Test
    void monoWordsDecodeToTheirEventsInEitherByteOrder() throws Exception {
        long base = 5_000_000_000L;            // 5 s in ns
        long[] words = {word(0, 0, 0, 1), word(1_999, 345, 259, 0), word(2_000, 100, 200, 1), word(4_000_000_123L, 17, 3, 0)};
        for (boolean be : new boolean[] {false, true}) {
            DropCounts dropped = new DropCounts();
            EventPacket ev = decode(dropped, message(base, be, words, 0)).events();
            assertEquals(4, ev.size(), "byte order big=" + be);
            assertArrayEquals(new long[] {5_000_000, 5_000_001, 5_000_002, 9_000_000}, java.util.Arrays.copyOf(ev.timestamps(), 4));
            assertArrayEquals(new short[] {0, 345, 100, 17}, java.util.Arrays.copyOf(ev.xs(), 4));
            assertArrayEquals(new short[] {0, 259, 200, 3}, java.util.Arrays.copyOf(ev.ys(), 4));
            assertArrayEquals(new byte[] {1, 0, 1, 0}, java.util.Arrays.copyOf(ev.polarities(), 4));
            assertEquals(0, dropped.total());
        }
    }

    @Test
    void outsideTheSensorAPartialWordAndAStepBackAreCounted() throws Exception {
        DropCounts dropped = new DropCounts();
        long base = 1_000_000L;
        byte[] first = message(base, false, new long[] {word(10_000, 5, 5, 1), word(11_000, W, 0, 1), word(12_000, 0, H, 0)}, 3);
        byte[] second = message(base, false, new long[] {word(3_000, 6, 6, 0)}, 0);   // before the first message's event
        EventPacket ev = decode(dropped, first, second).events();
        assertEquals(2, ev.size());
        assertEquals(1_010, ev.t(0));
        assertEquals(1_010, ev.t(1), "a step back keeps the last time");
        assertEquals(2, dropped.get("outside_sensor"));
        assertEquals(1, dropped.get("mono_partial_word"));
    }
}
