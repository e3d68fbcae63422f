package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;

/**
 * Writes AEDAT 2.0 in the DVS128 layout (128×128 sensors) or the DAVIS layout (any other size up
 * to 1024×512; DAVIS240 and DAVIS346 headers name those chips, other sizes add
 * {@code # aerkit-SensorSize:}). Records of one batch are merged in time order across streams.
 *
 * <p>Lossless for 64-bit time: the earliest timestamp of the first batch, t0, goes into
 * {@code # aerkit-TimestampOffsetUs:} and records store the low 32 bits of t − t0 (two's complement
 * when t < t0), which aerkit's reader unwraps and adds t0 back to. Records are merged in time order
 * within a batch; a later batch may hold records earlier than ones already written (AEDAT 4.0 files
 * store each stream in order, and a DAVIS recording's first IMU samples and frame often come in
 * packets after events that are later than them), so the reader of files with the offset line unwraps
 * each step to the nearest alias, forward or back: this needs consecutive records less than 2³¹ µs
 * (35 min) apart, else {@link #write} throws.
 * Triggers of every AEDAT4 type survive (DVS128: special address 0x8000 | (type+1); DAVIS:
 * 0x402/0x403/0x404 for falling/rising/pulse as jAER, 0x410 + type for the rest). The DAVIS layout
 * also carries IMU samples (quantised to jAER's int16 scales) and 1-channel full-sensor frames
 * (quantised to 10 bits: reset 1023 at exposure start, signal 1023 − value at exposure end).
 * What the layout cannot hold (also the magnetometer) is counted in {@link #skipped()}.
 */
public final class Aedat2Writer implements RecordingWriter {
    private static final long HALF = 1L << 31;

    private final Path path;
    private final FileChannel ch;
    private final ByteBuffer out = ByteBuffer.allocate(1 << 20).order(ByteOrder.BIG_ENDIAN);
    private final JaerChip chip;
    private final SensorGeometry geometry;
    private final int rawW, rawH;
    private final boolean flipX, flipY, swap;
    private final int onValue;
    private final DropCounts skipped = new DropCounts();
    private final DropCounts adjusted = new DropCounts();
    private boolean headerDone;
    private long t0;
    /** t − t0 of the last record written. */
    private long prevRel = Long.MIN_VALUE;

    /** @param layout DVS128 or a DAVIS layout; null chooses by the sensor size (or the options' chip) */
    public Aedat2Writer(Path path, WriteOptions options, Aedat2Options opt, JaerChip layout) throws IOException {
        this.path = path;
        geometry = options.geometry();
        swap = opt.swapXY();
        rawW = swap ? geometry.height() : geometry.width();
        rawH = swap ? geometry.width() : geometry.height();
        chip = layout != null ? layout : opt.chip() != null ? JaerChip.byName(opt.chip()) : JaerChip.forSize(rawW, rawH);
        int maxW = chip.davis() ? 1024 : 128;
        int maxH = chip.davis() ? 512 : 128;
        if (rawW > maxW || rawH > maxH) {
            throw new IllegalArgumentException("AEDAT 2.0's " + (chip.davis() ? "DAVIS" : "DVS128") + " layout holds at most "
                    + maxW + "x" + maxH + " pixels; cannot write " + rawW + "x" + rawH);
        }
        flipX = opt.flipX();
        flipY = opt.flipY();
        onValue = opt.onValue(chip);
        ch = FileChannel.open(path, StandardOpenOption.CREATE, StandardOpenOption.WRITE, StandardOpenOption.TRUNCATE_EXISTING);
    }

    /** Data the chosen layout cannot hold (frames or IMU in DVS128, colour or ROI frames), by kind. */
    public DropCounts skipped() { return skipped; }

    /** IMU samples with a value beyond the int16 range (±4 g, ±500 °/s), written clamped: "imu_clamped". */
    @Override
    public DropCounts adjusted() { return adjusted; }

