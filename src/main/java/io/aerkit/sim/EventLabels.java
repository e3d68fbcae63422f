package io.aerkit.sim;

import java.util.Arrays;

/**
 * One label per generated event, in event order (growable byte array). For the
 * {@code independent-object} scene 0 is background and 1 the object.
 */
public final class EventLabels {
    private byte[] v = new byte[1 << 12];
    private int size;

    public void add(int label) {
        if (size == v.length) v = Arrays.copyOf(v, size * 2);
        v[size++] = (byte) label;
    }

    public int size() { return size; }

    public int get(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException("label " + i + " of " + size);
        return v[i];
    }

    public void clear() { size = 0; }

    /** Run-length form: pairs (label, count) in event order, as written to the truth JSON. */
    public long[] runs() {
        long[] out = new long[16];
        int m = 0;
        int i = 0;
        while (i < size) {
            int j = i;
            while (j < size && v[j] == v[i]) j++;
            if (m + 2 > out.length) out = Arrays.copyOf(out, out.length * 2);
            out[m++] = v[i];
            out[m++] = j - i;
            i = j;
        }
        return Arrays.copyOf(out, m);
    }
}
