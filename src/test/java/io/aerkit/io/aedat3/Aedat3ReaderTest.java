package io.aerkit.io.aedat3;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.*;

class Aedat3ReaderTest {
    @TempDir Path dir;

    static final long E1 = 1L << 31;

    /** Polarity over three overflow epochs with wraps, specials, frames, IMU6 and a skipped SAMPLE packet. */
    static Aedat3Builder sample() {
        Aedat3Builder b = new Aedat3Builder("DAVIS346B");
        b.polarity(0, 5, new int[][] {{0, 0, 1, 100, 1}, {345, 259, 0, 200, 1}, {10, 20, 1, 300, 0}, {400, 1, 1, 350, 1}});
        b.special(0, new int[][] {{2, 400}, {0, Integer.MAX_VALUE}});
        b.polarity(1, 2, new int[][] {{5, 6, 0, 50, 1}, {7, 8, 1, 60, 1}});
        b.special(1, new int[][] {{0, Integer.MAX_VALUE}, {14, 100}});
        short[] px0 = new short[346 * 260];
        short[] px1 = new short[346 * 260];
        for (int i = 0; i < px0.length; i++) { px0[i] = (short) (i * 3); px1[i] = (short) (65535 - i); }
        b.frames(2, 346, 260, 346, 260, new int[][] {{1000, 3000}, {5000, 5400}}, new short[][] {px0, px1});
        b.imu6(2, new int[] {1500, 1600}, new float[][] {{0.1f, -1f, 0.2f, 1f, 2f, -3f, 36.5f}, {0.2f, -0.9f, 0.3f, 4f, 5f, -6f, 36.6f}});
        b.packetHeader(5, 8, 4, 2, 3, 3, 3).text("xxxxxxxxyyyyyyyyzzzzzzzz");
        b.polarity(2, 1, new int[][] {{9, 9, 1, 7000, 1}});
        b.special(2, new int[][] {{3, 7100}, {5, 7200}});
        return b;
    }

    static Batch readAll(Aedat3Reader r) throws IOException {
        Batch acc = new Batch();
        Batch b = new Batch();
        while (r.read(b)) {
            acc.events().addAll(b.events());
            acc.frames().addAll(b.frames());
            acc.imu().addAll(b.imu());
            acc.triggers().addAll(b.triggers());
        }
        return acc;
    }

    @Test
    void decodesEveryPacketTypeWithOverflowShiftedBy31() throws IOException {
        Path f = sample().save(dir.resolve("s.aedat"));
        assertEquals("AEDAT3.1", Formats.detect(f).name());
        try (Aedat3Reader r = new Aedat3Reader(f, ReadOptions.byCount(2))) {
            assertEquals(346, r.geometry().width());
            assertEquals(260, r.geometry().height());
            assertEquals("DAVIS346B", r.geometry().camera());
            Batch a = readAll(r);
            EventPacket ev = a.events();
            EventPacket want = new EventPacket();
            want.add(100, 0, 0, true);
            want.add(200, 345, 259, false);
            want.add(E1 + 50, 5, 6, false);
            want.add(E1 + 60, 7, 8, true);
            want.add(2 * E1 + 7000, 9, 9, true);
            assertTrue(want.contentEquals(ev), ev.toString());
            TriggerPacket tr = a.triggers();
            assertEquals(3, tr.size());
            assertEquals(400, tr.t(0));
            assertEquals(TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE, tr.type(0));
            assertEquals(E1 + 100, tr.t(1));
            assertEquals(TriggerPacket.APS_FRAME_START, tr.type(1));
            assertEquals(2 * E1 + 7100, tr.t(2));
            assertEquals(TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE, tr.type(2));
            assertEquals(2, a.frames().size());
            Frame f0 = a.frames().get(0);
            assertEquals(2 * E1 + 1000, f0.exposureStartUs());
            assertEquals(2 * E1 + 3000, f0.exposureEndUs());
            assertEquals(2 * E1 + 2000, f0.timestampUs());
            assertEquals(16, f0.bitsPerSample());
            assertEquals(3 * 5, f0.sample(5, 0, 0));
            assertEquals(65535 - 346, a.frames().get(1).sample(0, 1, 0));
            assertEquals(2, a.imu().size());
            assertEquals(2 * E1 + 1600, a.imu().t(1));
            assertEquals(-0.9f, a.imu().ay(1));
            assertEquals(-6f, a.imu().gz(1));
            assertEquals(36.6f, a.imu().temperature(1));
            assertEquals(1, r.dropped().get("invalid"));
            assertEquals(1, r.dropped().get("outside_sensor"));
            assertEquals(3, r.dropped().get("packet_SAMPLE"));
            assertEquals(1, r.dropped().get("special_ignored"));
            assertEquals(6, r.dropped().total());
        }
    }