    private void header(long firstT) throws IOException {
        t0 = firstT;
        StringBuilder h = new StringBuilder();
        h.append("#!AER-DAT2.0\r\n");
        h.append("# This is a raw AE data file created by aerkit - do not edit\r\n");
        h.append("# Data format is int32 address, int32 timestamp (8 bytes total), repeated for each event\r\n");
        h.append("# Timestamps tick is 1 us\r\n");
        String cls = chip.jaerClass;
        h.append("# AEChip: ").append(cls).append("\r\n");
        if (rawW != chip.width || rawH != chip.height) h.append(Aedat2Header.SIZE_KEY).append(' ').append(rawW).append('x').append(rawH).append("\r\n");
        String cam = geometry.camera().replaceAll("[\\r\\n]", " ").trim();
        if (!cam.isEmpty()) h.append(Aedat2Header.CAMERA_KEY).append(' ').append(cam).append("\r\n");
        h.append(Aedat2Header.OFFSET_KEY).append(' ').append(t0).append("\r\n");
        // jAER takes the absolute start of the data from this line (ms); t0 is µs since 1970 for DV files
        if (t0 > 1_000_000_000_000L) h.append("# DataStartTime: System.currentTimeMillis() ").append(t0 / 1000).append("\r\n");
        h.append("#End Of ASCII Header\r\n");
        out.put(h.toString().getBytes(StandardCharsets.ISO_8859_1));
        headerDone = true;
    }

    @Override
    public void write(Batch batch) throws IOException {
        if (batch.isEmpty()) return;
        if (!headerDone) {
            long first = batch.firstTimestamp();
            for (Frame f : batch.frames()) first = Math.min(first, f.exposureStartUs());
            header(first);
        }
        EventPacket ev = batch.events();
        TriggerPacket tr = batch.triggers();
        ImuPacket im = batch.imu();
        List<Frame> fr = chip.davis() ? batch.frames() : List.of();
        if (!chip.davis()) {
            skipped.add("imu", im.size());
            skipped.add("frames", batch.frames().size());
            im = new ImuPacket();
        }
        long[] et = ev.timestamps();
        int e = ev.offset();
        int eEnd = e + ev.size();
        int ti = 0, ii = 0, fs = 0, fe = 0;
        while (true) {
            long tE = e < eEnd ? et[e] : Long.MAX_VALUE;
            long tT = ti < tr.size() ? tr.t(ti) : Long.MAX_VALUE;
            long tI = ii < im.size() ? im.t(ii) : Long.MAX_VALUE;
            long tFs = fs < fr.size() ? fr.get(fs).exposureStartUs() : Long.MAX_VALUE;
            long tFe = fe < fs ? fr.get(fe).exposureEndUs() : Long.MAX_VALUE;
            long m = Math.min(Math.min(tE, tT), Math.min(tI, Math.min(tFs, tFe)));
            if (m == Long.MAX_VALUE) break;
            if (tFs == m) { frame(fr.get(fs++), false); continue; }
            if (tT == m) { trigger(tr.t(ti), tr.type(ti++)); continue; }
            if (tE == m) { event(et[e], ev.xs()[e], ev.ys()[e], ev.polarities()[e] != 0); e++; continue; }
            if (tI == m) { imu(im, ii++); continue; }
            frame(fr.get(fe++), true);
        }
    }

    private void record(int addr, long t) throws IOException {
        long rel = t - t0;
        // the reader unwraps each step to the nearest of its 2^32 aliases, so every step, forward or
        // back (a frame or IMU sample of a later batch can be earlier than events already written),
        // must stay under 2^31 µs
        if (prevRel != Long.MIN_VALUE && Math.abs(rel - prevRel) >= HALF) {
            throw new IOException(path + ": timestamp " + t + " is " + Math.abs(rel - prevRel) + " µs " + (rel > prevRel ? "after" : "before")
                    + " the previous record (" + (prevRel + t0) + "); AEDAT 2.0's 32-bit timestamps can unwrap steps of less than 2^31 µs only");
        }
        prevRel = rel;
        if (out.remaining() < 8) flush();
        out.putInt(addr);
        out.putInt((int) rel);
    }

