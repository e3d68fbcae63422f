package io.aerkit.io.aedat4;

import net.jpountz.lz4.LZ4Exception;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4SafeDecompressor;
import net.jpountz.xxhash.XXHash32;
import net.jpountz.xxhash.XXHashFactory;

/**
 * Decodes one LZ4 frame (the LZ4 frame format, v1.6) into one contiguous output buffer.
 *
 * <p>Hand-written because DV, dv-processing and faery write frames with <em>linked</em> blocks
 * (each block may copy from the previous 64 KiB of output), which lz4-java's frame stream refuses
 * and its block decompressors cannot do (they do not allow matches before the block's start).
 * Decoding the whole frame into one array makes a back-reference into an earlier block an
 * ordinary match. Header, block and content checksums are validated when the frame has them.
 *
 * <p>Errors are reported as {@link Lz4FormatException} with the offset inside the frame; the
 * caller adds the file and packet offset. Stateless; the caller owns the output buffer.
 */
final class Lz4FrameDecoder {
    static final int MAGIC = 0x184D2204;
    private static final XXHash32 XXH = XXHashFactory.fastestInstance().hash32();
    private static final LZ4SafeDecompressor SAFE = LZ4Factory.fastestInstance().safeDecompressor();

    /** Thrown for a malformed frame; {@code at} is the offset inside the frame. */
    static final class Lz4FormatException extends Exception {
        final int at;
        /** Output bytes decoded (whole blocks) before the problem. */
        int produced;

        Lz4FormatException(int at, String msg) {
            super(msg);
            this.at = at;
        }
    }

    private Lz4FrameDecoder() { }

    /** Decodes the frame in {@code src[off, off+len)} into {@code out} from 0; returns the decoded length. */
    static int decode(byte[] src, int off, int len, int maxOutput, GrowableBytes out) throws Lz4FormatException {
        int end = off + len;
        if (len < 7) throw new Lz4FormatException(0, "LZ4 frame of " + len + " bytes is shorter than a frame header");
        int magic = le32(src, off);
        if (magic != MAGIC) throw new Lz4FormatException(0, String.format("LZ4 frame magic 0x%08X, expected 0x%08X", magic, MAGIC));
        int flg = src[off + 4] & 0xFF;
        int bd = src[off + 5] & 0xFF;
        if ((flg >>> 6) != 1) throw new Lz4FormatException(4, "LZ4 frame version " + (flg >>> 6) + ", expected 1");
        if ((flg & 0x02) != 0 || (bd & 0x8F) != 0) throw new Lz4FormatException(4, "LZ4 frame descriptor has reserved bits set");
        boolean independent = (flg & 0x20) != 0;
        boolean blockChecksum = (flg & 0x10) != 0;
        boolean hasContentSize = (flg & 0x08) != 0;
        boolean contentChecksum = (flg & 0x04) != 0;
        boolean hasDict = (flg & 0x01) != 0;
        int bmCode = (bd >>> 4) & 7;
        if (bmCode < 4) throw new Lz4FormatException(5, "LZ4 block maximum size code " + bmCode + " is invalid (4..7)");
        int blockMax = 1 << (2 * bmCode + 8);
        int descLen = 2 + (hasContentSize ? 8 : 0) + (hasDict ? 4 : 0);
        if (len < 4 + descLen + 1) throw new Lz4FormatException(4, "LZ4 frame header truncated");
        long contentSize = hasContentSize ? le64(src, off + 6) : -1;
        int hc = src[off + 4 + descLen] & 0xFF;
        int expectHc = (XXH.hash(src, off + 4, descLen, 0) >>> 8) & 0xFF;
        if (hc != expectHc) throw new Lz4FormatException(4 + descLen, "LZ4 frame header checksum mismatch");
        if (hasDict) throw new Lz4FormatException(4, "LZ4 frame needs an external dictionary, which AEDAT 4.0 never uses");
        if (contentSize > maxOutput) throw new Lz4FormatException(6, "LZ4 frame declares " + contentSize + " bytes, over the limit of " + maxOutput);
        // LZ4 expands at most ~255x: never allocate more than that from a declared size
        out.ensure((int) Math.min(contentSize >= 0 ? contentSize : maxOutput, Math.max(len * 4L, 1 << 16)));
        int sp = off + 4 + descLen + 1;
        int dp = 0;
        try {
            while (true) {
                if (end - sp < 4) throw new Lz4FormatException(sp - off, "LZ4 frame ends inside a block header");
                int word = le32(src, sp);
                sp += 4;
                if (word == 0) break;
                boolean stored = word < 0;
                int size = word & 0x7FFFFFFF;
                if (size > blockMax) throw new Lz4FormatException(sp - 4 - off, "LZ4 block of " + size + " bytes exceeds the frame's maximum of " + blockMax);
                if (size > end - sp - (blockChecksum ? 4 : 0)) throw new Lz4FormatException(sp - 4 - off, "LZ4 frame ends inside a block of " + size + " bytes");
                if (blockChecksum && XXH.hash(src, sp, size, 0) != le32(src, sp + size)) {
                    throw new Lz4FormatException(sp - off, "LZ4 block checksum mismatch");
                }
                int room = (int) Math.min((long) dp + blockMax, maxOutput);
                if (stored && size > room - dp) throw new Lz4FormatException(sp - off, "LZ4 frame decodes to more than the limit of " + maxOutput + " bytes");
                out.ensure(room + Lz4Block.SLACK);
                byte[] dst = out.array();
                if (stored) {
                    System.arraycopy(src, sp, dst, dp, size);
                    dp += size;
                } else {
                    dp = independent ? nativeBlock(src, sp, size, dst, dp, room, off) : Lz4Block.decode(src, sp, sp + size, dst, dp, room, 0, off);
                }
                sp += size + (blockChecksum ? 4 : 0);
            }
        } catch (Lz4FormatException e) {
            e.produced = dp;
            throw e;
        }
        if (contentChecksum) {
            if (end - sp < 4) {
                // cut inside the checksum: every byte of the content was decoded, so it stays usable
                Lz4FormatException e = new Lz4FormatException(sp - off, "LZ4 frame ends before its content checksum");
                e.produced = dp;
                throw e;
            }
            if (XXH.hash(out.array(), 0, dp, 0) != le32(src, sp)) throw new Lz4FormatException(sp - off, "LZ4 content checksum mismatch");
        }
        if (contentSize >= 0 && contentSize != dp) {
            throw new Lz4FormatException(6, "LZ4 frame declares " + contentSize + " bytes but decodes to " + dp);
        }
        return dp;
    }

    /**
     * An independent block cannot reach into earlier output, so liblz4 (through lz4-java's safe
     * decompressor) can decode it; it is faster than the Java decoder.
     */
    private static int nativeBlock(byte[] src, int sp, int size, byte[] dst, int dp, int room, int off) throws Lz4FormatException {
        try {
            return dp + SAFE.decompress(src, sp, size, dst, dp, room - dp);
        } catch (LZ4Exception e) {
            throw new Lz4FormatException(sp - off, "LZ4 block does not decode (" + e.getMessage() + ")");
        }
    }

    static int le32(byte[] b, int i) {
        return (b[i] & 0xFF) | (b[i + 1] & 0xFF) << 8 | (b[i + 2] & 0xFF) << 16 | (b[i + 3] & 0xFF) << 24;
    }

    static long le64(byte[] b, int i) {
        return (le32(b, i) & 0xFFFFFFFFL) | ((long) le32(b, i + 4)) << 32;
    }
}
