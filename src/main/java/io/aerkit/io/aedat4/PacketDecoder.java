package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.List;

import static io.aerkit.io.aedat4.Aedat4Schema.*;

/**
 * Turns decompressed EVTS, FRME, IMUS and TRIG packets into aerkit's packets, applying the
 * reader's policies: events outside the sensor are dropped ("outside_sensor"); an element older
 * than the previous one of its stream is dropped ("out_of_order", "imu_out_of_order", ...) so
 * every stream stays sorted; after a seek, elements before the target are skipped (not counted).
 * It also keeps, per stream, the smallest time of the elements it did not skip since the last
 * {@link #restart}: a run of packets decoded from a fresh state decodes exactly as it would have
 * after earlier packets when that smallest time is not older than their last kept element
 * ({@link #follows}), which lets the reader's lanes decode runs of packets in parallel.
 * Not thread-safe.
 */
final class PacketDecoder {
    private static final VarHandle LONG_LE = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle INT_LE = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    /** Events copied at a time out of a direct buffer to be decoded (16 KiB). */
    private static final int DIRECT_CHUNK_EVENTS = 1024;
    private final byte[] chunk = new byte[DIRECT_CHUNK_EVENTS * EVENT_BYTES];
    private final FbTable table = new FbTable();
    private final FbTable frameTable = new FbTable();
    private final int width;
    private final int height;
    private final DropCounts drops;
    private long lastEventT;
    private long lastImuT;
    private long lastTriggerT;
    private long lastFrameT;
    private long minEventT;
    private long minImuT;
    private long minTriggerT;
    private long minFrameT;
    private long skipBeforeUs;

    PacketDecoder(int width, int height, DropCounts drops) {
        this.width = width;
        this.height = height;
        this.drops = drops;
        restart(Long.MIN_VALUE);
    }

    /** Forgets the ordering state and skips elements before {@code fromUs} (after a seek). */
    void restart(long fromUs) {
        skipBeforeUs = fromUs;
        lastEventT = lastImuT = lastTriggerT = lastFrameT = Long.MIN_VALUE;
        minEventT = minImuT = minTriggerT = minFrameT = Long.MAX_VALUE;
    }

    /**
     * Whether what {@code run}, a fresh-state decoder ({@link #restart} with this decoder's skip
     * time), decoded is exactly what this decoder would have decoded from the same packets: true
     * when no element it kept or dropped is older than the last element this one kept, stream by
     * stream. (Then every comparison with this decoder's last times comes out as the fresh state's.)
     */
    boolean follows(PacketDecoder run) {
        return run.skipBeforeUs == skipBeforeUs && run.minEventT >= lastEventT && run.minImuT >= lastImuT
                && run.minTriggerT >= lastTriggerT && run.minFrameT >= lastFrameT;
    }

    /** Takes over the ordering state after {@code run}, which {@link #follows} this one. */
    void continueAfter(PacketDecoder run) {
        lastEventT = Math.max(lastEventT, run.lastEventT);
        lastImuT = Math.max(lastImuT, run.lastImuT);
        lastTriggerT = Math.max(lastTriggerT, run.lastTriggerT);
        lastFrameT = Math.max(lastFrameT, run.lastFrameT);
    }

    /**
     * Decodes one complete packet body, {@code raw[0, size)}, of {@code kind} (0 events, 1 frame,
     * 2 IMU, 3 triggers) into {@code into}: decompressed with {@code codec} into {@code unpacked}
     * first unless the stream is uncompressed. Files and DV network streams both come here: their
     * framing differs, their packets do not. Errors: the codec's, the FlatBuffer's, and
     * IndexOutOfBounds/IllegalArgument exceptions for an offset outside the packet.
     */
    void packet(int kind, Codec codec, GrowableBytes raw, int size, GrowableBytes unpacked, Batch into) throws Codec.DecodeException, FbException {
        if (codec.compression == Compression.NONE) {
            elements(kind, raw.buffer(), size, into);
        } else {
            int len = codec.decompress(raw.array(), 0, size, unpacked);
            elements(kind, unpacked.buffer(), len, into);
        }
    }

