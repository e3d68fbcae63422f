package io.aerkit.pipeline;

import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** StateWriter/StateReader round trips, and every malformed state is an IllegalStateException, never an Error. */
class StateReaderTest {
    @Test
    void everyTypeRoundTrips() {
        StateWriter w = new StateWriter().tag("x 1").bool(true).i32(-7).i64(Long.MIN_VALUE).f64(-0.0).string("ä")
                .bytes(new byte[]{1, -2}).shorts(new short[]{-3, 4}).ints(new int[]{5, -6, 7}).longs(new long[]{8})
                .floats(new float[]{Float.NaN}).doubles(new double[]{1e300, -1e-300});
        StateReader r = new StateReader(w.toByteArray(), "test");
        r.expectTag("x 1");
        assertTrue(r.bool());
        assertEquals(-7, r.i32());
        assertEquals(Long.MIN_VALUE, r.i64());
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(r.f64()));
        assertEquals("ä", r.string());
        assertArrayEquals(new byte[]{1, -2}, r.byteArray());
        short[] sh = new short[2];
        r.shorts(sh);
        assertArrayEquals(new short[]{-3, 4}, sh);
        assertArrayEquals(new int[]{5, -6, 7}, r.intArray());
        assertArrayEquals(new long[]{8}, r.longArray());
        assertTrue(Float.isNaN(r.floatArray()[0]));
        assertArrayEquals(new double[]{1e300, -1e-300}, r.doubleArray());
        r.end();
    }

    private static byte[] lengthThen(int n) {
        return ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN).putInt(n).putInt(0).array();
    }

    @Test
    void malformedLengthsAreStateErrors() {
        for (int n : new int[]{-1, Integer.MIN_VALUE, 1 << 30, Integer.MAX_VALUE, 5}) {
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").string(), "string of " + n);
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").expectTag("x"), "tag of " + n);
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").intArray(), "ints of " + n);
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").longArray(), "longs of " + n);
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").doubleArray(), "doubles of " + n);
            assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(n), "t").byteArray(), "bytes of " + n);
        }
        assertThrows(IllegalStateException.class, () -> new StateReader(lengthThen(2), "t").ints(new int[3]));
        assertThrows(IllegalStateException.class, () -> new StateReader(new StateWriter().i32(1).toByteArray(), "t").end());
    }
}
