package io.aerkit.io.hdf5;

import com.github.luben.zstd.Zstd;
import io.jhdf.exceptions.HdfFilterException;
import io.jhdf.filter.Filter;
import net.jpountz.lz4.LZ4Exception;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4SafeDecompressor;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;

/**
 * HDF5 filter 32001 (Blosc 1, as hdf5plugin and PyTables write it, and as DSEC distributes its
 * events): a jhdf filter plug-in, registered in META-INF/services/io.jhdf.filter.Filter, since jhdf
 * has none. Decoding only.
 *
 * <p>Written here because no Java library decodes Blosc without a native libblosc (the JNI
 * bindings need one installed); the chunk format is small: a 16-byte header (version, compressor
 * version, flags, type size, uncompressed bytes, block size, compressed bytes), then unless the
 * chunk was stored (flag 0x02) one int32 start offset per block; each block holds, for each of its
 * splits (type-size many when byte-shuffled blocks are split, flag 0x10 clear, except the last
 * partial block), an int32 length and that many compressed bytes (stored as-is when the length
 * equals the split's plain size). Flag 0x01 means byte shuffle, undone per block. Compressors:
 * zstd (zstd-jni), lz4 (lz4-java) and zlib (the JDK); BloscLZ, snappy and bit shuffle are refused
 * with a clear error.
 */
public final class BloscFilter implements Filter {
    public static final int ID = 32001;
    private static final int FLAG_SHUFFLE = 0x01, FLAG_MEMCPYED = 0x02, FLAG_BITSHUFFLE = 0x04, FLAG_DONT_SPLIT = 0x10;
    private static final LZ4SafeDecompressor LZ4 = LZ4Factory.fastestInstance().safeDecompressor();

    @Override public int getId() { return ID; }
    @Override public String getName() { return "blosc"; }

    @Override
    public byte[] decode(byte[] in, int[] filterData) {
        try {
            return decodeChunk(in);
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            throw new HdfFilterException("Blosc chunk of " + in.length + " bytes is corrupt: " + e.getMessage(), e);
        }
    }

