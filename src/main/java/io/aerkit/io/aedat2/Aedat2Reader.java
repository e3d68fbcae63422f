package io.aerkit.io.aedat2;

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
import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;

/**
 * Reads jAER AEDAT 1.0 (big-endian int16 address + int32 timestamp) and 2.0 (int32 + int32)
 * recordings in the DVS128 and DAVIS layouts (see {@link JaerChip}, {@link Aedat2Options} and
 * docs/formats.md "AEDAT 1.0 and 2.0").
 *
 * <p>Timestamps: the 32-bit counter is unwrapped to 64 bits (a backward step of more than 2³¹ µs is
 * a wrap; in files aerkit wrote, whose records may step back across streams, a forward step of
 * more than 2³¹ µs is a step back across a wrap), then aerkit's header offset is added. Each stream keeps time order: a record earlier
 * than the last kept one of its stream is counted ({@code out_of_order}, ...) and dropped, as are
 * addresses outside the sensor ({@code outside_sensor}). Seeking uses an index of the fixed-size
 * chunks the first pass decoded (file offset and decoder state at each chunk start).
 */
public final class Aedat2Reader extends AbstractRecordingReader {
    private static final VarHandle INT_BE = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.BIG_ENDIAN);
    private static final VarHandle SHORT_BE = MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.BIG_ENDIAN);
    private static final int WINDOW = 1 << 21;
    private static final long HALF = 1L << 31;

    private final FileWindow win;
    private final Aedat2Header header;
    private final int recordBytes;
    private final JaerChip chip;
    private final SensorGeometry geometry;
    private final int rawW;
    private final int rawH;
    private final int xA, xS, yA, yS;
    private final boolean swap;
    private final int onValue;
    private final int chunkRecords;
    private final boolean aerkitCodes;
    /** Files aerkit wrote: a forward step of more than 2³¹ µs is a step back across a wrap. */
    private final boolean nearest;
    /** Created at the first APS sample: DVS-only files do not pay for the frame buffers. */
    private ApsFrameAssembler aps;
    private final ImuAssembler imu = new ImuAssembler();

    // decoder state (saved in the index at each chunk start)
    private long wraps;
    private long lastRaw = -1;
    private long lastEv = Long.MIN_VALUE;
    private long lastImu = Long.MIN_VALUE;
    private long lastFrame = Long.MIN_VALUE;
    private long lastTrig = Long.MIN_VALUE;

    /** State words: wraps, lastRaw, lastEv, lastImu, lastFrame, lastTrig. */
    private final ResumeIndex index = new ResumeIndex(6);
    /** Everything before this offset was decoded once: drops there are not counted again. */
    private long countedUpTo;
    private boolean endCounted;
    private long seekTarget = Long.MIN_VALUE;

    public Aedat2Reader(Path path, ReadOptions options) throws IOException { this(path, options, Aedat2Options.DEFAULT); }

    public Aedat2Reader(Path path, ReadOptions options, Aedat2Options opt) throws IOException {
        super(path, options);
        win = new FileWindow(path, WINDOW, ByteOrder.BIG_ENDIAN);
        try {
            header = Aedat2Header.parse(path, win);
            recordBytes = recordBytes(path, win, header);
            chip = chooseChip(path, header, opt, recordBytes);
        } catch (IOException | RuntimeException e) {
            win.close();
            throw e;
        }
        rawW = header.sensorWidth() > 0 ? header.sensorWidth() : chip.width;
        rawH = header.sensorHeight() > 0 ? header.sensorHeight() : chip.height;
        int maxW = chip.davis() ? 1024 : 128, maxH = chip.davis() ? 512 : 128;
        if (rawW > maxW || rawH > maxH) {
            win.close();
            throw new RecordingFormatException(path, 0, "corrupt header: sensor size " + rawW + "x" + rawH
                    + " exceeds what the " + chip + " layout's address bits hold (" + maxW + "x" + maxH + ")");
        }
        String cam = header.camera() != null && !header.camera().isEmpty() ? header.camera()
                : header.aeChip() != null ? header.aeChip().substring(header.aeChip().lastIndexOf('.') + 1) : chip.name();
        swap = opt.swapXY();
        geometry = swap ? new SensorGeometry(rawH, rawW, cam) : new SensorGeometry(rawW, rawH, cam);
        xA = opt.flipX() ? rawW - 1 : 0;
        xS = opt.flipX() ? -1 : 1;
        yA = opt.flipY() ? rawH - 1 : 0;
        yS = opt.flipY() ? -1 : 1;
        onValue = opt.onValue(chip);
        chunkRecords = (WINDOW / 2) / recordBytes;
        aerkitCodes = header.byAerkit();
        nearest = header.byAerkit();
        index.reset(header.bytes(), 0, -1, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE);
        countedUpTo = header.bytes();
    }

    /** The parsed header (length, version, AEChip). */
    public Aedat2Header header() { return header; }

    /** The layout the records are decoded with. */
    public JaerChip chip() { return chip; }

    @Override public String format() { return recordBytes == 6 ? "AEDAT1.0" : "AEDAT2.0"; }
    @Override public SensorGeometry geometry() { return geometry; }
    @Override public boolean canSeek() { return true; }

    /** 6 (AEDAT 1.0) or 8 (2.0): from the version line, else the data-format line, else the body. */
    static int recordBytes(Path path, FileWindow win, Aedat2Header h) throws IOException {
        if (h.version() != null) {
            if (h.version().equals("1.0")) return 6;
            if (h.version().equals("2.0")) return 8;
            throw new RecordingFormatException(path, 0, "not AEDAT 1.0 or 2.0: the version line says AER-DAT" + h.version());
        }
        if (h.addressBits() == 16) return 6;
        if (h.addressBits() == 32) return 8;
        return RecordSizeGuess.guess(win, h.bytes());
    }

    private static JaerChip chooseChip(Path path, Aedat2Header h, Aedat2Options opt, int rb) throws RecordingFormatException {
        JaerChip c;
        if (opt.chip() != null) {
            c = JaerChip.byName(opt.chip());
        } else if (h.aeChip() != null) {
            c = JaerChip.fromAeChip(h.aeChip());
            if (c == null) {
                throw new RecordingFormatException(path, 0, "unsupported AEChip '" + h.aeChip()
                        + "' (aerkit decodes DVS128/Tmpdiff128, DAVIS240 and DAVIS346; force one with the format option aedat2.chip=NAME)");
            }
        } else {
            c = JaerChip.DVS128;   // files without an AEChip line predate DAVIS: jAER opens them as DVS128
        }
        if (rb == 6 && c.davis()) {
            throw new RecordingFormatException(path, 0, "an AEDAT 1.0 file (16-bit addresses) cannot hold the " + c + " layout");
        }
        return c;
    }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        long start = win.position();
        long left = win.size() - start;
        if (left < recordBytes) {
            if (left == 0) {
                boolean count = !endCounted;
                endCounted = true;
                if (aps != null) aps.finish(dropped, count);
                imu.finish(dropped, count);
                return false;
            }
            throw RecordingFormatException.truncated(path, start, RecordingFormatException.endsInto(left, recordBytes, "record")
                    + " (big-endian int" + (recordBytes == 6 ? 16 : 32) + " address + int32 timestamp) after " + (start - header.bytes()) / recordBytes + " complete records");
        }
        boolean fresh = start == index.end();
        if (fresh) index.add(start, Math.max(Math.max(lastEv, lastImu), Math.max(lastFrame, lastTrig)),
                wraps, lastRaw, lastEv, lastImu, lastFrame, lastTrig);
        boolean count = start >= countedUpTo;
        int n = (int) Math.min(chunkRecords, left / recordBytes);
        if (!win.require(n * recordBytes)) throw new IOException(path + ": file shrank while reading");
        ByteBuffer b = win.buffer();
        int p = b.arrayOffset() + b.position();
        if (chip.davis()) decodeDavis(b.array(), p, n, chunk, count);
        else decodeDvs128(b.array(), p, n, chunk, count);
        b.position(b.position() + n * recordBytes);
        long end = win.position();
        if (fresh) index.setEnd(end);
        countedUpTo = Math.max(countedUpTo, end);
        if (seekTarget != Long.MIN_VALUE && !ResumeIndex.dropBefore(chunk, seekTarget)) seekTarget = Long.MIN_VALUE;
        return true;
    }

    private void decodeDvs128(byte[] a, int p, int n, Batch chunk, boolean count) {
        EventPacket ev = chunk.events();
        int k = ev.size();
        ev.ensureCapacity(k + n);
        long[] ts = ev.timestamps();
        short[] xs = swap ? ev.ys() : ev.xs();
        short[] ys = swap ? ev.xs() : ev.ys();
        byte[] ps = ev.polarities();
        final int rb = recordBytes;
        final boolean wide = rb == 8;
        final int special = wide ? 0x80008000 : 0x8000;
        final long offset = header.tsOffsetUs();
        final int w = rawW, h = rawH, xa = xA, xs1 = xS, ya = yA, ys1 = yS, onv = onValue ^ 1;
        // the loop keeps the decoder state in locals (C2 does not keep fields in registers across stores)
        long wr = wraps, last = lastRaw, lastT = lastEv;
        final boolean near = nearest;
        long outOfOrder = 0;
        long outside = 0;
        for (int r = 0; r < n; r++, p += rb) {
            int addr = wide ? (int) INT_BE.get(a, p) : ((short) SHORT_BE.get(a, p)) & 0xFFFF;
            long u = ((int) INT_BE.get(a, p + rb - 4)) & 0xFFFFFFFFL;
            if (u < last) {
                if (last - u > HALF) wr += 1L << 32;
            } else if (near && last >= 0 && u - last > HALF) {
                wr -= 1L << 32;
            }
            last = u;
            long t = wr + u + offset;
            if ((addr & special) != 0) {
                int low = addr & 0xFF;
                trigger(chunk, t, aerkitCodes && low >= 1 && low <= 10 ? low - 1 : TriggerPacket.EXTERNAL_SIGNAL_PULSE, count);
                continue;
            }
            int rx = (addr >>> 1) & 0x7F;
            int ry = (addr >>> 8) & 0x7F;
            if (t < lastT) { outOfOrder++; continue; }
            if (rx >= w || ry >= h) { outside++; continue; }
            lastT = t;
            ts[k] = t;
            xs[k] = (short) (xa + xs1 * rx);
            ys[k] = (short) (ya + ys1 * ry);
            ps[k] = (byte) ((addr & 1) ^ onv);
            k++;
        }
        wraps = wr;
        lastRaw = last;
        lastEv = lastT;
        ev.setSize(k);
        if (count) {
            dropped.add("out_of_order", outOfOrder);
            dropped.add("outside_sensor", outside);
        }
    }

    private void decodeDavis(byte[] a, int p, int n, Batch chunk, boolean count) {
        EventPacket ev = chunk.events();
        int k = ev.size();
        ev.ensureCapacity(k + n);
        long[] ts = ev.timestamps();
        short[] xs = swap ? ev.ys() : ev.xs();
        short[] ys = swap ? ev.xs() : ev.ys();
        byte[] ps = ev.polarities();
        final long offset = header.tsOffsetUs();
        final int w = rawW, h = rawH, xa = xA, xs1 = xS, ya = yA, ys1 = yS, onv = onValue ^ 1;
        long wr = wraps, last = lastRaw, lastT = lastEv;
        final boolean near = nearest;
        long outOfOrder = 0;
        long outside = 0;
        for (int r = 0; r < n; r++, p += 8) {
            int addr = (int) INT_BE.get(a, p);
            long u = ((int) INT_BE.get(a, p + 4)) & 0xFFFFFFFFL;
            if (u < last) {
                if (last - u > HALF) wr += 1L << 32;
            } else if (near && last >= 0 && u - last > HALF) {
                wr -= 1L << 32;
            }
            last = u;
            long t = wr + u + offset;
            int rx = (addr >>> 12) & 1023;
            int ry = (addr >>> 22) & 511;
            if (addr >= 0) {
                if ((addr & 0x400) != 0) { davisSpecial(chunk, addr, t, count); continue; }
                if (t < lastT) { outOfOrder++; continue; }
                if (rx >= w || ry >= h) { outside++; continue; }
                lastT = t;
                ts[k] = t;
                xs[k] = (short) (xa + xs1 * rx);
                ys[k] = (short) (ya + ys1 * ry);
                ps[k] = (byte) (((addr >>> 11) & 1) ^ onv);
                k++;
            } else if ((addr & 0xC00) == 0xC00) {
                if (imu.word(addr, t, chunk.imu(), lastImu, dropped, count)) lastImu = chunk.imu().t(chunk.imu().size() - 1);
            } else {
                apsSample(chunk, addr, rx, ry, t, count);
            }
        }
        wraps = wr;
        lastRaw = last;
        lastEv = lastT;
        ev.setSize(k);
        if (count) {
            dropped.add("out_of_order", outOfOrder);
            dropped.add("outside_sensor", outside);
        }
    }

    private void davisSpecial(Batch chunk, int addr, long t, boolean count) {
        int code = addr & 0x3FF;
        int type;
        if (code == 2) type = TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE;
        else if (code == 3) type = TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE;
        else if (code == 4) type = TriggerPacket.EXTERNAL_SIGNAL_PULSE;
        else if (aerkitCodes && code >= 0x10 && code <= 0x19) type = code - 0x10;   // aerkit's writer: any AEDAT4 type
        else {
            if (count) dropped.increment("special_unknown");
            return;
        }
        trigger(chunk, t, type, count);
    }

    private void trigger(Batch chunk, long t, int type, boolean count) {
        if (t < lastTrig) {
            if (count) dropped.increment("out_of_order_trigger");
            return;
        }
        lastTrig = t;
        chunk.triggers().add(t, type);
    }

    private void apsSample(Batch chunk, int addr, int rx, int ry, long t, boolean count) {
        int type = (addr >>> 10) & 3;
        if (type > 1) {
            if (count) dropped.increment("aps_unknown_readout");
            return;
        }
        if (rx >= rawW || ry >= rawH) {
            if (count) dropped.increment("aps_outside_sensor");
            return;
        }
        if (aps == null) aps = new ApsFrameAssembler(geometry.width(), geometry.height());
        int x = xA + xS * rx;
        int y = yA + yS * ry;
        Frame f = swap ? aps.sample(y, x, type == 1, addr & 0x3FF, t, dropped, count)
                : aps.sample(x, y, type == 1, addr & 0x3FF, t, dropped, count);
        if (f == null) return;
        if (f.timestampUs() < lastFrame) {
            if (count) dropped.increment("out_of_order_frame");
            return;
        }
        lastFrame = f.timestampUs();
        chunk.frames().add(f);
    }

    @Override
    public void seek(long timeUs) throws IOException {
        int e = index.entryBefore(timeUs);
        wraps = index.state(e, 0);
        lastRaw = index.state(e, 1);
        lastEv = index.state(e, 2);
        lastImu = index.state(e, 3);
        lastFrame = index.state(e, 4);
        lastTrig = index.state(e, 5);
        if (aps != null) aps.clear();
        imu.clear();
        win.seek(index.offset(e));
        discardPending();
        seekTarget = timeUs;
    }

    @Override
    public void close() throws IOException { win.close(); }
}
