package io.aerkit.io.hdf5;

import io.jhdf.api.Dataset;
import io.jhdf.api.dataset.ChunkedDataset;
import io.jhdf.object.datatype.FixedPoint;

import java.lang.reflect.Array;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * One 1-D integer dataset of the DSEC layout read in runs: for a chunked dataset each chunk is
 * decompressed once (through jhdf's filter pipeline) and its bytes decoded straight into the
 * caller's primitive array; a contiguous one is read through jhdf's slices.
 */
final class Column {
    final String name;
    final long length;
    private final Dataset ds;
    private final int elem;
    private final boolean signed;
    private final int chunkLen;
    private long cachedChunk = -1;
    private ByteBuffer chunk;

    Column(String name, Dataset ds) {
        this.name = name;
        this.ds = ds;
        if (!(ds.getDataType() instanceof FixedPoint fp)) {
            throw new IllegalArgumentException(name + " is not an integer dataset (" + ds.getDataType().getClass().getSimpleName() + ")");
        }
        if (ds.getDimensions().length != 1) throw new IllegalArgumentException(name + " has " + ds.getDimensions().length + " dimensions, expected 1");
        this.elem = fp.getSize();
        if (elem != 1 && elem != 2 && elem != 4 && elem != 8) throw new IllegalArgumentException(name + " has " + elem + "-byte integers");
        this.signed = fp.isSigned();
        this.length = ds.getDimensionsAsLong()[0];
        this.chunkLen = ds instanceof ChunkedDataset c ? c.getChunkDimensions()[0] : 0;
        this.order = fp.getByteOrder();
        this.ownFilter = ownFilter(ds);
        this.ownPipeline = ownFilter > 0;
    }

    private final ByteOrder order;

    /** The value at index {@code i} as a long (unsigned types zero-extended). */
    long get(long i) {
        long[] one = new long[1];
        readLongs(i, 1, one, 0, 0);
        return one[0];
    }

    /** Values [from, from+n) plus {@code add}, into {@code dst[at..]}. */
    void readLongs(long from, int n, long[] dst, int at, long add) {
        read(from, n, (b, p, k, cnt) -> {
            int o = at + k;
            if (elem == 4 && !signed) {
                for (int i = 0; i < cnt; i++) dst[o + i] = (b.getInt(p + 4 * i) & 0xFFFFFFFFL) + add;
            } else if (elem == 8) {
                for (int i = 0; i < cnt; i++) dst[o + i] = b.getLong(p + 8 * i) + add;
            } else {
                for (int i = 0; i < cnt; i++) dst[o + i] = value(b, p + i * elem) + add;
            }
        });
    }

    /** Values [from, from+n) as shorts into {@code dst[at..]} (the caller checks their range). */
    void readShorts(long from, int n, short[] dst, int at) {
        read(from, n, (b, p, k, cnt) -> {
            if (elem == 2) {
                for (int i = 0; i < cnt; i++) dst[at + k + i] = b.getShort(p + 2 * i);
            } else {
                for (int i = 0; i < cnt; i++) dst[at + k + i] = (short) Math.min(Short.MAX_VALUE, Math.max(-1, value(b, p + i * elem)));
            }
        });
    }

    /** Values [from, from+n) as 0/1 (non-zero = 1) into {@code dst[at..]}. */
    void readFlags(long from, int n, byte[] dst, int at) {
        read(from, n, (b, p, k, cnt) -> {
            int o = at + k;
            if (elem == 1) {
                for (int i = 0; i < cnt; i++) dst[o + i] = b.get(p + i) != 0 ? (byte) 1 : 0;
            } else {
                for (int i = 0; i < cnt; i++) dst[o + i] = value(b, p + i * elem) != 0 ? (byte) 1 : 0;
            }
        });
    }

    private long value(ByteBuffer b, int p) {
        return switch (elem) {
            case 1 -> signed ? b.get(p) : b.get(p) & 0xFFL;
            case 2 -> signed ? b.getShort(p) : b.getShort(p) & 0xFFFFL;
            case 4 -> signed ? b.getInt(p) : b.getInt(p) & 0xFFFFFFFFL;
            default -> b.getLong(p);
        };
    }

    /** Receives a run of {@code cnt} elements at byte {@code p} of {@code b}, for output index {@code k}. */
    private interface Run { void take(ByteBuffer b, int p, int k, int cnt); }

    private void read(long from, int n, Run run) {
        if (from < 0 || n < 0 || from + n > length) throw new IndexOutOfBoundsException(name + " [" + from + ", " + (from + n) + ") of " + length);
        int k = 0;
        while (k < n) {
            long i = from + k;
            if (chunkLen > 0) {
                long c = i / chunkLen;
                ByteBuffer b = chunk(c);
                int inChunk = (int) (i - c * chunkLen);
                int avail = (int) Math.min(chunkLen - inChunk, length - i);
                if ((long) (inChunk + avail) * elem > b.limit()) {
                    throw new IllegalStateException(name + ": chunk " + c + " holds " + b.limit() + " bytes, fewer than its " + chunkLen + " elements");
                }
                int cnt = Math.min(avail, n - k);
                run.take(b, inChunk * elem, k, cnt);
                k += cnt;
            } else {
                int cnt = Math.min(n - k, 1 << 20);
                Object a = ds.getData(new long[] {i}, new int[] {cnt});
                ByteBuffer b = ByteBuffer.allocate(cnt * 8).order(ByteOrder.LITTLE_ENDIAN);
                for (int j = 0; j < cnt; j++) b.putLong(8 * j, ((Number) Array.get(a, j)).longValue());
                for (int j = 0; j < cnt; j++) {
                    long v = b.getLong(8 * j);
                    // re-encode at the element size so that the runs decode as for chunks
                    putValue(b, j, v);
                }
                run.take(b, 0, k, cnt);
                k += cnt;
            }
        }
    }

    /**
     * The end of the readable run of [from, to): the first index whose chunk cannot be read or
     * decompressed (a file cut inside its data), or {@code to} when every chunk can.
     */
    long readableUpTo(long from, long to) {
        if (chunkLen <= 0) return to;
        for (long c = from / chunkLen; c * chunkLen < to; c++) {
            try {
                ByteBuffer b = chunk(c);
                long want = Math.min(chunkLen, length - c * chunkLen) * elem;
                if (b.limit() < want) return Math.max(from, c * chunkLen);
            } catch (RuntimeException e) {
                cachedChunk = -1;
                return Math.max(from, c * chunkLen);
            }
        }
        return to;
    }

    private void putValue(ByteBuffer b, int j, long v) {
        switch (elem) {
            case 1 -> b.put(j, (byte) v);
            case 2 -> b.putShort(2 * j, (short) v);
            case 4 -> b.putInt(4 * j, (int) v);
            default -> b.putLong(8 * j, v);
        }
    }

    private ByteBuffer chunk(long c) {
        if (c != cachedChunk) {
            int[] offset = {(int) (c * chunkLen)};
            try {
                if (ownPipeline) {
                    chunk = ownDecode(((ChunkedDataset) ds).getRawChunkBuffer(offset));
                } else {
                    chunk = ByteBuffer.wrap(((ChunkedDataset) ds).getDecompressedChunk(offset)).order(order);
                }
            } catch (IllegalStateException e) {
                throw e;
            } catch (RuntimeException e) {
                // the codecs' own exceptions (zstd-jni's "Data corruption detected", jhdf's) name no column
                throw new IllegalStateException(name + ": chunk " + c + " (elements from " + offset[0] + ") cannot be decoded: "
                        + (e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName()), e);
            }
            cachedChunk = c;
        }
        return chunk;
    }

    /**
     * gzip alone, or Blosc alone (DSEC's two layouts), decoded here into a reused buffer: jhdf's
     * own pipeline allocates and copies each chunk several times, which took about twice the
     * inflate time itself. Other pipelines go through jhdf.
     */
    private final boolean ownPipeline;
    private final int ownFilter;
    private final java.util.zip.Inflater inflater = new java.util.zip.Inflater();
    private byte[] in = new byte[0];
    private byte[] out = new byte[0];

    private static int ownFilter(Dataset ds) {
        if (!(ds instanceof ChunkedDataset)) return -1;
        java.util.List<io.jhdf.filter.PipelineFilterWithData> f = ds.getFilters();
        if (f.size() != 1) return -1;
        int id = f.get(0).getId();
        return id == 1 || id == BloscFilter.ID ? id : -1;
    }

    private ByteBuffer ownDecode(ByteBuffer raw) {
        int len = raw.remaining();
        if (ownFilter == BloscFilter.ID) {
            byte[] a = new byte[len];
            raw.get(a);
            return ByteBuffer.wrap(BloscFilter.decodeChunk(a)).order(order);
        }
        if (in.length < len) in = new byte[len];
        raw.get(in, 0, len);
        int want = chunkLen * elem;
        if (out.length < want) out = new byte[want];
        Inflate fast = Inflate.get();
        if (fast != null) {
            try {
                int got = fast.zlib(in, len, out, want);
                return ByteBuffer.wrap(out, 0, got).slice().order(order);
            } catch (RuntimeException e) {
                throw new IllegalStateException(name + ": a gzip chunk does not inflate: " + e.getMessage(), e);
            }
        }
        inflater.reset();
        inflater.setInput(in, 0, len);
        int got;
        try {
            got = 0;
            while (got < want && !inflater.finished()) {
                int r = inflater.inflate(out, got, want - got);
                if (r == 0 && (inflater.needsInput() || inflater.needsDictionary())) break;
                got += r;
            }
        } catch (java.util.zip.DataFormatException e) {
            throw new IllegalStateException(name + ": a gzip chunk does not inflate: " + e.getMessage(), e);
        }
        return ByteBuffer.wrap(out, 0, got).slice().order(order);
    }

    /**
     * libdeflate through jlibdeflate, one decompressor per thread; null when its native library
     * does not load on this platform (then the JDK's Inflater is used).
     */
    static final class Inflate {
        private static final boolean AVAILABLE;
        private static final ThreadLocal<Inflate> PER_THREAD;

        static {
            boolean ok;
            try {
                new com.fulcrumgenomics.jlibdeflate.LibdeflateDecompressor().close();
                ok = true;
            } catch (LinkageError | RuntimeException e) {
                ok = false;
            }
            AVAILABLE = ok;
            PER_THREAD = ThreadLocal.withInitial(Inflate::new);
        }

        private final com.fulcrumgenomics.jlibdeflate.LibdeflateDecompressor d = new com.fulcrumgenomics.jlibdeflate.LibdeflateDecompressor();

        static Inflate get() { return AVAILABLE ? PER_THREAD.get() : null; }

        int zlib(byte[] src, int n, byte[] dst, int max) {
            return d.zlibDecompressEx(src, 0, n, dst, 0, max).outputBytesProduced();
        }
    }
}