    static byte[] decodeChunk(byte[] in) {
        if (in.length < 16) throw new HdfFilterException("Blosc chunk of " + in.length + " bytes is shorter than its 16-byte header");
        ByteBuffer b = ByteBuffer.wrap(in).order(ByteOrder.LITTLE_ENDIAN);
        int version = in[0] & 0xFF;
        int flags = in[2] & 0xFF;
        int typesize = Math.max(1, in[3] & 0xFF);
        long nbytes = b.getInt(4) & 0xFFFFFFFFL;
        long blocksize = b.getInt(8) & 0xFFFFFFFFL;
        long cbytes = b.getInt(12) & 0xFFFFFFFFL;
        if (version == 0 || version > 4) throw new HdfFilterException("Blosc format version " + version + " is not Blosc 1 (1..4)");
        if (cbytes > in.length) throw new HdfFilterException("Blosc chunk says " + cbytes + " compressed bytes, it has " + in.length);
        if (nbytes > Integer.MAX_VALUE - 16) throw new HdfFilterException("Blosc chunk of " + nbytes + " bytes is too large");
        byte[] out = new byte[(int) nbytes];
        if ((flags & FLAG_MEMCPYED) != 0) {
            if (16 + nbytes > in.length) throw new HdfFilterException("stored Blosc chunk of " + nbytes + " bytes has only " + (in.length - 16));
            System.arraycopy(in, 16, out, 0, (int) nbytes);
            return out;
        }
        if ((flags & FLAG_BITSHUFFLE) != 0) throw new HdfFilterException("Blosc bit shuffle is not supported (byte shuffle and none are)");
        if (nbytes == 0) return out;
        if (blocksize == 0 || blocksize > nbytes && nbytes > 0 && blocksize > Integer.MAX_VALUE) {
            throw new HdfFilterException("Blosc block size " + blocksize + " is impossible");
        }
        int compressor = flags >>> 5;
        long nblocksL = (nbytes + blocksize - 1) / blocksize;
        if (16 + 4 * nblocksL > in.length) throw new HdfFilterException("Blosc chunk ends inside its " + nblocksL + " block offsets");
        int nblocks = (int) nblocksL;
        boolean split = (flags & FLAG_DONT_SPLIT) == 0;
        byte[] tmp = new byte[(int) Math.min(blocksize, nbytes)];
        for (int k = 0; k < nblocks; k++) {
            int start = b.getInt(16 + 4 * k);
            int bsize = (int) Math.min(blocksize, nbytes - (long) k * blocksize);
            boolean leftover = bsize < blocksize;
            int nsplits = split && !leftover && typesize <= 16 ? typesize : 1;
            if (bsize % nsplits != 0) nsplits = 1;
            int neblock = bsize / nsplits;
            boolean shuffle = (flags & FLAG_SHUFFLE) != 0 && typesize > 1;
            byte[] dst = shuffle ? tmp : out;
            int dp = shuffle ? 0 : (int) ((long) k * blocksize);
            int sp = start;
            for (int s = 0; s < nsplits; s++) {
                if (sp < 16 || sp + 4 > in.length) throw new HdfFilterException("Blosc block " + k + " starts outside the chunk (" + sp + ")");
                int csize = b.getInt(sp);
                sp += 4;
                if (csize < 0 || csize > in.length - sp) throw new HdfFilterException("Blosc block " + k + ": a split of " + csize + " bytes runs past the chunk");
                if (csize == neblock) {
                    System.arraycopy(in, sp, dst, dp, neblock);
                } else {
                    int got = inflate(compressor, in, sp, csize, dst, dp, neblock);
                    if (got != neblock) throw new HdfFilterException("Blosc block " + k + ": a split decodes to " + got + " bytes, expected " + neblock);
                }
                sp += csize;
                dp += neblock;
            }
            if (shuffle) unshuffle(tmp, bsize, typesize, out, (int) ((long) k * blocksize));
        }
        return out;
    }

    /** Byte shuffle stores byte j of every element together; the bytes past whole elements are stored as-is. */
    private static void unshuffle(byte[] src, int n, int typesize, byte[] out, int at) {
        int elems = n / typesize;
        for (int j = 0; j < typesize; j++) {
            int base = j * elems;
            for (int i = 0; i < elems; i++) out[at + i * typesize + j] = src[base + i];
        }
        int rest = elems * typesize;
        System.arraycopy(src, rest, out, at + rest, n - rest);
    }

    private static int inflate(int compressor, byte[] src, int sp, int n, byte[] dst, int dp, int want) {
        switch (compressor) {
            case 4 -> {
                long r = Zstd.decompressByteArray(dst, dp, want, src, sp, n);
                if (Zstd.isError(r)) throw new HdfFilterException("Blosc zstd split does not decode: " + Zstd.getErrorName(r));
                return (int) r;
            }
            case 1 -> {
                try {
                    return LZ4.decompress(src, sp, n, dst, dp, want);
                } catch (LZ4Exception e) {
                    throw new HdfFilterException("Blosc lz4 split does not decode: " + e.getMessage(), e);
                }
            }
            case 3 -> {
                Inflater inf = new Inflater();
                try {
                    inf.setInput(src, sp, n);
                    return inf.inflate(dst, dp, want);
                } catch (DataFormatException e) {
                    throw new HdfFilterException("Blosc zlib split does not decode: " + e.getMessage(), e);
                } finally {
                    inf.end();
                }
            }
            default -> throw new HdfFilterException("Blosc compressor " + compressor + " ("
                    + (compressor == 0 ? "BloscLZ" : compressor == 2 ? "snappy" : "unknown") + ") is not supported (zstd, lz4 and zlib are)");
        }
    }
}
