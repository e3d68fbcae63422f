package io.aerkit.io.aedat3;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Builds AEDAT 3.1 files byte by byte after libcaer's layout (events/common.h, polarity.h,
 * special.h, frame.h, imu6.h): there is no 3.1 writer at hand, so the tests make their own files.
 */
final class Aedat3Builder {
    static final int SPECIAL = 0, POLARITY = 1, FRAME = 2, IMU6 = 3;
    private final ByteArrayOutputStream out = new ByteArrayOutputStream();

    Aedat3Builder(String source) {
        text("#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: " + source + "\r\n#-Source 0: cAER re-log\r\n"
                + "#Start-Time: 2017-01-01 12:00:00 (TZ+0100)\r\n#!END-HEADER\r\n");
    }

    Aedat3Builder text(String s) {
        out.writeBytes(s.getBytes(StandardCharsets.US_ASCII));
        return this;
    }

    private static ByteBuffer le(int n) { return ByteBuffer.allocate(n).order(ByteOrder.LITTLE_ENDIAN); }

    /** A packet header; payload follows. */
    Aedat3Builder packetHeader(int type, int size, int tsOffset, int overflow, int capacity, int number, int valid) {
        ByteBuffer b = le(28);
        b.putShort((short) type).putShort((short) 1).putInt(size).putInt(tsOffset).putInt(overflow)
                .putInt(capacity).putInt(number).putInt(valid);
        out.writeBytes(b.array());
        return this;
    }

    /** Polarity events {x, y, on(0/1), ts32, valid(0/1)}; capacity may exceed the count (zero-filled slots). */
    Aedat3Builder polarity(int overflow, int capacity, int[][] ev) {
        int valid = 0;
        for (int[] e : ev) valid += e[4];
        packetHeader(POLARITY, 8, 4, overflow, capacity, ev.length, valid);
        ByteBuffer b = le(8 * capacity);
        for (int[] e : ev) b.putInt((e[0] << 17) | (e[1] << 2) | (e[2] << 1) | e[4]).putInt(e[3]);
        out.writeBytes(b.array());
        return this;
    }

    /** Special events {type, ts32}. */
    Aedat3Builder special(int overflow, int[][] ev) {
        packetHeader(SPECIAL, 8, 4, overflow, ev.length, ev.length, ev.length);
        ByteBuffer b = le(8 * ev.length);
        for (int[] e : ev) b.putInt((e[0] << 1) | 1).putInt(e[1]);
        out.writeBytes(b.array());
        return this;
    }

    /** IMU6 samples: ts32 then accel x/y/z, gyro x/y/z, temperature. */
    Aedat3Builder imu6(int overflow, int[] ts, float[][] v) {
        packetHeader(IMU6, 36, 4, overflow, ts.length, ts.length, ts.length);
        ByteBuffer b = le(36 * ts.length);
        for (int i = 0; i < ts.length; i++) {
            b.putInt(1).putInt(ts[i]);
            for (float f : v[i]) b.putFloat(f);
        }
        out.writeBytes(b.array());
        return this;
    }

    /** Grey frames of maxW×maxH slots, each filled as w×h pixels: {soe, eoe} and pixel arrays. */
    Aedat3Builder frames(int overflow, int maxW, int maxH, int w, int h, int[][] exposure, short[][] pixels) {
        int size = 36 + 2 * maxW * maxH;
        packetHeader(FRAME, size, 8, overflow, exposure.length, exposure.length, exposure.length);
        for (int i = 0; i < exposure.length; i++) {
            ByteBuffer b = le(size);
            b.putInt((1 << 1) | 1).putInt(exposure[i][0] - 100).putInt(exposure[i][1] + 100)
                    .putInt(exposure[i][0]).putInt(exposure[i][1]).putInt(w).putInt(h).putInt(0).putInt(0);
            for (short s : pixels[i]) b.putShort(s);
            out.writeBytes(b.array());
        }
        return this;
    }

    /** AEDAT4 trigger type → libcaer special event type. */
    static int specialType(int trigger) {
        return new int[] {1, 2, 3, 4, 12, 13, 14, 15, 16, 17}[trigger];
    }

    /**
     * Encodes a batch as cAER would: for each window of about {@code perWindow} events, one packet per
     * stream and per overflow epoch (ts = t &amp; 0x7FFFFFFF, tsOverflow = t &gt;&gt;&gt; 31), with a
     * TIMESTAMP_WRAP special event when the epoch advances. 8-bit frames become 16-bit (v &lt;&lt; 8).
     */
    Aedat3Builder fromBatch(io.aerkit.event.Batch b, int perWindow) {
        io.aerkit.event.EventPacket ev = b.events();
        long lastEpoch = -1;
        int ti = 0, ii = 0, fi = 0;
        for (int start = 0; start < ev.size() || ti < b.triggers().size() || ii < b.imu().size() || fi < b.frames().size(); start += perWindow) {
            int end = Math.min(ev.size(), start + perWindow);
            long limit = end < ev.size() ? ev.t(end) : Long.MAX_VALUE;
            for (int i = start; i < end; ) {
                long epoch = ev.t(i) >>> 31;
                if (lastEpoch >= 0 && epoch != lastEpoch) special((int) epoch, new int[][] {{0, 0}});
                lastEpoch = epoch;
                int j = i;
                while (j < end && ev.t(j) >>> 31 == epoch) j++;
                int[][] e = new int[j - i][];
                for (int k = i; k < j; k++) e[k - i] = new int[] {ev.x(k), ev.y(k), ev.on(k) ? 1 : 0, (int) (ev.t(k) & 0x7FFFFFFF), 1};
                polarity((int) epoch, e.length, e);
                i = j;
            }
            while (ti < b.triggers().size() && b.triggers().t(ti) < limit) {
                long t = b.triggers().t(ti);
                special((int) (t >>> 31), new int[][] {{specialType(b.triggers().type(ti)), (int) (t & 0x7FFFFFFF)}});
                ti++;
            }
            while (ii < b.imu().size() && b.imu().t(ii) < limit) {
                io.aerkit.event.ImuPacket m = b.imu();
                long t = m.t(ii);
                imu6((int) (t >>> 31), new int[] {(int) (t & 0x7FFFFFFF)},
                        new float[][] {{m.ax(ii), m.ay(ii), m.az(ii), m.gx(ii), m.gy(ii), m.gz(ii), m.temperature(ii)}});
                ii++;
            }
            while (fi < b.frames().size() && b.frames().get(fi).timestampUs() < limit) {
                io.aerkit.event.Frame f = b.frames().get(fi++);
                long es = f.exposureStartUs(), ee = f.exposureEndUs();
                if (es >>> 31 != ee >>> 31) throw new IllegalArgumentException("exposure across an overflow epoch");
                short[] px = new short[f.width() * f.height()];
                for (int y = 0; y < f.height(); y++) for (int x = 0; x < f.width(); x++) {
                    px[y * f.width() + x] = (short) (f.sample(x, y, 0) << (f.bitsPerSample() == 8 ? 8 : 0));
                }
                frames((int) (es >>> 31), f.width(), f.height(), f.width(), f.height(),
                        new int[][] {{(int) (es & 0x7FFFFFFF), (int) (ee & 0x7FFFFFFF)}}, new short[][] {px});
            }
        }
        return this;
    }

    byte[] bytes() { return out.toByteArray(); }

    Path save(Path p) throws IOException { return Files.write(p, bytes()); }
}
