package io.aerkit.io.aedat4;

import com.google.flatbuffers.Table;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;

/**
 * A reusable accessor for one FlatBuffers table, addressed by field slot (0, 1, ... in schema
 * order). The AEDAT 4.0 schemas are small and fixed ({@link Aedat4Schema} names the slots), and no
 * flatc is available to generate classes, so one hand-written accessor over flatbuffers-java's
 * {@link Table} serves them all. Reads are absolute; the offsets of the fields it reads itself are
 * checked against the buffer ({@code inside}), flatbuffers-java's own reads (vtables, vectors,
 * indirections) rely on the buffer's bounds: either way a corrupt offset raises
 * IndexOutOfBoundsException, which the decoders turn into a format error that keeps it as the
 * cause (the fuzz tests check where it was thrown).
 */
final class FbTable extends Table {
    /** Points the accessor at the table at absolute position {@code pos} of {@code buf}. */
    FbTable at(int pos, ByteBuffer buf) {
        __reset(pos, buf);
        return this;
    }

    /** Absolute position of the table. */
    int position() { return bb_pos; }

    private int field(int slot) { return __offset(4 + 2 * slot); }

    /**
     * {@code pos}, checked to start {@code bytes} bytes inside the buffer: a field offset comes
     * from the file, so it is checked here rather than left to the buffer's own bounds check.
     */
    private int inside(int pos, int bytes) {
        if (pos < 0 || pos > bb.limit() - bytes) {
            throw new IndexOutOfBoundsException("a field of " + bytes + " bytes at offset " + pos + " is outside the " + bb.limit() + "-byte buffer");
        }
        return pos;
    }

    boolean has(int slot) { return field(slot) != 0; }

    long getLong(int slot, long def) {
        int o = field(slot);
        return o == 0 ? def : bb.getLong(inside(bb_pos + o, 8));
    }

    int getInt(int slot, int def) {
        int o = field(slot);
        return o == 0 ? def : bb.getInt(inside(bb_pos + o, 4));
    }

    float getFloat(int slot, float def) {
        int o = field(slot);
        return o == 0 ? def : bb.getFloat(inside(bb_pos + o, 4));
    }

    short getShort(int slot, short def) {
        int o = field(slot);
        return o == 0 ? def : bb.getShort(inside(bb_pos + o, 2));
    }

    byte getByte(int slot, byte def) {
        int o = field(slot);
        return o == 0 ? def : bb.get(inside(bb_pos + o, 1));
    }

    /** Absolute position of an inline struct field, or -1 when absent. */
    int structAt(int slot) {
        int o = field(slot);
        return o == 0 ? -1 : bb_pos + o;
    }

    /** Absolute position of the first element of a vector field, or -1 when absent. */
    int vectorStart(int slot) {
        int o = field(slot);
        return o == 0 ? -1 : __vector(o);
    }

    /** Number of elements of a vector field (0 when absent). */
    int vectorLength(int slot) {
        int o = field(slot);
        return o == 0 ? 0 : __vector_len(o);
    }

    /** Absolute position of the table referenced by element {@code i} of a vector of tables. */
    int tableInVector(int vectorStart, int i) { return __indirect(vectorStart + 4 * i); }

    /** A string field as UTF-8, or null when absent; its length is checked against {@code end}. */
    String string(int slot, int end) {
        int o = field(slot);
        if (o == 0) return null;
        int s = __indirect(bb_pos + o);
        int n = bb.getInt(inside(s, 4));
        if (n < 0 || n > end - s - 4) throw new IndexOutOfBoundsException("string of " + n + " bytes passes the buffer end");
        byte[] b = new byte[n];
        bb.get(s + 4, b);
        return new String(b, StandardCharsets.UTF_8);
    }

    /** The table's buffer. */
    ByteBuffer buf() { return bb; }
}
