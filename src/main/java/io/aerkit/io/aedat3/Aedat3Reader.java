package io.aerkit.io.aedat3;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.FileWindow;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.ResumeIndex;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;

/**
 * Reads cAER/libcaer AEDAT 3.1 files: the text header, then packets of a 28-byte little-endian
 * header (type, source, eventSize, tsOffset, tsOverflow, capacity, number, valid) and
 * capacity × eventSize bytes of events. POLARITY, SPECIAL, FRAME and IMU6 packets are decoded;
 * other types are skipped and their events counted as {@code packet_<TYPE>}. Time is
 * (tsOverflow &lt;&lt; 31) | ts32. After a TIMESTAMP_RESET special event the device clock restarts
 * at 0: later timestamps are shifted by the last timestamp before the reset so that time stays
 * monotonic (the reset itself is a trigger). Invalid events (valid mark 0) are counted as
 * {@code invalid}; the same time-order and sensor-bounds policy as AEDAT 2.0 applies.
 *
 * <p>Memory is bounded by the window and the frames actually present: sizes in packet headers are
 * checked against the event type and the file length before anything is allocated.
 */
public final class Aedat3Reader extends AbstractRecordingReader {
    static final String[] TYPES = {"SPECIAL", "POLARITY", "FRAME", "IMU6", "IMU9", "SAMPLE", "EAR", "CONFIG",
        "POINT1D", "POINT2D", "POINT3D", "POINT4D", "SPIKE", "MATRIX4x4"};
    private static final int WINDOW = 1 << 20;
    private static final int PACKET_HEADER = 28;

    private final FileWindow win;
    private final Aedat3Header header;
    private final SensorGeometry geometry;
    /** State words: resetBase, lastEv, lastImu, lastFrame, lastTrig, lastAny. */
    private final ResumeIndex index = new ResumeIndex(6);
    private long resetBase;
    private long lastEv = Long.MIN_VALUE, lastImu = Long.MIN_VALUE, lastFrame = Long.MIN_VALUE, lastTrig = Long.MIN_VALUE;
    private long lastAny = Long.MIN_VALUE;
    private long countedUpTo;
    private long seekTarget = Long.MIN_VALUE;

    public Aedat3Reader(Path path, ReadOptions options) throws IOException {
        super(path, options);
        win = new FileWindow(path, WINDOW, ByteOrder.LITTLE_ENDIAN);
        try {
            header = Aedat3Header.parse(path, win);
            geometry = Aedat3Geometry.of(path, win, header, options.formatOption("aedat3.size", null));
        } catch (IOException | RuntimeException e) {
            win.close();
            throw e;
        }
        win.seek(header.bytes());
        index.reset(header.bytes(), 0, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE);
        countedUpTo = header.bytes();
    }

    @Override public String format() { return "AEDAT3.1"; }
    @Override public SensorGeometry geometry() { return geometry; }
    @Override public boolean canSeek() { return true; }

    /** Offset of the first packet. */
    public long headerBytes() { return header.bytes(); }

    /** A validated packet header. */
    record PacketHeader(long offset, int type, int size, int tsOffset, int overflow, int capacity, int number) {
        long payloadBytes() { return (long) capacity * size; }
        String typeName() { return type >= 0 && type < TYPES.length ? TYPES[type] : "TYPE_" + type; }
    }

