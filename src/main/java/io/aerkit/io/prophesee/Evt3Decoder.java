package io.aerkit.io.prophesee;

import io.aerkit.event.EventPacket;
import io.aerkit.event.TriggerPacket;

import java.nio.ByteBuffer;

/**
 * EVT 3.0: little-endian 16-bit words, type in bits 12–15, decoded as a state machine. ADDR_Y (0)
 * sets the row; ADDR_X (2) emits one event (polarity bit 11); VECT_BASE_X (3) sets the column and
 * polarity of the vectors that follow; VECT_12 (4) and VECT_8 (5) emit one event per set mask bit
 * and advance the column by 12 or 8; TIME_LOW (6) and TIME_HIGH (8) hold the 12 low and 12 high
 * bits of a 24-bit time; EXT_TRIGGER (0xA) carries the edge (bit 0) and channel (8–11).
 * CONTINUED_4 (7), OTHERS (0xE) and CONTINUED_12 (0xF) are skipped and counted.
 *
 * <p>Time wraps every 2^24 µs (16.8 s). Only TIME_HIGH decides a wrap: when it falls by more than
 * half its range, a period has passed. A TIME_LOW below the previous one without a new TIME_HIGH
 * is not a wrap (treating it as one, as expelliarmus does, shifts every later event by 16.8 s).
 * A TIME_HIGH restarts the low part at 0: the time is TIME_HIGH·4096 until a TIME_LOW follows.
 * Time never goes back: while the stored time is before the latest one, events keep the latest
 * (as faery does; they are counted as clamped). Real Gen4 files contain isolated TIME_LOW glitches
 * a few µs ahead of their neighbours.
 */
final class Evt3Decoder extends WordDecoder {
    private static final int TH_RANGE = 1 << 12;

    /** Current time in µs, or -1 before the first TIME_HIGH. */
    private long time = -1;
    /** (wraps · 2^12 + TIME_HIGH) << 12. */
    private long timeHighPart = -1;
    private int lastTimeHigh = -1;
    private long wraps;
    private int row = -1;
    private int baseX;
    private int vectorPolarity;
    /** True while the stored time is before the time returned (which never goes back). */
    private boolean timeBehind;

    @Override int wordBytes() { return 2; }
    @Override int maxEventsPerWord() { return 12; }

    @Override
    void decode(ByteBuffer buf, int from, int to, EventPacket out, TriggerPacket triggers) {
        long[] ts = out.timestamps();
        short[] xs = out.xs();
        short[] ys = out.ys();
        byte[] ps = out.polarities();
        int n = out.size();
        final int w = width;
        final int h = height;
        long t = time;
        int y = row;
        int bx = baseX;
        int vp = vectorPolarity;
        // the row is checked once when it is set, so the event paths test only x
        boolean rowOk = y >= 0 && y < h && t >= 0;
        boolean behind = timeBehind;
        int segmentStart = n;
        for (int i = from; i < to; i += 2) {
            int word = (short) SHORT_LE.get(buf, i) & 0xFFFF;
            switch (word >>> 12) {
                case 0x0 -> {
                    y = word & 0x7FF;
                    rowOk = y < h && t >= 0;
                }
                case 0x2 -> {
                    int x = word & 0x7FF;
                    if (rowOk && x < w) {
                        ts[n] = t;
                        xs[n] = (short) x;
                        ys[n] = (short) y;
                        ps[n] = (byte) ((word >>> 11) & 1);
                        n++;
                    } else {
                        reject(t, y, h);
                    }
                }
                case 0x3 -> {
                    bx = word & 0x7FF;
                    vp = (word >>> 11) & 1;
                }
                case 0x4, 0x5 -> {
                    int bits = (word >>> 12) == 4 ? 12 : 8;
                    int mask = word & ((1 << bits) - 1);
                    if (rowOk && bx + bits <= w) {
                        while (mask != 0) {
                            ts[n] = t;
                            xs[n] = (short) (bx + Integer.numberOfTrailingZeros(mask));
                            ys[n] = (short) y;
                            ps[n] = (byte) vp;
                            n++;
                            mask &= mask - 1;
                        }
                    } else {
                        while (mask != 0) {
                            int x = bx + Integer.numberOfTrailingZeros(mask);
                            mask &= mask - 1;
                            if (rowOk && x < w) {
                                ts[n] = t;
                                xs[n] = (short) x;
                                ys[n] = (short) y;
                                ps[n] = (byte) vp;
                                n++;
                            } else {
                                reject(t, y, h);
                            }
                        }
                    }
                    bx += bits;
                }
                case 0x6 -> {
                    if (timeHighPart >= 0) {
                        if (behind) clamped += n - segmentStart;
                        segmentStart = n;
                        long raw = timeHighPart | (word & 0xFFF);
                        behind = raw < t;
                        if (!behind) t = raw;
                    }
                }
                case 0x8 -> {
                    if (behind) clamped += n - segmentStart;
                    segmentStart = n;
                    long raw = timeHigh(word & 0xFFF);
                    behind = raw < t;
                    if (!behind) t = raw;
                    rowOk = y >= 0 && y < h;
                }
                case 0xA -> {
                    if (t >= 0) {
                        triggers.add(t, (word & 1) != 0 ? TriggerPacket.EXTERNAL_SIGNAL_RISING_EDGE
                                : TriggerPacket.EXTERNAL_SIGNAL_FALLING_EDGE);
                    } else {
                        beforeTimeHigh++;
                    }
                }
                case 0x7, 0xE, 0xF -> skippedWords++;
                default -> unknownWords++;
            }
        }
        if (behind) clamped += n - segmentStart;
        timeBehind = behind;
        time = t;
        row = y;
        baseX = bx;
        vectorPolarity = vp;
        out.setSize(n);
    }

    private void reject(long t, int y, int h) {
        if (t < 0) beforeTimeHigh++;
        else outsideSensor++;
    }

    private long timeHigh(int th) {
        if (lastTimeHigh >= 0 && th < lastTimeHigh && lastTimeHigh - th > TH_RANGE / 2) wraps++;
        lastTimeHigh = th;
        timeHighPart = (wraps * TH_RANGE + th) << 12;
        return timeHighPart;
    }

    @Override int stateSize() { return 8; }

    @Override
    void save(long[] dst, int at) {
        dst[at] = time;
        dst[at + 1] = timeHighPart;
        dst[at + 2] = lastTimeHigh;
        dst[at + 3] = wraps;
        dst[at + 4] = row;
        dst[at + 5] = baseX;
        dst[at + 6] = vectorPolarity;
        dst[at + 7] = timeBehind ? 1 : 0;
    }

    @Override
    void restore(long[] src, int at) {
        time = src[at];
        timeHighPart = src[at + 1];
        lastTimeHigh = (int) src[at + 2];
        wraps = src[at + 3];
        row = (int) src[at + 4];
        baseX = (int) src[at + 5];
        vectorPolarity = (int) src[at + 6];
        timeBehind = src[at + 7] != 0;
    }

    @Override
    void reset() {
        time = timeHighPart = -1;
        lastTimeHigh = -1;
        wraps = 0;
        row = -1;
        baseX = 0;
        vectorPolarity = 0;
        timeBehind = false;
    }
}
