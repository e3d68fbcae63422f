package io.aerkit.lines;

import io.aerkit.surface.EventRingBuffer;
import io.aerkit.surface.TimestampSurface;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The reusable parts of ELiSeD against brute-force references on small hand-made inputs. */
class ElisedPartsTest {
    @Test
    void sobelGivesTheExactSlopeOfATimeRampEvenOneSided() {
        for (int k : new int[]{3, 5}) {
            TimestampSurface s = new TimestampSurface(20, 20);
            // an edge moving +x at 1 px per 100 µs has fired on the columns left of x = 10 only
            for (int y = 0; y < 20; y++) for (int x = 0; x <= 10; x++) s.update(x, y, true, 1000 + 100L * x + 30L * y);
            int used = s.gradient(10, 10, true, 2000 + 300, 1_000_000, k);
            assertTrue(used > 0);
            assertEquals(100, s.gx(), 1e-9, "kernel " + k);
            assertEquals(30, s.gy(), 1e-9, "kernel " + k);
            // the OFF surface never fired: no gradient
            assertEquals(0, s.gradient(10, 10, false, 2300, 1_000_000, k));
        }
    }

    @Test
    void sobelIgnoresNeighboursOlderThanMaxAgeAndIsSymmetricAtBorders() {
        TimestampSurface s = new TimestampSurface(5, 5);
        s.update(1, 0, true, 100);   // too old for maxAge 50 at t = 1000
        s.update(0, 1, true, 990);
        assertEquals(1, s.gradient(0, 0, true, 1000, 50, 3));
        assertEquals(0, s.gx(), 0);
        // time grows towards -y (the edge moved from row 1 to row 0): 10 µs/px against +y
        assertEquals(-10, s.gy(), 1e-12);
        // mirror image on the far corner gives the mirrored gradient
        TimestampSurface m = new TimestampSurface(5, 5);
        m.update(4, 3, true, 990);
        m.gradient(4, 4, true, 1000, 50, 3);
        assertEquals(10, m.gy(), 1e-12);
    }

    @Test
    void ringBufferEvictsTheOldestByCount() {
        EventRingBuffer b = new EventRingBuffer(3);
        assertEquals(-1, b.push(7, 10));
        assertEquals(-1, b.push(8, 20));
        assertEquals(-1, b.push(9, 30));
        assertEquals(7, b.push(1, 40));
        assertEquals(10, b.evictedTimeUs());
        assertEquals(20, b.oldestTimeUs());
        assertEquals(8, b.pixelAt(0));
        assertEquals(1, b.pixelAt(2));
    }

    /** Incremental moments of a region equal sums recomputed from scratch, on a 1280×720 sensor and at 32767. */
    @Test
    void regionMomentsStayExactUnderAddRemoveRetimeOnLargeSensors() {
        for (int w : new int[]{1280, 32767}) {
            int h = w == 1280 ? 720 : 8;
            LevelLineMap map = new LevelLineMap(Math.min(w, 2000), 1);
            SupportRegion r = new SupportRegion(0);
            Random rnd = new Random(5);
            int n = 4000;
            int[] xs = new int[n], ys = new int[n];
            long[] ts = new long[n];
            boolean[] in = new boolean[n];
            r.start(1, 5_000_000_000L, w - 1, h - 1);
            for (int step = 0; step < 200_000; step++) {
                int i = rnd.nextInt(n);
                if (!in[i]) {
                    xs[i] = rnd.nextInt(w); ys[i] = rnd.nextInt(h); ts[i] = 5_000_000_000L + rnd.nextInt(10_000_000);
                    r.accumulate(xs[i], ys[i], ts[i], 0.5f, 0.5f, 1f, 1);
                    in[i] = true;
                } else if (rnd.nextBoolean()) {
                    r.accumulate(xs[i], ys[i], ts[i], 0.5f, 0.5f, 1f, -1);
                    in[i] = false;
                } else {
                    long t2 = ts[i] + rnd.nextInt(1000);
                    r.retime(xs[i], ys[i], ts[i], t2, 1f, 1f);
                    ts[i] = t2;
                }
            }
            long c = 0, sx = 0, sxx = 0;
            double st = 0, stx = 0, stt = 0;
            for (int i = 0; i < n; i++) {
                if (!in[i]) continue;
                long lx = xs[i] - r.ox;
                double tau = ts[i] - r.tRefUs;
                c++; sx += lx; sxx += lx * lx; st += tau; stx += tau * lx; stt += tau * tau;
            }
            assertEquals(c, r.count);
            assertEquals(sx, r.m10);
            assertEquals(sxx, r.m20);
            assertEquals(st, r.a0, 1e-9 * Math.abs(st) + 1e-3);
            assertEquals(stx, r.a1, 1e-9 * Math.abs(stx) + 1e-3);
            assertEquals(stt, r.b0, 1e-9 * stt + 1e-3);
        }
    }