    /** Reads and checks the 28-byte header at the window position; null at the end of the file. */
    static PacketHeader readPacketHeader(Path path, FileWindow win) throws IOException {
        long at = win.position();
        if (!win.require(PACKET_HEADER)) {
            int left = win.buffer().remaining();
            if (left == 0) return null;
            throw RecordingFormatException.truncated(path, at, RecordingFormatException.endsInto(left, 28, "packet header"));
        }
        ByteBuffer b = win.buffer();
        int p = b.position();
        int type = b.getShort(p);
        int size = b.getInt(p + 4);
        int tsOff = b.getInt(p + 8);
        int overflow = b.getInt(p + 12);
        int capacity = b.getInt(p + 16);
        int number = b.getInt(p + 20);
        int valid = b.getInt(p + 24);
        b.position(p + PACKET_HEADER);
        String what = "packet of type " + type;
        if (size <= 0 || capacity < 0 || number < 0 || valid < 0 || number > capacity || valid > number || overflow < 0) {
            throw new RecordingFormatException(path, at, "impossible packet header (" + what + "): eventSize " + size + ", capacity "
                    + capacity + ", number " + number + ", valid " + valid + ", tsOverflow " + overflow);
        }
        int expected = switch (type) {
            case 0, 1 -> 8;
            case 3 -> 36;
            default -> 0;
        };
        if (expected != 0 && (size != expected || tsOff != 4)) {
            throw new RecordingFormatException(path, at, "impossible event size " + size + " (tsOffset " + tsOff + ") for a "
                    + TYPES[type] + " packet (" + expected + ", tsOffset 4 expected)");
        }
        if (type == 2 && (size < 38 || (size - 36) % 2 != 0 || tsOff != 8)) {
            throw new RecordingFormatException(path, at, "impossible event size " + size + " (tsOffset " + tsOff + ") for a FRAME packet (36 + 2·pixels, tsOffset 8 expected)");
        }
        if (tsOff < 0 || tsOff > size - 4) {
            throw new RecordingFormatException(path, at, "impossible packet header (" + what + "): eventTSOffset " + tsOff + " outside an event of " + size + " bytes");
        }
        return new PacketHeader(at, type, size, tsOff, overflow, capacity, number);
    }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        long start = win.position();
        boolean fresh = start == index.end();
        if (fresh) index.add(start, lastAny, resetBase, lastEv, lastImu, lastFrame, lastTrig, lastAny);
        boolean count = start >= countedUpTo;
        PacketHeader h = readPacketHeader(path, win);
        if (h == null) return false;
        long remaining = win.remainingInFile();
        long payload = h.payloadBytes();
        int complete = (int) Math.min(h.number(), remaining / h.size());
        RecordingFormatException truncated = null;
        if (payload > remaining) {
            truncated = RecordingFormatException.truncated(path, h.offset(), "truncated: the " + h.typeName() + " packet declares "
                    + h.capacity() + " × " + h.size() + " = " + payload + " bytes but only " + remaining + " remain; "
                    + complete + " of its " + h.number() + " events are complete");
        }
        long base = (long) h.overflow() << 31;
        switch (h.type()) {
            case 0 -> special(h, complete, base, chunk, count);
            case 1 -> polarity(h, complete, base, chunk, count);
            case 2 -> frames(h, complete, base, chunk, count);
            case 3 -> imu6(h, complete, base, chunk, count);
            default -> {
                if (count) dropped.add("packet_" + h.typeName(), h.number());
                win.skip((long) complete * h.size());
            }
        }
        if (truncated != null) {
            if (seekTarget != Long.MIN_VALUE) ResumeIndex.dropBefore(chunk, seekTarget);
            throw truncated;
        }
        win.skip((long) (h.capacity() - complete) * h.size());
        long end = win.position();
        if (fresh) index.setEnd(end);
        countedUpTo = Math.max(countedUpTo, end);
        if (seekTarget != Long.MIN_VALUE && !ResumeIndex.dropBefore(chunk, seekTarget)) seekTarget = Long.MIN_VALUE;
        return true;
    }

    /** 64-bit time of a 31-bit event timestamp, or MIN_VALUE when the timestamp is negative. */
    private long time(long base, int ts32) {
        if (ts32 < 0) return Long.MIN_VALUE;
        long t = (base | ts32) + resetBase;
        if (t > lastAny) lastAny = t;
        return t;
    }

    /** Makes {@code n} bytes (≤ the window) readable; returns the buffer positioned at them. */
    private ByteBuffer need(int n) throws IOException {
        if (!win.require(n)) throw new IOException(path + ": file shrank while reading");
        return win.buffer();
    }

    private int batchOf(int left, int size) { return Math.min(left, WINDOW / size); }

    private void polarity(PacketHeader h, int n, long base, Batch chunk, boolean count) throws IOException {
        EventPacket ev = chunk.events();
        long invalid = 0, order = 0, outside = 0, badTime = 0;
        final int w = geometry.width(), hh = geometry.height();
        final long b0 = base + resetBase;
        // state in locals for the loop (C2 keeps locals, not fields, in registers)
        long lastT = lastEv, maxT = lastAny;
        for (int done = 0; done < n; ) {
            int m = batchOf(n - done, 8);
            ByteBuffer b = need(m * 8);
            int p = b.position();
            int k = ev.size();
            ev.ensureCapacity(k + m);
            long[] ts = ev.timestamps();
            short[] xs = ev.xs(), ys = ev.ys();
            byte[] ps = ev.polarities();
            for (int i = 0; i < m; i++, p += 8) {
                int data = b.getInt(p);
                int t32 = b.getInt(p + 4);
                if ((data & 1) == 0) { invalid++; continue; }
                if (t32 < 0) { badTime++; continue; }
                long t = b0 + t32;
                if (t > maxT) maxT = t;
                if (t < lastT) { order++; continue; }
                int y = (data >>> 2) & 0x7FFF;
                int x = data >>> 17;
                if (x >= w || y >= hh) { outside++; continue; }
                lastT = t;
                ts[k] = t;
                xs[k] = (short) x;
                ys[k] = (short) y;
                ps[k] = (byte) ((data >>> 1) & 1);
                k++;
            }
            ev.setSize(k);
            b.position(p);
            done += m;
        }
        lastEv = lastT;
        lastAny = maxT;
        if (count) {
            dropped.add("invalid", invalid);
            dropped.add("out_of_order", order);
            dropped.add("outside_sensor", outside);
            dropped.add("negative_timestamp", badTime);
        }
    }

    /** libcaer special type → AEDAT4 trigger type; −1: no trigger. */
    private static int triggerType(int special) {
        return switch (special) {
            case 1 -> TriggerPacket.TIMESTAMP_RESET;
            case 2, 6, 9 -> TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE;
            case 3, 7, 10 -> TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE;
            case 4, 8, 11 -> TriggerPacket.EXTERNAL_SIGNAL_PULSE;
            case 12 -> TriggerPacket.EXTERNAL_GENERATOR_RISING_EDGE;
            case 13 -> TriggerPacket.EXTERNAL_GENERATOR_FALLING_EDGE;
            case 14 -> TriggerPacket.APS_FRAME_START;
            case 15 -> TriggerPacket.APS_FRAME_END;
            case 16 -> TriggerPacket.APS_EXPOSURE_START;
            case 17 -> TriggerPacket.APS_EXPOSURE_END;
            default -> -1;
        };
    }

    private void special(PacketHeader h, int n, long base, Batch chunk, boolean count) throws IOException {
        for (int done = 0; done < n; ) {
            int m = batchOf(n - done, 8);
            ByteBuffer b = need(m * 8);
            int p = b.position();
            for (int i = 0; i < m; i++, p += 8) {
                int data = b.getInt(p);
                if ((data & 1) == 0) { if (count) dropped.increment("invalid"); continue; }
                int type = (data >>> 1) & 0x7F;
                long t = time(base, b.getInt(p + 4));
                if (t == Long.MIN_VALUE) { if (count) dropped.increment("negative_timestamp"); continue; }
                if (type == 0) continue;   // TIMESTAMP_WRAP: the packets' tsOverflow already carries it
                int tt = triggerType(type);
                if (tt < 0) {
                    if (count) dropped.increment(type == 5 || type == 18 ? "special_ignored" : "special_unknown");
                    continue;
                }
                if (t < lastTrig) { if (count) dropped.increment("out_of_order_trigger"); continue; }
                lastTrig = t;
                chunk.triggers().add(t, tt);
                if (type == 1) {
                    // the device clock restarts at zero after this event: continue after it
                    resetBase = t;
                }
            }
            b.position(p);
            done += m;
        }
    }

    private void imu6(PacketHeader h, int n, long base, Batch chunk, boolean count) throws IOException {
        for (int done = 0; done < n; ) {
            int m = batchOf(n - done, 36);
            ByteBuffer b = need(m * 36);
            int p = b.position();
            for (int i = 0; i < m; i++, p += 36) {
                if ((b.getInt(p) & 1) == 0) { if (count) dropped.increment("invalid"); continue; }
                long t = time(base, b.getInt(p + 4));
                if (t == Long.MIN_VALUE) { if (count) dropped.increment("negative_timestamp"); continue; }
                if (t < lastImu) { if (count) dropped.increment("out_of_order_imu"); continue; }
                lastImu = t;
                chunk.imu().add(t, b.getFloat(p + 8), b.getFloat(p + 12), b.getFloat(p + 16),
                        b.getFloat(p + 20), b.getFloat(p + 24), b.getFloat(p + 28), b.getFloat(p + 32));
            }
            b.position(p);
            done += m;
        }
    }

    private void frames(PacketHeader h, int n, long base, Batch chunk, boolean count) throws IOException {
        int maxSamples = (h.size() - 36) / 2;
        for (int e = 0; e < n; e++) {
            long at = win.position();
            ByteBuffer b = need(36);
            int p = b.position();
            int info = b.getInt(p);
            int channels = (info >>> 1) & 7;
            int tsSoe = b.getInt(p + 12), tsEoe = b.getInt(p + 16);
            int lx = b.getInt(p + 20), ly = b.getInt(p + 24), px = b.getInt(p + 28), py = b.getInt(p + 32);
            b.position(p + 36);
            long samples = (long) lx * ly * channels;
            boolean valid = (info & 1) != 0;
            if (valid && (channels != 1 && channels != 3 && channels != 4 || lx < 0 || ly < 0 || px < 0 || py < 0 || samples > maxSamples)) {
                throw new RecordingFormatException(path, at, "impossible frame: " + lx + "x" + ly + "x" + channels + " at ("
                        + px + "," + py + ") in an event of " + maxSamples + " samples");
            }
            long es = time(base, tsSoe), ee = time(base, tsEoe);
            if (!valid || es == Long.MIN_VALUE || ee == Long.MIN_VALUE || ee < es) {
                if (count) dropped.increment(!valid ? "invalid" : "frame_bad_exposure");
                win.skip(h.size() - 36L);
                continue;
            }
            short[] pix = new short[(int) samples];
            for (int done = 0; done < pix.length; ) {
                int m = Math.min(pix.length - done, WINDOW / 2);
                ByteBuffer pb = need(m * 2);
                pb.asShortBuffer().get(pix, done, m);
                pb.position(pb.position() + m * 2);
                done += m;
            }
            win.skip((maxSamples - samples) * 2);
            Frame f = Frame.of16Bit(es, ee, lx, ly, channels, px, py, pix);
            if (f.timestampUs() < lastFrame) { if (count) dropped.increment("out_of_order_frame"); continue; }
            lastFrame = f.timestampUs();
            chunk.frames().add(f);
        }
    }

    @Override
    public void seek(long timeUs) throws IOException {
        int e = index.entryBefore(timeUs);
        resetBase = index.state(e, 0);
        lastEv = index.state(e, 1);
        lastImu = index.state(e, 2);
        lastFrame = index.state(e, 3);
        lastTrig = index.state(e, 4);
        lastAny = index.state(e, 5);
        win.seek(index.offset(e));
        discardPending();
        seekTarget = timeUs;
    }

    @Override
    public void close() throws IOException { win.close(); }
}
