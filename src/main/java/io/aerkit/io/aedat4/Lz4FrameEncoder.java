package io.aerkit.io.aedat4;

import net.jpountz.lz4.LZ4Compressor;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.xxhash.XXHashFactory;

/**
 * Writes one LZ4 frame (independent 64 KiB blocks, no checksums besides the header's) with
 * lz4-java's block compressors. Written here rather than with lz4-java's frame stream to produce a
 * whole frame into a reused array with no stream objects per packet; every LZ4 frame decoder
 * (liblz4's LZ4F, used by DV and dv-processing, and ours) reads it.
 */
final class Lz4FrameEncoder {
    private static final int BLOCK = 1 << 16;
    private static final int FLG = 0x60; // version 01, block independence
    private static final int BD = 0x40; // 64 KiB maximum block size
    private final LZ4Compressor compressor;

    Lz4FrameEncoder(boolean high) {
        LZ4Factory f = LZ4Factory.fastestInstance();
        compressor = high ? f.highCompressor(9) : f.fastCompressor();
    }

    /** Upper bound of the frame size for {@code len} input bytes. */
    int maxFrameLength(int len) {
        int blocks = Math.max(1, (len + BLOCK - 1) / BLOCK);
        return 7 + 4 + blocks * (4 + compressor.maxCompressedLength(BLOCK));
    }

    /** Encodes {@code src[off, off+len)} into {@code out} from 0; returns the frame length. */
    int encode(byte[] src, int off, int len, GrowableBytes out) {
        out.ensure(maxFrameLength(len));
        byte[] d = out.array();
        int p = 0;
        putLe32(d, p, Lz4FrameDecoder.MAGIC);
        d[4] = (byte) FLG;
        d[5] = (byte) BD;
        d[6] = (byte) ((XXHashFactory.fastestInstance().hash32().hash(d, 4, 2, 0) >>> 8) & 0xFF);
        p = 7;
        for (int s = off, end = off + len; s < end; s += BLOCK) {
            int n = Math.min(BLOCK, end - s);
            int c = compressor.compress(src, s, n, d, p + 4, d.length - p - 4);
            if (c >= n) {
                putLe32(d, p, n | 0x80000000);
                System.arraycopy(src, s, d, p + 4, n);
                p += 4 + n;
            } else {
                putLe32(d, p, c);
                p += 4 + c;
            }
        }
        putLe32(d, p, 0);
        return p + 4;
    }

    static void putLe32(byte[] b, int i, int v) {
        b[i] = (byte) v;
        b[i + 1] = (byte) (v >>> 8);
        b[i + 2] = (byte) (v >>> 16);
        b[i + 3] = (byte) (v >>> 24);
    }
}
