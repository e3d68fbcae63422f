package io.aerkit.lines;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** SegmentSnapshot.sharing: shares only what equals the previous snapshot, and stays immutable. */
class SegmentSnapshotSharingTest {
    @Test
    void aSharedSnapshotHoldsItsOwnValuesWhateverTheCallerDoesLater() {
        long[] ids = {3, 7};
        double[] coords = {1, 2, 3, 4, 5, 6, 7, 8};
        int[] support = {20, 30};
        long[] birth = {100, 200};
        SegmentSnapshot a = SegmentSnapshot.sharing(null, 1000, 2, ids, coords, support, birth);
        // unchanged: shares a's arrays
        SegmentSnapshot b = SegmentSnapshot.sharing(a, 2000, 2, ids, coords, support, birth);
        // the caller reuses its arrays for the next snapshot: one coordinate and one support change
        coords[5] = 60.5;
        support[0] = 21;
        SegmentSnapshot c = SegmentSnapshot.sharing(b, 3000, 2, ids, coords, support, birth);
        coords[0] = -1;
        ids[1] = 9;
        birth[1] = 1;
        for (SegmentSnapshot s : new SegmentSnapshot[]{a, b}) {
            assertEquals(6.0, s.y1(1));
            assertEquals(1.0, s.x1(0));
            assertEquals(20, s.support(0));
            assertEquals(7, s.id(1));
            assertEquals(200, s.birthUs(1));
        }
        assertEquals(1000, a.timeUs());
        assertEquals(2000, b.timeUs());
        assertEquals(3000, c.timeUs());
        assertEquals(60.5, c.y1(1));
        assertEquals(1.0, c.x1(0));
        assertEquals(21, c.support(0));
        assertEquals(7, c.id(1));
        assertEquals(200, c.birthUs(1));
        // fewer segments: nothing shared, the first one's values
        SegmentSnapshot d = SegmentSnapshot.sharing(c, 4000, 1, ids, coords, support, birth);
        assertEquals(1, d.size());
        assertEquals(-1.0, d.x1(0));
        assertEquals(21, d.support(0));
    }
}