    private int rawX(int x, int y) {
        int rx = swap ? y : x;
        return flipX ? rawW - 1 - rx : rx;
    }

    private int rawY(int x, int y) {
        int ry = swap ? x : y;
        return flipY ? rawH - 1 - ry : ry;
    }

    private void event(long t, int x, int y, boolean on) throws IOException {
        int rx = rawX(x, y);
        int ry = rawY(x, y);
        if (rx < 0 || ry < 0 || rx >= rawW || ry >= rawH) {
            skipped.increment("outside_sensor");
            return;
        }
        int bit = on ? onValue : 1 - onValue;
        int addr = chip.davis() ? (ry << 22) | (rx << 12) | (bit << 11) : (ry << 8) | (rx << 1) | bit;
        record(addr, t);
    }

    private void trigger(long t, int type) throws IOException {
        if (type < 0 || type > 9) {
            skipped.increment("trigger_type");
            return;
        }
        int addr;
        if (!chip.davis()) addr = 0x8000 | (type + 1);
        else if (type == TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE) addr = 0x402;
        else if (type == TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE) addr = 0x403;
        else if (type == TriggerPacket.EXTERNAL_SIGNAL_PULSE) addr = 0x404;
        else addr = 0x410 + type;
        record(addr, t);
    }

    /** The raw int16 value of {@code v}; out of range it is clamped, and {@link #clampedValue} is set. */
    private int q(float v, float scale) {
        long r = Math.round((double) v * scale);
        if (r < Short.MIN_VALUE || r > Short.MAX_VALUE) {
            clampedValue = true;
            return r < 0 ? Short.MIN_VALUE : Short.MAX_VALUE;
        }
        return (int) r;
    }

    private boolean clampedValue;

    private void imu(ImuPacket im, int i) throws IOException {
        long t = im.t(i);
        clampedValue = false;
        int[] raw = {
            q(im.ax(i), -ImuAssembler.ACCEL_LSB_PER_G), q(im.ay(i), ImuAssembler.ACCEL_LSB_PER_G), q(im.az(i), ImuAssembler.ACCEL_LSB_PER_G),
            q(im.temperature(i) - ImuAssembler.TEMP_OFFSET_C, ImuAssembler.TEMP_LSB_PER_C),
            q(im.gx(i), -ImuAssembler.GYRO_LSB_PER_DPS), q(im.gy(i), ImuAssembler.GYRO_LSB_PER_DPS), q(im.gz(i), -ImuAssembler.GYRO_LSB_PER_DPS)};
        if (clampedValue) adjusted.increment("imu_clamped");
        for (int c = 0; c < 7; c++) record(0x80000C00 | (c << 28) | ((raw[c] & 0xFFFF) << 12), t);
        if (!Float.isNaN(im.mx(i))) skipped.increment("imu_magnetometer");
    }

    /** The reset reads (at exposure start) or the signal reads (at exposure end) of a frame. */
    private void frame(Frame f, boolean signal) throws IOException {
        if (f.channels() != 1 || f.width() != geometry.width() || f.height() != geometry.height()
                || f.positionX() != 0 || f.positionY() != 0) {
            if (!signal) skipped.increment("frames");
            return;
        }
        long t = signal ? f.exposureEndUs() : f.exposureStartUs();
        int type = signal ? 1 : 0;
        for (int y = 0; y < f.height(); y++) {
            for (int x = 0; x < f.width(); x++) {
                int v = f.bitsPerSample() == 8 ? f.sample(x, y, 0) << 2 : f.sample(x, y, 0) >> 6;
                int adc = signal ? 1023 - v : 1023;
                record(0x80000000 | (rawY(x, y) << 22) | (rawX(x, y) << 12) | (type << 10) | adc, t);
            }
        }
    }

    private void flush() throws IOException {
        out.flip();
        while (out.hasRemaining()) ch.write(out);
        out.clear();
    }

    @Override
    public void close() throws IOException {
        try {
            if (!headerDone) header(0);
            flush();
        } finally {
            ch.close();
        }
    }
}
