package io.aerkit.io.aedat4;

/**
 * The LZ4 frame decoder of the AEDAT 4.0 reader (linked or independent blocks, checksums checked)
 * for other readers: ROS 1 bags' lz4 chunks are LZ4 frames with linked blocks too.
 */
public final class Lz4Frames {
    private final GrowableBytes out = new GrowableBytes(1 << 16);

    /** A frame that does not decode: {@link #produced} whole-block bytes came out before the problem at {@link #at}. */
    public static final class BadFrame extends Exception {
        public final int at;
        public final int produced;

        BadFrame(int at, int produced, String msg) {
            super(msg);
            this.at = at;
            this.produced = produced;
        }
    }

    /** Decodes the frame in {@code src[off, off+len)}, at most {@code max} bytes; returns the length of {@link #output()}. */
    public int decode(byte[] src, int off, int len, int max) throws BadFrame {
        try {
            return Lz4FrameDecoder.decode(src, off, len, max, out);
        } catch (Lz4FrameDecoder.Lz4FormatException e) {
            throw new BadFrame(e.at, e.produced, e.getMessage());
        }
    }

    /** The decoded bytes (from index 0); the array is reused by the next call. */
    public byte[] output() { return out.array(); }
}
