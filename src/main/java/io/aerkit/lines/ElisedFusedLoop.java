package io.aerkit.lines;

import io.aerkit.surface.EventRingBuffer;
import io.aerkit.surface.TimestampSurface;

/**
 * ELiSeD's per-event loop for the 3×3 kernel, fused by hand (as BoofCV keeps its unrolled kernels
 * beside the naive ones): it does what {@link ElisedEventPath#addOne} does, in the same order,
 * with the surfaces, the ring buffer and the Sobel in locals, on the state of an
 * {@link ElisedDetector}. ElisedPathsTest ties the two paths to the last bit for every setting,
 * and the Sobel here to a naive one: a change to either path belongs in both.
 *
 * <p>The loop over events lives here, not in the caller, so the per-event path is one compiled
 * unit: a call per event cost its own time and made the JIT spill and reload the loop's state
 * around it (docs/performance.md, ELiSeD).
 */
final class ElisedFusedLoop {
    private ElisedFusedLoop() { }

    /**
     * Processes events {@code from, to} of a packet's arrays (x, y unsigned) into {@code d} up to
     * the first one at or after {@code limitUs}, and returns its index ({@code to} when none is).
     * Events outside the sensor are skipped and counted in {@link ElisedDetector#runOutside}.
     * {@code d}'s kernel must be 3×3.
     */
    static int run(ElisedDetector d, long[] ts, short[] xs, short[] ys, byte[] ps, int from, int to, long limitUs) {
        int outside = 0;
        int i = from;
        final int w = d.width, h = d.height;
        final LevelLineMap m = d.map;
        final int[] cell = m.cell;
        final byte[] ob = m.open;
        final TimestampSurface sf = d.surface;
        final EventRingBuffer buf = d.buffer;
        final SupportPool pl = d.pool;
        final long maxAge = d.maxAgeUs;
        final boolean guarded = d.guardedMerges, comp = d.compensated;
        // the surfaces in locals: the stamp and the 3×3 Sobel below work on them directly (one
        // array, the polarities interleaved: TimestampSurface.cells)
        final int[] s = sf.cells();
        final int sst = sf.stride(), row = 2 * sst;
        long epoch = sf.epochUs();
        // the ring buffer in locals too (EventRingBuffer.push), written back on return (its
        // evictedTimeUs is not kept: nothing reads it of the detector's buffer; an exception out
        // of this loop, which only running out of memory could cause, leaves the buffer's head
        // and size behind its slots)
        final int[] rpix = buf.pixels();
        final long[] rtime = buf.times();
        final int cap = rpix.length;
        int head = buf.head(), size = buf.size();
        for (; i < to; i++) {
            // all four loaded before the first exit, so that the JIT checks their bounds once per run
            long tUs = ts[i];
            int x = xs[i] & 0xFFFF;
            int y = ys[i] & 0xFFFF;
            boolean on = ps[i] != 0;
            if (tUs >= limitUs) break;
            if (x >= w || y >= h) {
                outside++;
                continue;
            }
            int idx = y * w + x;
            // the stamp (TimestampSurface.update), in epoch-relative time
            int sc = TimestampSurface.index(sst, x, y, on);
            long rel = tUs - epoch;
            if (rel >= TimestampSurface.RANGE || rel <= -TimestampSurface.RANGE) {
                sf.update(x, y, on, tUs);
                epoch = sf.epochUs();
                rel = tUs - epoch;
            } else {
                s[sc] = (int) rel;
            }
            // the push (EventRingBuffer.push): into a full buffer at the evicted slot
            int ev;
            if (size == cap) {
                ev = rpix[head];
                rpix[head] = idx;
                rtime[head] = tUs;
                head = head + 1 == cap ? 0 : head + 1;
            } else {
                ev = -1;
                int slot = head + size;
                if (slot >= cap) slot -= cap;
                rpix[slot] = idx;
                rtime[slot] = tUs;
                size++;
            }
            if (ev >= 0) {
                int ec = LevelLineMap.CELL * ev;
                int st = cell[ec] - LevelLineMap.COUNT_ONE;
                // gone: -1 when that was the pixel's last buffered event (it loses its angle and
                // leaves its region), else 0; one branch, taken only for a member that leaves
                // (whether a pixel's last event went is data, badly predicted as a branch)
                int gone = (st - LevelLineMap.COUNT_ONE) >> 31;
                if ((gone & ~cell[ec + LevelLineMap.LABEL]) < 0) pl.detach(ev, tUs);
                cell[ec] = st & ~(gone & (LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY));
                ob[ev] &= (byte) ~gone;
            }
            // one cell holds all of the pixel's state the per-event path needs (LevelLineMap.cell)
            int c = LevelLineMap.CELL * idx;
            int pol = on ? LevelLineMap.POLARITY : 0;
            int state = cell[c] + LevelLineMap.COUNT_ONE;
            cell[c] = state;
            // TimestampSurface's 3×3 Sobel (gradient3) with every partial sum in a local:
            // u = rel − t, the tap's age; it counts when 0 ≤ u ≤ maxAge (q = 0, else −1); u & ~q
            // is then the age, else 0, and the tap's term w·(t − rel) is −w·(u & ~q). The norms
            // (Σ w·dx over the taps that count, per axis) are packed in one long, x in the low
            // 16 bits and y above: all taps' less those that do not count. Fewer values alive
            // than a sum per axis and tap kind.
            long u, q, e, sx, sy, off;
            u = rel - s[sc - row - 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx = e; sy = e; off = q & 0x10001;
            u = rel - s[sc - row + 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx -= e; sy += e; off += q & 0x10001;
            u = rel - s[sc + row - 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx += e; sy -= e; off += q & 0x10001;
            u = rel - s[sc + row + 2]; q = (u | (maxAge - u)) >> 63; e = u & ~q; sx -= e; sy -= e; off += q & 0x10001;
            u = rel - s[sc - 2]; q = (u | (maxAge - u)) >> 63; sx += 2 * (u & ~q); off += q & 2;
            u = rel - s[sc + 2]; q = (u | (maxAge - u)) >> 63; sx -= 2 * (u & ~q); off += q & 2;
            u = rel - s[sc - row]; q = (u | (maxAge - u)) >> 63; sy += 2 * (u & ~q); off += q & 0x20000;
            u = rel - s[sc + row]; q = (u | (maxAge - u)) >> 63; sy -= 2 * (u & ~q); off += q & 0x20000;
            long used = 0x80008 - off;
            long nx = used & 0xFFFF, ny = used >>> 16;
            boolean oneAxis = guarded && (nx == 0) != (ny == 0);
            if (nx <= 0) nx = 1;
            if (ny <= 0) ny = 1;
            // the gradient times an integer scale: the orientation needs no division, the weight one
            double gx = sx * ny, gy = sy * nx;
            long scale = nx * ny;
            double r2 = gx * gx + gy * gy;
            boolean gradient = (sx | sy) != 0 && !ElisedEventPath.flat(d, r2, scale);
            int lab = cell[c + LevelLineMap.LABEL];
            if (lab != LevelLineMap.NONE) {
                SupportRegion r = pl.get(lab);
                if (gradient && r2 > 0 && (!guarded || (state & LevelLineMap.POLARITY) == pol)) {
                    // a member fires again with an orientation its region still accepts
                    float inv = (float) (1 / r2);
                    float fx = (float) gx, fy = (float) gy;
                    float c2 = (fy * fy - fx * fx) * inv, s2 = -2 * fx * fy * inv;
                    if (ElisedEventPath.accepts(d, r, c2, s2)) {
                        int pw = comp ? ElisedEventPath.weightBits(tUs - rtime[head], r2, scale) : ElisedEventPath.ONE_BITS;
                        int dc = ElisedEventPath.refire(r, cell, c, idx, tUs, state, c2, s2, pw, d.dirty, d.dirtyCount);
                        d.dirtyCount = dc;
                        if (dc == d.dirty.length) d.flush();
                        continue;
                    }
                }
            } else if (!gradient) {
                m.setTime(idx, tUs);
                cell[c] = (state & ~(LevelLineMap.POLARITY | LevelLineMap.HAS_ANGLE | LevelLineMap.DIRTY)) | pol;
                ob[idx] = 0;
                continue;
            }
            d.oneAxis = oneAxis;
            ElisedEventPath.tail(d, idx, tUs, lab, state, pol, gx, gy, scale, rtime[head]);
        }
        buf.setPosition(head, size);
        d.runOutside = outside;
        return i;
    }
}
