package io.aerkit.io.aedat4;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Arrays;

/** A reusable byte array that grows on demand, with a little-endian ByteBuffer view over it. */
final class GrowableBytes {
    private byte[] a;
    private ByteBuffer view;

    GrowableBytes(int initial) {
        a = new byte[initial];
        view = ByteBuffer.wrap(a).order(ByteOrder.LITTLE_ENDIAN);
    }

    /** Makes the array at least {@code n} bytes long, keeping its content. */
    void ensure(int n) {
        if (n > a.length) {
            a = Arrays.copyOf(a, (int) Math.min(Integer.MAX_VALUE - 16, Math.max(n, (long) a.length * 2)));
            view = ByteBuffer.wrap(a).order(ByteOrder.LITTLE_ENDIAN);
        }
    }

    byte[] array() { return a; }

    /** A little-endian view of the whole array (absolute indexing; position and limit are not used). */
    ByteBuffer buffer() { return view; }
}