    @Test
    void timestampResetContinuesAfterTheLastTime() throws IOException {
        Aedat3Builder b = new Aedat3Builder("DVS128");
        b.polarity(1, 1, new int[][] {{1, 2, 1, 500, 1}});
        b.special(1, new int[][] {{1, 600}});
        b.polarity(0, 2, new int[][] {{3, 4, 0, 10, 1}, {5, 6, 1, 20, 1}});
        try (Aedat3Reader r = new Aedat3Reader(b.save(dir.resolve("r.aedat")), ReadOptions.DEFAULT)) {
            assertEquals(128, r.geometry().width());
            Batch a = readAll(r);
            assertEquals(3, a.events().size());
            assertEquals(E1 + 600 + 10, a.events().t(1));
            assertEquals(TriggerPacket.TIMESTAMP_RESET, a.triggers().type(0));
            assertEquals(0, r.dropped().total());
        }
    }

    @Test
    void truncatedPacketYieldsItsCompleteEventsThenTheError() throws IOException {
        byte[] all = sample().bytes();
        long headerEnd;
        Path full = Files.write(dir.resolve("full.aedat"), all);
        try (Aedat3Reader r = new Aedat3Reader(full, ReadOptions.DEFAULT)) { headerEnd = r.headerBytes(); }
        // cut the first polarity packet after 2 of its 5 slots and 3 more bytes
        int cut = (int) headerEnd + 28 + 2 * 8 + 3;
        Path f = Files.write(dir.resolve("cut.aedat"), Arrays.copyOf(all, cut));
        try (Aedat3Reader r = new Aedat3Reader(f, ReadOptions.DEFAULT)) {
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(2, b.events().size());
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(b));
            assertEquals(headerEnd, e.offset());
            assertTrue(e.getMessage().contains("declares 5 × 8 = 40 bytes but only 19 remain"), e.getMessage());
        }
    }

    @Test
    void impossibleSizesAndBadHeadersHaveTheirOwnMessages() throws IOException {
        Aedat3Builder b = new Aedat3Builder("DAVIS240C").packetHeader(1, 7, 4, 0, 1, 1, 1).text("1234567");
        assertMessage(b, "impossible event size 7");
        assertMessage(new Aedat3Builder("DAVIS240C").packetHeader(1, 8, 4, 0, 1, 2, 2), "impossible packet header");
        assertMessage(new Aedat3Builder("DAVIS240C").packetHeader(3, 36, 4, 0, Integer.MAX_VALUE, 5, 5), "declares 2147483647 × 36");
        assertMessage(new Aedat3Builder("DAVIS240C").packetHeader(2, 36 + 2 * 4, 8, 0, 1, 1, 1)
                .text("\u0003\0\0\0" + "\0".repeat(16) + "\u0009\0\0\0\u0009\0\0\0" + "\0".repeat(16)), "impossible frame: 9x9x1");
        Path magic = Files.writeString(dir.resolve("m.aedat"), "#!AER-DAT3.0\r\n");
        assertTrue(assertThrows(RecordingFormatException.class, () -> new Aedat3Reader(magic, ReadOptions.DEFAULT))
                .getMessage().contains("AEDAT 3.0 is not supported"));
        Path noEnd = Files.writeString(dir.resolve("n.aedat"), "#!AER-DAT3.1\r\n#Format: RAW\r\n");
        assertTrue(assertThrows(RecordingFormatException.class, () -> new Aedat3Reader(noEnd, ReadOptions.DEFAULT))
                .getMessage().contains("ends before the #!END-HEADER"));
    }

    private void assertMessage(Aedat3Builder b, String part) throws IOException {
        Path f = b.save(dir.resolve("bad.aedat"));
        try (Aedat3Reader r = new Aedat3Reader(f, ReadOptions.DEFAULT)) {
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(new Batch()));
            assertTrue(e.getMessage().contains(part), e.getMessage());
            assertTrue(e.getMessage().contains(f.toString()), e.getMessage());
        }
    }

    @Test
    void seekFindsTheFirstDataAtOrAfterTheTarget() throws IOException {
        try (Aedat3Reader r = new Aedat3Reader(sample().save(dir.resolve("k.aedat")), ReadOptions.DEFAULT)) {
            readAll(r);
            r.seek(E1 + 55);
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(E1 + 60, b.events().t(0));
            r.seek(0);
            assertTrue(r.read(b));
            assertEquals(100, b.events().t(0));
            assertEquals(6, r.dropped().total());
        }
    }
}
