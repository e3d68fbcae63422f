package io.aerkit.io.aedat4;

import io.aerkit.io.aedat4.Lz4FrameDecoder.Lz4FormatException;

/**
 * The LZ4 block decoder: sequences of (token, literals, 16-bit offset, match). Every read and
 * write is bounds-checked, so a corrupt block fails with an exception instead of reading or
 * writing outside the arrays. Matches may reach back to {@code historyStart} in the output (0 for
 * linked blocks: anywhere earlier in the frame).
 */
final class Lz4Block {
    private Lz4Block() { }

    /**
     * Decodes {@code src[sp, sEnd)} into {@code dst} from {@code dp}, never past {@code dEnd};
     * returns the new output position. {@code frameOff} only shifts error offsets to the frame.
     */
    static int decode(byte[] src, int sp, int sEnd, byte[] dst, int dp, int dEnd, int historyStart, int frameOff)
            throws Lz4FormatException {
        if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "empty LZ4 block");
        while (true) {
            int token = src[sp++] & 0xFF;
            int lit = token >>> 4;
            if (lit == 15) {
                int b;
                do {
                    if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "LZ4 block ends inside a literal length");
                    b = src[sp++] & 0xFF;
                    lit += b;
                } while (b == 255 && lit < Integer.MAX_VALUE / 2);
            }
            if (lit > sEnd - sp) throw new Lz4FormatException(sp - frameOff, "LZ4 literal run of " + lit + " bytes passes the block end");
            if (lit > dEnd - dp) throw new Lz4FormatException(sp - frameOff, "LZ4 block decodes past its maximum size");
            if (lit <= 16 && sEnd - sp >= 16 && dEnd - dp >= 16) {
                // short runs dominate event data: a fixed 16-byte copy is cheaper than a sized one
                System.arraycopy(src, sp, dst, dp, 16);
            } else {
                System.arraycopy(src, sp, dst, dp, lit);
            }
            sp += lit;
            dp += lit;
            if (sp == sEnd) return dp;
            if (sEnd - sp < 2) throw new Lz4FormatException(sp - frameOff, "LZ4 block ends inside a match offset");
            int offset = (src[sp] & 0xFF) | (src[sp + 1] & 0xFF) << 8;
            sp += 2;
            if (offset == 0 || offset > dp - historyStart) {
                throw new Lz4FormatException(sp - 2 - frameOff, "LZ4 match offset " + offset + " points before the start of the data");
            }
            int len = token & 15;
            if (len == 15) {
                int b;
                do {
                    if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "LZ4 block ends inside a match length");
                    b = src[sp++] & 0xFF;
                    len += b;
                } while (b == 255 && len < Integer.MAX_VALUE / 2);
            }
            len += 4;
            if (len > dEnd - dp) throw new Lz4FormatException(sp - frameOff, "LZ4 match decodes past the block's maximum size");
            int m = dp - offset;
            if (offset >= len) {
                System.arraycopy(dst, m, dst, dp, len);
                dp += len;
            } else {
                // overlapping match: the pattern of period `offset` repeats; each copy doubles the run
                int endM = dp + len;
                while (dp < endM) {
                    int c = Math.min(endM - dp, dp - m);
                    System.arraycopy(dst, m, dst, dp, c);
                    dp += c;
                }
            }
            if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "LZ4 block ends after a match (the last sequence must be literals)");
        }
    }
}
