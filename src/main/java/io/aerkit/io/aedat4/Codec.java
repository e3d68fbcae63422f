package io.aerkit.io.aedat4;

import com.github.luben.zstd.Zstd;
import com.github.luben.zstd.ZstdCompressCtx;
import com.github.luben.zstd.ZstdDecompressCtx;
import com.github.luben.zstd.ZstdException;

/**
 * Packet (de)compression for one file: every AEDAT 4.0 packet, and the data table, is one complete
 * LZ4 or ZSTD frame. Output goes into a reused buffer. Not thread-safe.
 */
final class Codec implements AutoCloseable {
    /**
     * Largest packet accepted, compressed or not (64 MiB: DV's largest packets, colour frames, are
     * a few MiB): bounds memory whatever a corrupt size field claims.
     */
    static final int MAX_PACKET_BYTES = 64 << 20;

    /** A packet that does not decompress; the message says why. */
    static final class DecodeException extends Exception {
        final int at;

        DecodeException(int at, String msg, Throwable cause) {
            super(msg, cause);
            this.at = at;
        }
    }

    final Compression compression;
    private final GrowableBytes out = new GrowableBytes(1 << 16);
    private Lz4FrameEncoder lz4Encoder;
    private ZstdDecompressCtx zstdIn;
    private ZstdCompressCtx zstdOut;

    Codec(Compression compression) { this.compression = compression; }

    /** The buffer holding the last result. */
    GrowableBytes output() { return out; }

    /** Decompresses one frame; returns the length of the result in {@link #output()}. */
    int decompress(byte[] src, int off, int len) throws DecodeException { return decompress(src, off, len, out); }

    /** Decompresses one frame into {@code out} from 0; returns the length of the result. */
    int decompress(byte[] src, int off, int len, GrowableBytes out) throws DecodeException {
        if (compression.isLz4()) {
            try {
                return Lz4FrameDecoder.decode(src, off, len, MAX_PACKET_BYTES, out);
            } catch (Lz4FrameDecoder.Lz4FormatException e) {
                throw new DecodeException(e.at, e.getMessage(), null);
            }
        }
        if (compression.isZstd()) return unzstd(src, off, len, out);
        throw new IllegalStateException("decompress with " + compression);
    }

    /**
     * Decompresses what can be decompressed of a frame the file ends inside, into {@code out} from
     * 0, and returns its length: for LZ4 the output of its whole blocks (each block is complete or
     * not there), for ZSTD what the frame's complete blocks gave before its input ran out. 0 when
     * not even that much is readable (a frame header cut, a block that does not decode).
     */
    int decompressCut(byte[] src, int off, int len, GrowableBytes out) {
        if (compression.isLz4()) {
            try {
                return Lz4FrameDecoder.decode(src, off, len, MAX_PACKET_BYTES, out);
            } catch (Lz4FrameDecoder.Lz4FormatException e) {
                return e.produced;
            }
        }
        if (!compression.isZstd()) throw new IllegalStateException("decompress with " + compression);
        int n = 0;
        try (com.github.luben.zstd.ZstdInputStreamNoFinalizer in = new com.github.luben.zstd.ZstdInputStreamNoFinalizer(
                new java.io.ByteArrayInputStream(src, off, len))) {
            while (n < MAX_PACKET_BYTES) {
                out.ensure(Math.min(MAX_PACKET_BYTES, n + (1 << 16)));
                int r = in.read(out.array(), n, Math.min(out.array().length, MAX_PACKET_BYTES) - n);
                if (r < 0) break;
                n += r;
            }
        } catch (java.io.IOException | RuntimeException e) {
            // the input ended inside a block (or the frame is damaged): what came out before stays
        }
        return n;
    }

    private int unzstd(byte[] src, int off, int len, GrowableBytes out) throws DecodeException {
        if (zstdIn == null) zstdIn = new ZstdDecompressCtx();
        long declared;
        try {
            declared = len >= 4 ? Zstd.getFrameContentSize(src, off, len) : -2;
        } catch (ZstdException e) {
            declared = -2;
        }
        if (declared == -2 || declared < -2) throw new DecodeException(0, "not a ZSTD frame (bad magic or frame header)", null);
        if (declared > MAX_PACKET_BYTES) throw new DecodeException(0, "ZSTD frame declares " + declared + " bytes, over the limit of " + MAX_PACKET_BYTES, null);
        // the content size is optional in a ZSTD frame and may be corrupt: start from a guess tied to
        // the compressed size and grow only when the data really decodes further
        long limit = declared >= 0 ? declared : MAX_PACKET_BYTES;
        int cap = (int) Math.min(limit, Math.max(1 << 16, len * 16L));
        while (true) {
            out.ensure(Math.max(cap, 1));
            try {
                int n = zstdIn.decompressByteArray(out.array(), 0, cap, src, off, len);
                if (declared >= 0 && n != declared) throw new DecodeException(0, "ZSTD frame declares " + declared + " bytes but decodes to " + n, null);
                return n;
            } catch (ZstdException e) {
                zstdIn.reset();
                boolean tooSmall = e.getErrorCode() == Zstd.errDstSizeTooSmall();
                if (!tooSmall || cap >= limit) {
                    throw new DecodeException(0, "ZSTD frame does not decode: " + e.getMessage(), e);
                }
                cap = (int) Math.min(limit, cap * 4L);
            }
        }
    }

    /** Compresses {@code src[off, off+len)} into one frame; returns its length in {@link #output()}. */
    int compress(byte[] src, int off, int len) {
        switch (compression) {
            case LZ4, LZ4_HIGH -> {
                if (lz4Encoder == null) lz4Encoder = new Lz4FrameEncoder(compression == Compression.LZ4_HIGH);
                return lz4Encoder.encode(src, off, len, out);
            }
            case ZSTD, ZSTD_HIGH -> {
                if (zstdOut == null) {
                    zstdOut = new ZstdCompressCtx();
                    zstdOut.setLevel(compression == Compression.ZSTD_HIGH ? 19 : 3);
                    zstdOut.setContentSize(true);
                }
                int bound = (int) Zstd.compressBound(len);
                out.ensure(bound);
                return zstdOut.compressByteArray(out.array(), 0, bound, src, off, len);
            }
            default -> throw new IllegalStateException("compress with " + compression);
        }
    }

    @Override
    public void close() {
        if (zstdIn != null) zstdIn.close();
        if (zstdOut != null) zstdOut.close();
    }
}
