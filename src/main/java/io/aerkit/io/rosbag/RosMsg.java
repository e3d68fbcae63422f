package io.aerkit.io.rosbag;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

/**
 * A cursor over one serialised ROS message: ROS 1's packed little-endian layout, or ROS 2's CDR
 * (a 4-byte encapsulation header, then each primitive aligned to its size from the end of that
 * header). Reading past the message's end throws {@link TooShort} (a message cut short or lying about
 * a length), which the readers turn into a format error naming the message.
 */
final class RosMsg {
    /** The message ends before a field it declares. */
    static final class TooShort extends Exception {
        TooShort(String what) { super(what, null, false, false); }
    }

    private ByteBuffer buf;
    private int origin;
    private int pos;
    private int end;
    private boolean cdr;

    /** Points the cursor at {@code len} bytes of {@code b} from absolute index {@code off}. */
    RosMsg reset(ByteBuffer b, int off, int len, boolean cdrEncoded) throws TooShort {
        buf = b.order() == ByteOrder.LITTLE_ENDIAN ? b : b.duplicate().order(ByteOrder.LITTLE_ENDIAN);
        pos = off;
        end = off + len;
        cdr = cdrEncoded;
        origin = off;
        if (cdr) {
            need(4, "the CDR encapsulation header");
            int kind = buf.get(off + 1);
            if (buf.get(off) != 0 || kind != 1) {
                throw new TooShort("CDR encapsulation " + (buf.get(off) & 0xFF) + "," + (kind & 0xFF)
                        + " is not little-endian CDR (0,1), the only one aerkit reads");
            }
            origin = off + 4;
            pos = origin;
        }
        return this;
    }

    ByteBuffer buffer() { return buf; }
    int position() { return pos; }
    int remaining() { return end - pos; }
    boolean cdr() { return cdr; }

    void position(int p) { pos = p; }

    /** Aligns to {@code n} bytes (CDR only). */
    void align(int n) {
        if (cdr) pos = origin + ((pos - origin + n - 1) & -n);
    }

    void need(int n, String what) throws TooShort {
        if (n < 0 || end - pos < n) throw new TooShort("the message ends inside " + what);
    }

    int u8(String what) throws TooShort {
        need(1, what);
        return buf.get(pos++) & 0xFF;
    }

    int u16(String what) throws TooShort {
        align(2);
        need(2, what);
        int v = buf.getShort(pos) & 0xFFFF;
        pos += 2;
        return v;
    }

    /** A uint32 (as a long, so that no value is negative). */
    long u32(String what) throws TooShort {
        align(4);
        need(4, what);
        long v = buf.getInt(pos) & 0xFFFFFFFFL;
        pos += 4;
        return v;
    }

    int i32(String what) throws TooShort {
        align(4);
        need(4, what);
        int v = buf.getInt(pos);
        pos += 4;
        return v;
    }

    long u64(String what) throws TooShort {
        align(8);
        need(8, what);
        long v = buf.getLong(pos);
        pos += 8;
        return v;
    }

    double f64(String what) throws TooShort {
        align(8);
        need(8, what);
        double v = buf.getDouble(pos);
        pos += 8;
        return v;
    }

    void skipF64(int n, String what) throws TooShort {
        align(8);
        need(8 * n, what);
        pos += 8 * n;
    }

    /** A length of a sequence or string, checked against what is left (each element at least {@code elemBytes}). */
    int length(int elemBytes, String what) throws TooShort {
        long n = u32("the length of " + what);
        if (n * Math.max(1, elemBytes) > end - pos) {
            throw new TooShort(what + " says " + n + " elements, more than the " + (end - pos) + " bytes left in the message");
        }
        return (int) n;
    }

    String string(String what) throws TooShort {
        int n = length(1, what);
        int len = n;
        if (cdr && len > 0 && buf.get(pos + len - 1) == 0) len--;   // CDR strings carry their NUL
        byte[] b = new byte[len];
        buf.get(pos, b);
        pos += n;
        return new String(b, StandardCharsets.UTF_8);
    }

    /** builtin time: ROS 1 uint32 sec + uint32 nsec, ROS 2 int32 sec + uint32 nanosec; in µs. */
    long timeUs(String what) throws TooShort {
        long sec = cdr ? i32(what) : u32(what);
        long nsec = u32(what);
        return sec * 1_000_000L + Math.floorDiv(nsec, 1000L);
    }

    /** std_msgs/Header: ROS 1 has a seq before the stamp; both end with the frame_id. Returns the stamp in µs. */
    long header() throws TooShort {
        if (!cdr) u32("the header's seq");
        long t = timeUs("the header's stamp");
        int n = length(1, "the header's frame_id");
        pos += n;
        return t;
    }
}
