package io.aerkit.io.aedat4;

import com.google.flatbuffers.FlatBufferBuilder;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.nio.ByteBuffer;
import java.util.Arrays;

import static io.aerkit.io.aedat4.Aedat4Schema.*;

/**
 * The file data table (FTAB): one entry per packet with its byte offset, stream, size, element
 * count and time range; used to seek by time. Stored as parallel arrays (one entry per packet of
 * the file, no object per entry).
 */
final class DataTable {
    private long[] byteOffset = new long[64];
    private int[] stream = new int[64];
    private int[] size = new int[64];
    private long[] elements = new long[64];
    private long[] tStart = new long[64];
    private long[] tEnd = new long[64];
    private int n;

    int size() { return n; }
    long byteOffset(int i) { return byteOffset[i]; }
    int stream(int i) { return stream[i]; }
    int packetSize(int i) { return size[i]; }
    long elements(int i) { return elements[i]; }
    long timestampStart(int i) { return tStart[i]; }
    long timestampEnd(int i) { return tEnd[i]; }

    void add(long offset, int streamId, int bytes, long numElements, long start, long end) {
        if (n == byteOffset.length) {
            int c = n * 2;
            byteOffset = Arrays.copyOf(byteOffset, c);
            stream = Arrays.copyOf(stream, c);
            size = Arrays.copyOf(size, c);
            elements = Arrays.copyOf(elements, c);
            tStart = Arrays.copyOf(tStart, c);
            tEnd = Arrays.copyOf(tEnd, c);
        }
        byteOffset[n] = offset;
        stream[n] = streamId;
        size[n] = bytes;
        elements[n] = numElements;
        tStart[n] = start;
        tEnd[n] = end;
        n++;
    }

    /** Parses a size-prefixed FTAB FlatBuffer. */
    static DataTable parse(ByteBuffer bb, int start, int len) throws FbException {
        int end = start + len;
        FbTable root = new FbTable().at(sizePrefixedRoot(bb, start, len, "FTAB"), bb);
        int count = root.vectorLength(0);
        int v = count == 0 ? 0 : root.vectorStart(0);
        checkVector(v, count, 4, end, "data table");
        DataTable t = new DataTable();
        FbTable e = new FbTable();
        for (int i = 0; i < count; i++) {
            e.at(root.tableInVector(v, i), bb);
            int info = e.structAt(FDD_PACKET_INFO);
            int sid = info < 0 ? -1 : bb.getInt(info);
            int sz = info < 0 ? -1 : bb.getInt(info + 4);
            t.add(e.getLong(FDD_BYTE_OFFSET, 0), sid, sz, e.getLong(FDD_NUM_ELEMENTS, 0),
                    e.getLong(FDD_T_START, 0), e.getLong(FDD_T_END, 0));
        }
        return t;
    }

    /** Serialises the table as a size-prefixed FTAB FlatBuffer into {@code b} (cleared first). */
    ByteBuffer write(FlatBufferBuilder b) {
        b.clear();
        int[] entries = new int[n];
        for (int i = 0; i < n; i++) {
            b.startTable(5);
            b.addLong(FDD_T_END, tEnd[i], 0);
            b.addLong(FDD_T_START, tStart[i], 0);
            b.addLong(FDD_NUM_ELEMENTS, elements[i], 0);
            b.addLong(FDD_BYTE_OFFSET, byteOffset[i], 0);
            b.prep(4, 8);
            b.putInt(size[i]);
            b.putInt(stream[i]);
            b.addStruct(FDD_PACKET_INFO, b.offset(), 0);
            entries[i] = b.endTable();
        }
        b.startVector(4, n, 4);
        for (int i = n - 1; i >= 0; i--) b.addOffset(entries[i]);
        int vec = b.endVector();
        b.startTable(1);
        b.addOffset(0, vec, 0);
        int root = b.endTable();
        b.finishSizePrefixed(root, "FTAB");
        return b.dataBuffer();
    }
}