    /**
     * As {@link #packet(int, Codec, GrowableBytes, int, GrowableBytes, Batch)} for a body that is
     * already in a buffer, {@code body[0, size)} (little-endian; heap or direct, as a socket reads
     * it): an uncompressed body is decoded where it is, a compressed one is copied into
     * {@code raw} first for the codec. The limit of {@code body} is set to {@code size}.
     */
    void packet(int kind, Codec codec, ByteBuffer body, int size, GrowableBytes raw, GrowableBytes unpacked, Batch into) throws Codec.DecodeException, FbException {
        if (codec.compression == Compression.NONE) {
            elements(kind, body, size, into);
        } else {
            raw.ensure(size);
            body.get(0, raw.array(), 0, size);
            packet(kind, codec, raw, size, unpacked, into);
        }
    }

    /** Decodes the decompressed packet {@code bb[0, len)} of {@code kind}. */
    private void elements(int kind, ByteBuffer bb, int len, Batch into) throws FbException {
        // reads past the packet fail: the view ends where the packet does
        bb.limit(len);
        switch (kind) {
            case 0 -> events(bb, 0, len, into.events());
            case 1 -> frame(bb, 0, len, into.frames());
            case 2 -> imu(bb, 0, len, into.imu());
            default -> triggers(bb, 0, len, into.triggers());
        }
    }

    /** Appends the events of an EVTS FlatBuffer at {@code [start, start+len)} of {@code bb}. */
    void events(ByteBuffer bb, int start, int len, EventPacket out) throws FbException {
        int end = start + len;
        table.at(sizePrefixedRoot(bb, start, len, "EVTS"), bb);
        int n = table.vectorLength(ELEMENTS);
        if (n == 0) return;
        int p = table.vectorStart(ELEMENTS);
        checkVector(p, n, EVENT_BYTES, end, "event");
        decode(bb, p, n, out);
    }

    /** Appends the {@code n} events of the vector at {@code p} of {@code bb}. */
    private void decode(ByteBuffer bb, int p, int n, EventPacket out) {
        int k = out.size();
        out.ensureCapacity(k + n);
        long[] ts = out.timestamps();
        short[] xs = out.xs();
        short[] ys = out.ys();
        byte[] ps = out.polarities();
        long last = Math.max(lastEventT, skipBeforeUs);
        boolean valid = bb.hasArray() ? decodeValid(bb.array(), bb.arrayOffset() + p, n, ts, xs, ys, ps, k, last)
                : decodeValid(bb, p, n, ts, xs, ys, ps, k, last);
        if (!valid) {
            k = decodeFiltered(bb, p, n, ts, xs, ys, ps, k, last);
        } else {
            // sorted and none before the skip time: the first is the packet's smallest
            if (ts[k] < minEventT) minEventT = ts[k];
            k += n;
        }
        out.setSize(k);
        if (k > 0) lastEventT = ts[k - 1];
    }

    /**
     * Appends the complete events of an EVTS FlatBuffer of {@code declared} bytes of which only the
     * first {@code len} are in the file (it was cut): those of its elements that lie wholly inside
     * them, when its header, table and the start of its vector do. Anything else of it that is
     * unreadable means no events; the reader reports the truncation either way.
     */
    void eventsOfCutPacket(ByteBuffer bb, int len, int declared, EventPacket out) {
        try {
            if (len < 12) return;
            int size = bb.getInt(0);
            if (size < 8 || size > declared - 4) return;
            table.at(root(bb, 4, size, "EVTS"), bb);
            int n = table.vectorLength(ELEMENTS);
            int p = table.vectorStart(ELEMENTS);
            if (n <= 0 || p < 0 || p > len) return;
            int whole = Math.min(n, (len - p) / EVENT_BYTES);
            if (whole > 0) decode(bb, p, whole, out);
        } catch (FbException | IndexOutOfBoundsException | IllegalArgumentException e) {
            // the part of the packet in the file does not reach its events
        }
    }

