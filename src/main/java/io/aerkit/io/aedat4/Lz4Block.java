package io.aerkit.io.aedat4;

import io.aerkit.io.aedat4.Lz4FrameDecoder.Lz4FormatException;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * The LZ4 block decoder: sequences of (token, literals, 16-bit offset, match). Every read and
 * write is bounds-checked, so a corrupt block fails with an exception instead of reading or
 * writing outside the arrays. Matches may reach back to {@code historyStart} in the output (0 for
 * linked blocks: anywhere earlier in the frame).
 */
final class Lz4Block {
    /** Bytes the output array must have past the decode limit, for the 8-byte copies. */
    static final int SLACK = 32;
    private static final VarHandle LONG = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);

    private Lz4Block() { }

    /**
     * Decodes {@code src[sp, sEnd)} into {@code dst} from {@code dp}, never past {@code dEnd};
     * returns the new output position. {@code frameOff} only shifts error offsets to the frame.
     */
    static int decode(byte[] src, int sp, int sEnd, byte[] dst, int dp, int dEnd, int historyStart, int frameOff)
            throws Lz4FormatException {
        if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "empty LZ4 block");
        while (true) {
            // fast path for the usual sequence, far from both ends: at most 14 literals and a match
            // of at most 16 bytes from at least 8 back; one bounds test covers all its reads and writes
            while (sEnd - sp > 32 && dEnd - dp > 48 && dst.length - dp > 48) {
                int token = src[sp] & 0xFF;
                int lit = token >>> 4;
                int len = (token & 15) + 4;
                if (lit == 15 || len > 16) break;
                int offset = (src[sp + 1 + lit] & 0xFF) | (src[sp + 2 + lit] & 0xFF) << 8;
                int m = dp + lit - offset;
                if (offset < 8 || m < historyStart) break;
                LONG.set(dst, dp, (long) LONG.get(src, sp + 1));
                LONG.set(dst, dp + 8, (long) LONG.get(src, sp + 9));
                sp += 3 + lit;
                dp += lit;
                LONG.set(dst, dp, (long) LONG.get(dst, m));
                LONG.set(dst, dp + 8, (long) LONG.get(dst, m + 8));
                dp += len;
            }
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
            if (lit <= 16 && src.length - sp >= 16 && dst.length - dp >= 16) {
                // short runs dominate event data: two fixed 8-byte copies beat a sized arraycopy call
                // (bytes written past the run are overwritten by what follows, within the slack)
                LONG.set(dst, dp, (long) LONG.get(src, sp));
                LONG.set(dst, dp + 8, (long) LONG.get(src, sp + 8));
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
            if (len <= 16 && offset >= 8 && dst.length - dp >= 16) {
                // with offset >= 8 each 8-byte read lies in output already written
                LONG.set(dst, dp, (long) LONG.get(dst, m));
                LONG.set(dst, dp + 8, (long) LONG.get(dst, m + 8));
            } else if (offset >= len) {
                System.arraycopy(dst, m, dst, dp, len);
            } else {
                // overlapping match: the pattern of period `offset` repeats; each copy doubles the run
                int e = dp + len;
                for (int d = dp; d < e; ) {
                    int c = Math.min(e - d, d - m);
                    System.arraycopy(dst, m, dst, d, c);
                    d += c;
                }
            }
            dp += len;
            if (sp >= sEnd) throw new Lz4FormatException(sp - frameOff, "LZ4 block ends after a match (the last sequence must be literals)");
        }
    }
}
