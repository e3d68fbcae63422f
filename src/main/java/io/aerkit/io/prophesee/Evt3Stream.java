package io.aerkit.io.prophesee;

import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.TriggerPacket;

import java.nio.ByteBuffer;

/**
 * EVT 3.0 words that arrive in pieces (the {@code evt3} EventPacket messages of the ROS drivers,
 * cut anywhere, even inside a word or a vector): the same decoder as the .raw reader, its state
 * carried from piece to piece, and an odd trailing byte kept for the next piece.
 */
public final class Evt3Stream {
    private final Evt3Decoder decoder = new Evt3Decoder();
    private final byte[] carry = new byte[2];
    private boolean carrying;
    private long clamped;

    public Evt3Stream(int width, int height) {
        decoder.setBounds(width, height);
    }

    /** Decodes {@code len} bytes of {@code buf} from absolute index {@code off}, appending events and triggers. */
    public void decode(ByteBuffer buf, int off, int len, EventPacket out, TriggerPacket triggers) {
        if (len <= 0) return;
        if (carrying) {
            carry[1] = buf.get(off);
            out.ensureCapacity(out.size() + decoder.maxEventsPerWord());
            decoder.decode(ByteBuffer.wrap(carry), 0, 2, out, triggers);
            carrying = false;
            off++;
            len--;
        }
        int words = len / 2;
        out.ensureCapacity(out.size() + words * decoder.maxEventsPerWord());
        decoder.decode(buf, off, off + words * 2, out, triggers);
        if ((len & 1) != 0) {
            carry[0] = buf.get(off + len - 1);
            carrying = true;
        }
        clamped += decoder.clamped;
        decoder.clamped = 0;
    }

    /** True when a piece ended inside a word (its first byte is waiting for the next piece). */
    public boolean insideWord() { return carrying; }

    /** Events kept with the previous time because their stored time was earlier. */
    public long clamped() { return clamped; }

    /** Moves the decoder's discard counts into {@code d}. */
    public void flushCounts(DropCounts d) { decoder.flushCounts(d); }
}
