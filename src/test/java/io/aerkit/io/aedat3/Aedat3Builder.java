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

    byte[] bytes() { return out.toByteArray(); }

    Path save(Path p) throws IOException { return Files.write(p, bytes()); }
}