    /**
     * The common case, a packet of valid, sorted events: decode every event with no branch, one
     * field group per loop (simple strided loops run fastest), then check the decoded arrays in
     * aggregate; false when some event needs the filtered path.
     */
    private boolean decodeValid(byte[] b, int p, int n, long[] ts, short[] xs, short[] ys, byte[] ps, int k, long last) {
        boolean sorted = true;
        long prev = last;
        for (int i = 0; i < n; i++) {
            long t = (long) LONG_LE.get(b, p + i * EVENT_BYTES);
            ts[k + i] = t;
            sorted &= t >= prev;
            prev = t;
        }
        int wm = width - 1;
        int hm = height - 1;
        int bad = 0;
        for (int i = 0; i < n; i++) {
            int q = p + i * EVENT_BYTES;
            // x and y are adjacent little-endian int16s: one 32-bit load gives both
            int xy = (int) INT_LE.get(b, q + 8);
            int x = (short) xy;
            int y = xy >> 16;
            xs[k + i] = (short) x;
            ys[k + i] = (short) y;
            int pol = b[q + 12];
            ps[k + i] = (byte) ((pol | -pol) >>> 31);
            bad |= x | (wm - x) | y | (hm - y); // negative when any coordinate is outside the sensor
        }
        return bad >= 0 && sorted;
    }

    /**
     * {@link #decodeValid(byte[], int, int, long[], short[], short[], byte[], int, long)} for a
     * direct buffer (a packet decoded where the socket read it): the events are copied
     * {@value #DIRECT_CHUNK_EVENTS} at a time into a small heap array that stays in the L1 cache,
     * and decoded from it by the same loops. Measured on VM-B, one JVM per variant: 5.6–5.7 ms per
     * M events from a heap array, 6.7–7.3 with the loads through a ByteBuffer VarHandle on the
     * direct buffer (each checks the buffer's bounds and scope). DirectDecodeTest ties the paths.
     */
    private boolean decodeValid(ByteBuffer b, int p, int n, long[] ts, short[] xs, short[] ys, byte[] ps, int k, long last) {
        byte[] c = chunk;
        boolean valid = true;
        long prev = last;
        for (int i = 0; i < n; i += DIRECT_CHUNK_EVENTS) {
            int m = Math.min(DIRECT_CHUNK_EVENTS, n - i);
            b.get(p + i * EVENT_BYTES, c, 0, m * EVENT_BYTES);
            valid &= decodeValid(c, 0, m, ts, xs, ys, ps, k + i, prev);
            prev = ts[k + i + m - 1];
        }
        return valid;
    }

    /** The general case: drops events outside the sensor or older than the last kept one. */
    private int decodeFiltered(ByteBuffer bb, int p, int n, long[] ts, short[] xs, short[] ys, byte[] ps, int k, long last) {
        int w = width;
        int h = height;
        int outside = 0;
        int late = 0;
        long min = minEventT;
        for (int i = 0; i < n; i++, p += EVENT_BYTES) {
            long t = bb.getLong(p);
            if (t >= skipBeforeUs && t < min) min = t;
            int x = bb.getShort(p + 8);
            int y = bb.getShort(p + 10);
            // one unsigned compare per axis also rejects negative coordinates
            if (Integer.compareUnsigned(x, w) >= 0 || Integer.compareUnsigned(y, h) >= 0 || t < last) {
                if (t < skipBeforeUs) continue;
                if (t < last) late++; else outside++;
                continue;
            }
            ts[k] = t;
            xs[k] = (short) x;
            ys[k] = (short) y;
            ps[k] = bb.get(p + 12) != 0 ? (byte) 1 : (byte) 0;
            last = t;
            k++;
        }
        minEventT = min;
        drops.add("outside_sensor", outside);
        drops.add("out_of_order", late);
        return k;
    }

