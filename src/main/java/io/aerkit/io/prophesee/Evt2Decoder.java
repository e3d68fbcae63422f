package io.aerkit.io.prophesee;

import io.aerkit.event.EventPacket;
import io.aerkit.event.TriggerPacket;

import java.nio.ByteBuffer;

/**
 * EVT 2.0: little-endian 32-bit words, type in bits 28–31. CD_OFF (0) / CD_ON (1) carry the 6 low
 * timestamp bits (22–27), x (11–21) and y (0–10); TIME_HIGH (8) the upper 28 bits; EXT_TRIGGER
 * (0xA) the 6 low bits (22–27), the channel (8–12) and the edge (bit 0); OTHERS (0xE) and
 * CONTINUED (0xF) are skipped and counted.
 *
 * <p>The 28-bit TIME_HIGH wraps after 2^34 µs (4.8 h): a TIME_HIGH far below the previous one (by
 * more than half the range) starts a new period; an event stamped before its predecessor gets the
 * predecessor's timestamp (counted as clamped).
 */
final class Evt2Decoder extends WordDecoder {
    private static final long TH_RANGE = 1L << 28;

    /** Time base: (wraps · 2^28 + TIME_HIGH) << 6, or -1 before the first TIME_HIGH. */
    private long timeBase = -1;
    private long lastTimeHigh = -1;
    private long wraps;
    /** Latest timestamp returned: time never goes back (see {@link WordDecoder#clamped}). */
    private long lastTime = Long.MIN_VALUE;

    @Override int wordBytes() { return 4; }
    @Override int maxEventsPerWord() { return 1; }

    @Override
    void decode(ByteBuffer buf, int from, int to, EventPacket out, TriggerPacket triggers) {
        long[] ts = out.timestamps();
        short[] xs = out.xs();
        short[] ys = out.ys();
        byte[] ps = out.polarities();
        int n = out.size();
        long base = timeBase;
        long last = lastTime;
        final int w = width;
        final int h = height;
        for (int i = from; i < to; i += 4) {
            int word = (int) INT_LE.get(buf, i);
            int type = word >>> 28;
            if (type <= 1) {
                int x = (word >>> 11) & 0x7FF;
                int y = word & 0x7FF;
                if (x < w && y < h && base >= 0) {
                    long t = base | ((word >>> 22) & 0x3F);
                    if (t < last) {
                        t = last;
                        clamped++;
                    }
                    last = t;
                    ts[n] = t;
                    xs[n] = (short) x;
                    ys[n] = (short) y;
                    ps[n] = (byte) type;
                    n++;
                } else if (base < 0) {
                    beforeTimeHigh++;
                } else {
                    outsideSensor++;
                }
            } else if (type == 8) {
                base = timeHigh(word & 0x0FFFFFFF);
            } else if (type == 0xA) {
                if (base >= 0) {
                    triggers.add(base | ((word >>> 22) & 0x3F), (word & 1) != 0
                            ? TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE : TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE);
                } else {
                    beforeTimeHigh++;
                }
            } else if (type >= 0xE) {
                skippedWords++;
            } else {
                unknownWords++;
            }
        }
        lastTime = last;
        out.setSize(n);
    }

    private long timeHigh(long th) {
        if (lastTimeHigh >= 0 && th < lastTimeHigh && lastTimeHigh - th > TH_RANGE / 2) wraps++;
        lastTimeHigh = th;
        timeBase = (wraps * TH_RANGE + th) << 6;
        return timeBase;
    }

    @Override int stateSize() { return 4; }

    @Override
    void save(long[] dst, int at) {
        dst[at] = timeBase;
        dst[at + 1] = lastTimeHigh;
        dst[at + 2] = wraps;
        dst[at + 3] = lastTime;
    }

    @Override
    void restore(long[] src, int at) {
        timeBase = src[at];
        lastTimeHigh = src[at + 1];
        wraps = src[at + 2];
        lastTime = src[at + 3];
    }

    @Override
    void reset() {
        timeBase = -1;
        lastTimeHigh = -1;
        wraps = 0;
        lastTime = Long.MIN_VALUE;
    }
}