    @Test
    void plainFitOfAPixelLineIsItsMajorAxis() {
        SupportRegion r = new SupportRegion(0);
        r.start(1, 0, 10, 10);
        for (int i = 0; i < 21; i++) r.accumulate(10 + i, 20 + i, 0, 0, 1, 1f, 1);
        SegmentFitter f = new SegmentFitter();
        assertTrue(f.fitPlain(r));
        // centroid (20.5, 30.5) in pixel-centre coordinates, direction 45°
        assertEquals(20.5, 0.5 * (f.x1 + f.x2), 1e-9);
        assertEquals(30.5, 0.5 * (f.y1 + f.y2), 1e-9);
        assertEquals(1.0, (f.y2 - f.y1) / (f.x2 - f.x1), 1e-9);
        assertEquals(Math.sqrt(12 * 2 * (21 * 21 - 1) / 12.0), f.lengthPx, 1e-6);
    }

    /**
     * A horizontal edge translating down at 1 px / 100 µs leaves a 10-row smear in the region; the
     * compensated fit puts the line at the newest row, the plain fit in the middle of the smear.
     */
    @Test
    void compensatedFitFindsTheEdgeNowAndPlainFitLags() {
        SupportRegion r = new SupportRegion(0);
        r.start(1, 0, 0, 0);
        for (int row = 0; row < 10; row++) {
            for (int x = 0; x < 40; x++) r.accumulate(x, 50 + row, 1000 + 100L * row, 1, 0, 1f, 1);
        }
        SegmentFitter f = new SegmentFitter();
        assertTrue(f.fitCompensated(r, 1900));
        assertEquals(59.5, f.y1, 1e-6);
        assertEquals(59.5, f.y2, 1e-6);
        assertTrue(f.widthPx < 1e-3, "a moving line has no residual width: " + f.widthPx);
        assertTrue(f.fitPlain(r));
        assertEquals(55.0, 0.5 * (f.y1 + f.y2), 1e-6);
    }

    /** A line rotating at 10° per ms: evaluated at the latest time, the compensated fit has the current angle. */
    @Test
    void compensatedFitFollowsARotation() {
        SupportRegion r = new SupportRegion(0);
        r.start(1, 0, 0, 0);
        LevelLineMap map = new LevelLineMap(200, 200);
        boolean[] seen = new boolean[200 * 200];
        double omega = Math.toRadians(10) / 1000;  // 10° per ms
        for (long t = 0; t <= 1000; t += 5) {
            double a = omega * t;
            for (int s = 20; s < 90; s++) {
                int x = (int) Math.round(100 + s * Math.cos(a)), y = (int) Math.round(100 + s * Math.sin(a));
                int p = y * 200 + x;
                if (seen[p]) r.accumulate(x, y, map.timeUs(p), 0, 0, 1f, -1);
                seen[p] = true;
                map.setTime(p, t);
                r.accumulate(x, y, t, 0, 0, 1f, 1);
            }
        }
        SegmentFitter f = new SegmentFitter();
        assertTrue(f.fitCompensated(r, 1000));
        double angle = Math.toDegrees(Math.atan2(f.y2 - f.y1, f.x2 - f.x1));
        if (angle < 0) angle += 180;
        assertEquals(10, angle, 0.5);
        assertTrue(f.fitPlain(r));
        double plain = Math.toDegrees(Math.atan2(f.y2 - f.y1, f.x2 - f.x1));
        if (plain < 0) plain += 180;
        assertTrue(Math.abs(plain - 5) < 1.5, "the plain fit gives the mean angle over the window: " + plain);
    }
}
