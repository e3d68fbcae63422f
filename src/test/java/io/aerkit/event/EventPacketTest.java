package io.aerkit.event;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class EventPacketTest {
    private static EventPacket sample() {
        EventPacket p = new EventPacket(2);
        for (int i = 0; i < 100; i++) p.add(1000 + 10L * i, i % 7, i % 5, i % 3 == 0);
        return p;
    }

    @Test
    void growsAndKeepsContent() {
        EventPacket p = sample();
        assertEquals(100, p.size());
        assertEquals(1000 + 990, p.lastTimestamp());
        assertEquals(6, p.x(97));
        assertEquals(2, p.y(97));
        assertEquals(34, p.countOn());
        p.clear();
        assertTrue(p.isEmpty());
        assertTrue(p.capacity() >= 100);
    }

    @Test
    void sliceByTimeIsHalfOpenAndCopyFree() {
        EventPacket p = sample();
        EventPacket v = p.sliceByTime(1100, 1200);
        assertEquals(10, v.size());
        assertEquals(1100, v.firstTimestamp());
        assertEquals(1190, v.lastTimestamp());
        assertTrue(v.isView());
        assertTrue(v.timestamps() == p.timestamps(), "a view shares the arrays");
        EventPacket vv = v.slice(2, 4);
        assertEquals(1120, vv.firstTimestamp());
        assertEquals(2, vv.size());
        assertEquals(0, p.sliceByTime(5000, 6000).size());
        assertEquals(0, p.sliceByTime(1200, 1100).size());
        assertEquals(100, p.sliceByTime(Long.MIN_VALUE, Long.MAX_VALUE).size());
        assertThrows(UnsupportedOperationException.class, () -> v.add(1, 1, 1, true));
        assertThrows(IndexOutOfBoundsException.class, () -> v.t(10));
    }

    @Test
    void copyAndEquality() {
        EventPacket p = sample();
        EventPacket c = p.slice(10, 20).copy();
        assertFalse(c.isView());
        assertTrue(c.contentEquals(p.slice(10, 20)));
        assertFalse(c.contentEquals(p.slice(11, 21)));
        assertEquals(10, p.lowerBound(1100));
        assertEquals(100, p.lowerBound(99999));
    }
}
