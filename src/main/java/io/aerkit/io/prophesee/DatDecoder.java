package io.aerkit.io.prophesee;

import io.aerkit.event.EventPacket;
import io.aerkit.event.TriggerPacket;

import java.nio.ByteBuffer;

/**
 * DAT CD records of 8 bytes: u32 timestamp, u32 data with x in bits 0–13, y in 14–27 and
 * polarity in 28–31. The 32-bit timestamp wraps after 71.6 minutes: a timestamp that falls by more
 * than 2^31 µs starts a new period; an event stamped before its predecessor gets the predecessor's
 * timestamp (counted as clamped). Polarity values other
 * than 0 and 1 are impossible for CD events: such records are dropped as "bad_polarity".
 */
final class DatDecoder extends WordDecoder {
    private long lastRaw = -1;
    private long wrapOffset;
    private long lastTime = Long.MIN_VALUE;

    @Override int wordBytes() { return 8; }
    @Override int maxEventsPerWord() { return 1; }

    @Override
    void decode(ByteBuffer buf, int from, int to, EventPacket out, TriggerPacket triggers) {
        long[] ts = out.timestamps();
        short[] xs = out.xs();
        short[] ys = out.ys();
        byte[] ps = out.polarities();
        int n = out.size();
        final int w = width;
        final int h = height;
        long last = lastRaw;
        long offset = wrapOffset;
        long lt = lastTime;
        for (int i = from; i < to; i += 8) {
            long raw = (int) INT_LE.get(buf, i) & 0xFFFFFFFFL;
            int data = (int) INT_LE.get(buf, i + 4);
            if (raw < last && last - raw > (1L << 31)) offset += 1L << 32;
            last = raw;
            int x = data & 0x3FFF;
            int y = (data >>> 14) & 0x3FFF;
            int p = data >>> 28;
            if (x < w && y < h && p <= 1) {
                long t = offset + raw;
                if (t < lt) {
                    t = lt;
                    clamped++;
                }
                lt = t;
                ts[n] = t;
                xs[n] = (short) x;
                ys[n] = (short) y;
                ps[n] = (byte) p;
                n++;
            } else if (p > 1) {
                badPolarity++;
            } else {
                outsideSensor++;
            }
        }
        lastRaw = last;
        wrapOffset = offset;
        lastTime = lt;
        out.setSize(n);
    }

    @Override int stateSize() { return 3; }

    @Override
    void save(long[] dst, int at) {
        dst[at] = lastRaw;
        dst[at + 1] = wrapOffset;
        dst[at + 2] = lastTime;
    }

    @Override
    void restore(long[] src, int at) {
        lastRaw = src[at];
        wrapOffset = src[at + 1];
        lastTime = src[at + 2];
    }

    @Override
    void reset() {
        lastRaw = -1;
        wrapOffset = 0;
        lastTime = Long.MIN_VALUE;
    }
}
