package io.aerkit.pipeline;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * Reads back what {@link StateWriter} wrote, in the same order. Every mismatch (a wrong tag, an
 * array of another length than the instance holds, bytes missing or left over) is an
 * {@link IllegalStateException} that says what was expected, so restoring a checkpoint into a
 * filter with other parameters or another sensor fails loudly instead of corrupting it.
 */
public final class StateReader {
    private final ByteBuffer buf;
    private final String what;

    /** {@code what} names the state in errors, e.g. the filter's name. */
    public StateReader(byte[] state, String what) {
        this.buf = ByteBuffer.wrap(state).order(ByteOrder.LITTLE_ENDIAN);
        this.what = what;
    }

    private IllegalStateException bad(String msg) {
        return new IllegalStateException("state of " + what + " at byte " + buf.position() + ": " + msg);
    }

    private ByteBuffer need(int bytes) {
        if (bytes < 0 || buf.remaining() < bytes) throw bad("needs " + bytes + " more bytes, " + buf.remaining() + " left");
        return buf;
    }

    /** Reads a tag and checks that it is {@code expected}. */
    public void expectTag(String expected) {
        String t;
        try {
            t = string();
        } catch (IllegalStateException | BufferUnderflowException e) {
            throw bad("expected the tag '" + expected + "'");
        }
        if (!t.equals(expected)) throw bad("tag '" + t + "', expected '" + expected + "'");
    }

    public boolean bool() { return need(1).get() != 0; }
    public int i32() { return need(4).getInt(); }
    public long i64() { return need(8).getLong(); }
    public double f64() { return need(8).getDouble(); }

    public String string() {
        int n = i32();
        if (n < 0 || n > buf.remaining()) throw bad("string of " + n + " bytes, " + buf.remaining() + " left");
        byte[] b = new byte[n];
        need(n).get(b);
        return new String(b, java.nio.charset.StandardCharsets.UTF_8);
    }

    /** Reads an array's length and checks it: as expected (when {@code expected >= 0}), and its bytes present. */
    private int length(int expected, int elementBytes) {
        int n = i32();
        if (n < 0) throw bad("negative array length " + n);
        if (expected >= 0 && n != expected) throw bad("array of " + n + " values, this instance holds " + expected);
        if ((long) n * elementBytes > buf.remaining()) {
            throw bad("array of " + n + " values needs " + (long) n * elementBytes + " bytes, " + buf.remaining() + " left");
        }
        return n;
    }

    /** Reads an array of exactly {@code dst.length} values into {@code dst}. */
    public void bytes(byte[] dst) { bytes(dst, 0, dst.length); }
    public void bytes(byte[] dst, int from, int n) { length(n, 1); need(n).get(dst, from, n); }
    /** Reads an array of any length. */
    public byte[] byteArray() { byte[] a = new byte[length(-1, 1)]; need(a.length).get(a); return a; }

    public void shorts(short[] dst) { shorts(dst, 0, dst.length); }
    public void shorts(short[] dst, int from, int n) {
        length(n, 2);
        ByteBuffer b = need(2 * n);
        b.asShortBuffer().get(dst, from, n);
        b.position(b.position() + 2 * n);
    }
    public short[] shortArray() { int n = length(-1, 2); short[] a = new short[n]; buf.position(buf.position() - 4); shorts(a); return a; }

    public void ints(int[] dst) { ints(dst, 0, dst.length); }
    public void ints(int[] dst, int from, int n) {
        length(n, 4);
        ByteBuffer b = need(4 * n);
        b.asIntBuffer().get(dst, from, n);
        b.position(b.position() + 4 * n);
    }
    public int[] intArray() { int n = length(-1, 4); int[] a = new int[n]; buf.position(buf.position() - 4); ints(a); return a; }

    public void longs(long[] dst) { longs(dst, 0, dst.length); }
    public void longs(long[] dst, int from, int n) {
        length(n, 8);
        ByteBuffer b = need(8 * n);
        b.asLongBuffer().get(dst, from, n);
        b.position(b.position() + 8 * n);
    }
    public long[] longArray() { int n = length(-1, 8); long[] a = new long[n]; buf.position(buf.position() - 4); longs(a); return a; }

    public void floats(float[] dst) { floats(dst, 0, dst.length); }
    public void floats(float[] dst, int from, int n) {
        length(n, 4);
        ByteBuffer b = need(4 * n);
        b.asFloatBuffer().get(dst, from, n);
        b.position(b.position() + 4 * n);
    }
    public float[] floatArray() { int n = length(-1, 4); float[] a = new float[n]; buf.position(buf.position() - 4); floats(a); return a; }

    public void doubles(double[] dst) { doubles(dst, 0, dst.length); }
    public void doubles(double[] dst, int from, int n) {
        length(n, 8);
        ByteBuffer b = need(8 * n);
        b.asDoubleBuffer().get(dst, from, n);
        b.position(b.position() + 8 * n);
    }
    public double[] doubleArray() { int n = length(-1, 8); double[] a = new double[n]; buf.position(buf.position() - 4); doubles(a); return a; }

    /** Replaces the counts of {@code into} with what {@link StateWriter#dropCounts} wrote. */
    public void dropCounts(io.aerkit.event.DropCounts into) {
        int n = i32();
        if (n < 0) throw bad("negative number of drop reasons " + n);
        into.clear();
        for (int i = 0; i < n; i++) {
            String reason = string();
            into.add(reason, i64());
        }
    }

    /** Checks that every byte was read. */
    public void end() {
        if (buf.hasRemaining()) throw bad(buf.remaining() + " bytes left over");
    }
}