    /** Appends the IMU samples of an IMUS FlatBuffer (a vector of IMU tables). */
    void imu(ByteBuffer bb, int start, int len, ImuPacket out) throws FbException {
        int end = start + len;
        table.at(sizePrefixedRoot(bb, start, len, "IMUS"), bb);
        int n = table.vectorLength(ELEMENTS);
        if (n == 0) return;
        int v = table.vectorStart(ELEMENTS);
        checkVector(v, n, 4, end, "IMU");
        FbTable e = frameTable;
        for (int i = 0; i < n; i++) {
            e.at(table.tableInVector(v, i), bb);
            long t = e.getLong(IMU_T, 0);
            if (t < skipBeforeUs) continue;
            if (t < minImuT) minImuT = t;
            if (t < lastImuT) {
                drops.increment("imu_out_of_order");
                continue;
            }
            lastImuT = t;
            out.add(t, e.getFloat(IMU_AX, 0), e.getFloat(IMU_AX + 1, 0), e.getFloat(IMU_AX + 2, 0),
                    e.getFloat(IMU_GX, 0), e.getFloat(IMU_GX + 1, 0), e.getFloat(IMU_GX + 2, 0), e.getFloat(IMU_TEMP, 0),
                    e.getFloat(IMU_MX, 0), e.getFloat(IMU_MX + 1, 0), e.getFloat(IMU_MX + 2, 0));
        }
    }

    /** Appends the triggers of a TRIG FlatBuffer (a vector of Trigger tables). */
    void triggers(ByteBuffer bb, int start, int len, TriggerPacket out) throws FbException {
        int end = start + len;
        table.at(sizePrefixedRoot(bb, start, len, "TRIG"), bb);
        int n = table.vectorLength(ELEMENTS);
        if (n == 0) return;
        int v = table.vectorStart(ELEMENTS);
        checkVector(v, n, 4, end, "trigger");
        FbTable e = frameTable;
        for (int i = 0; i < n; i++) {
            e.at(table.tableInVector(v, i), bb);
            long t = e.getLong(TRIG_T, 0);
            if (t < skipBeforeUs) continue;
            if (t < minTriggerT) minTriggerT = t;
            if (t < lastTriggerT) {
                drops.increment("trigger_out_of_order");
                continue;
            }
            lastTriggerT = t;
            out.add(t, e.getByte(TRIG_TYPE, (byte) 0));
        }
    }

    /** Appends the frame of a FRME FlatBuffer (one frame per packet). */
    void frame(ByteBuffer bb, int start, int len, List<Frame> out) throws FbException {
        int end = start + len;
        FbTable f = frameTable.at(sizePrefixedRoot(bb, start, len, "FRME"), bb);
        long t = f.getLong(FR_T, 0);
        if (t < skipBeforeUs) return;
        if (t < minFrameT) minFrameT = t;
        if (t < lastFrameT) {
            drops.increment("frame_out_of_order");
            return;
        }
        int format = f.getByte(FR_FORMAT, (byte) 0);
        int depth = format & 7;
        int channels = (format >> 3) + 1;
        int w = f.getShort(FR_SIZE_X, (short) 0);
        int h = f.getShort(FR_SIZE_Y, (short) 0);
        if ((depth != 0 && depth != 2) || (channels != 1 && channels != 3 && channels != 4)) {
            drops.increment("frame_unsupported_format");
            return;
        }
        if (w < 0 || h < 0) throw new FbException(f.position() - start, "frame size " + w + "x" + h + " is negative");
        int bytesPerSample = depth == 0 ? 1 : 2;
        long expect = (long) w * h * channels * bytesPerSample;
        int n = f.vectorLength(FR_PIXELS);
        int p = n == 0 ? 0 : f.vectorStart(FR_PIXELS);
        if (n != expect) throw new FbException(f.position() - start, "frame " + w + "x" + h + "x" + channels + " needs " + expect + " pixel bytes, the packet has " + Integer.toUnsignedString(n));
        checkVector(p, n, 1, end, "pixel");
        long es = f.getLong(FR_T_START_EXP, t);
        long ee = f.getLong(FR_T_END_EXP, t);
        int px = f.getShort(FR_POS_X, (short) 0);
        int py = f.getShort(FR_POS_Y, (short) 0);
        Frame fr;
        if (depth == 0) {
            byte[] pix = new byte[n];
            bb.get(p, pix);
            fr = Frame.of8Bit(t, es, ee, w, h, channels, px, py, pix);
        } else {
            short[] pix = new short[n / 2];
            for (int i = 0; i < pix.length; i++) pix[i] = bb.getShort(p + 2 * i);
            fr = Frame.of16Bit(t, es, ee, w, h, channels, px, py, pix);
        }
        lastFrameT = t;
        out.add(fr);
    }
}
