package io.aerkit.surface;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The surface's int cells relative to a moving epoch are exact on absolute µs and across epoch moves. */
class TimestampSurfaceEpochTest {
    @Test
    void exactTimesAndGradientsAcrossEpochMoves() {
        TimestampSurface s = new TimestampSurface(64, 64);
        long t0 = 1_765_000_000_000_000L;  // a Unix-epoch µs timestamp, far beyond int range
        for (int x = 0; x < 5; x++) for (int y = 0; y < 5; y++) s.update(10 + x, 10 + y, true, t0 + 100L * x + 7L * y);
        assertEquals(t0 + 100 * 2 + 7 * 3, s.time(12, 13, true));
        assertEquals(TimestampSurface.NEVER, s.time(12, 13, false));
        s.gradient(12, 12, true, t0 + 100 * 2 + 7 * 2, 1_000_000, 3);
        assertEquals(100, s.gx(), 1e-9);
        assertEquals(7, s.gy(), 1e-9);
        // 50 minutes later: the epoch moves; the old cells are far older than any maxAgeUs
        long t1 = t0 + 3_000_000_000L;
        s.update(40, 40, true, t1);
        s.update(41, 40, true, t1 + 50);
        assertEquals(t1, s.time(40, 40, true));
        assertEquals(t1 + 50, s.time(41, 40, true));
        assertEquals(TimestampSurface.NEVER, s.time(12, 13, true));
        assertEquals(1, s.gradient(41, 40, true, t1 + 50, 60_000_000, 3));
        assertEquals(50, s.gx(), 1e-9);
        // at the next move a cell 16.7 minutes old survives exactly, one 26.7 minutes old is forgotten
        long t2 = t1 + 600_000_000L;
        s.update(20, 20, false, t2);
        long t3 = t2 + 1_000_000_000L;
        s.update(21, 20, false, t3);
        assertEquals(t2, s.time(20, 20, false));
        assertEquals(t3, s.time(21, 20, false));
        assertEquals(TimestampSurface.NEVER, s.time(41, 40, true));
    }
}
