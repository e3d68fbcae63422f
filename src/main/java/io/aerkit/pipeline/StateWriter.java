package io.aerkit.pipeline;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Arrays;

/**
 * Where a filter writes its state for {@link EventFilter#saveState}: a growable little-endian byte
 * buffer with typed values and arrays. Arrays carry their length, so {@link StateReader} can check
 * that the state fits the instance it is restored into. The bytes are what a checkpoint (the Flink
 * job, the viewer's seek) keeps; their layout is the filter's own and needs no versioning beyond
 * the {@link #tag} each filter writes first.
 */
public final class StateWriter {
    private ByteBuffer buf;

    public StateWriter() { this(256); }

    /** A writer whose buffer starts at {@code initialBytes} (it still grows): for states whose size is known ahead. */
    public StateWriter(int initialBytes) {
        buf = ByteBuffer.allocate(Math.max(16, initialBytes)).order(ByteOrder.LITTLE_ENDIAN);
    }

    private ByteBuffer room(int bytes) {
        if (buf.remaining() < bytes) {
            long want = Math.max((long) buf.capacity() * 2, (long) buf.position() + bytes);
            if (want > Integer.MAX_VALUE - 16) throw new IllegalStateException("filter state over 2 GiB");
            ByteBuffer b = ByteBuffer.allocate((int) want).order(ByteOrder.LITTLE_ENDIAN);
            buf.flip();
            b.put(buf);
            buf = b;
        }
        return buf;
    }

    /** A marker string (the filter's name and a layout version); {@link StateReader#expectTag} checks it. */
    public StateWriter tag(String tag) { return string(tag); }

    public StateWriter bool(boolean v) { room(1).put((byte) (v ? 1 : 0)); return this; }
    public StateWriter i32(int v) { room(4).putInt(v); return this; }
    public StateWriter i64(long v) { room(8).putLong(v); return this; }
    public StateWriter f64(double v) { room(8).putDouble(v); return this; }

    public StateWriter string(String s) {
        byte[] b = s.getBytes(java.nio.charset.StandardCharsets.UTF_8);
        i32(b.length);
        room(b.length).put(b);
        return this;
    }

    public StateWriter bytes(byte[] a) { return bytes(a, 0, a.length); }
    public StateWriter bytes(byte[] a, int from, int n) { i32(n); room(n).put(a, from, n); return this; }

    public StateWriter shorts(short[] a) { return shorts(a, 0, a.length); }
    public StateWriter shorts(short[] a, int from, int n) {
        i32(n);
        ByteBuffer b = room(2 * n);
        b.asShortBuffer().put(a, from, n);
        b.position(b.position() + 2 * n);
        return this;
    }

    public StateWriter ints(int[] a) { return ints(a, 0, a.length); }
    public StateWriter ints(int[] a, int from, int n) {
        i32(n);
        ByteBuffer b = room(4 * n);
        b.asIntBuffer().put(a, from, n);
        b.position(b.position() + 4 * n);
        return this;
    }

    public StateWriter longs(long[] a) { return longs(a, 0, a.length); }
    public StateWriter longs(long[] a, int from, int n) {
        i32(n);
        ByteBuffer b = room(8 * n);
        b.asLongBuffer().put(a, from, n);
        b.position(b.position() + 8 * n);
        return this;
    }

    public StateWriter floats(float[] a) { return floats(a, 0, a.length); }
    public StateWriter floats(float[] a, int from, int n) {
        i32(n);
        ByteBuffer b = room(4 * n);
        b.asFloatBuffer().put(a, from, n);
        b.position(b.position() + 4 * n);
        return this;
    }

    public StateWriter doubles(double[] a) { return doubles(a, 0, a.length); }
    public StateWriter doubles(double[] a, int from, int n) {
        i32(n);
        ByteBuffer b = room(8 * n);
        b.asDoubleBuffer().put(a, from, n);
        b.position(b.position() + 8 * n);
        return this;
    }

    /** Drop counts by reason: their number, then each reason and count (read by {@link StateReader#dropCounts}). */
    public StateWriter dropCounts(io.aerkit.event.DropCounts drops) {
        java.util.Map<String, Long> m = drops.asMap();
        i32(m.size());
        m.forEach((reason, n) -> string(reason).i64(n));
        return this;
    }

    /** Bytes written so far. */
    public int size() { return buf.position(); }

    /** A copy of the bytes written. */
    public byte[] toByteArray() { return Arrays.copyOf(buf.array(), buf.position()); }
}
