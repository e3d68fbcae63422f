package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;

import java.util.Arrays;

/**
 * Consecutive packets of the file, claimed by one lane ({@link PacketClaims}) and decoded by it
 * ({@link PacketWork}): what travels from a lane to the reader. A part is reused; the
 * {@link PartPool} holds the free ones.
 */
final class Part {
    final Batch batch;
    final DropCounts drops = new DropCounts();
    /** Position of the part in the file's sequence of parts. */
    long index;
    /** The part's packets: header offset, stream and size; the first {@code packets} are decoded. */
    long[] offsets = new long[32];
    int[] streams = new int[32];
    int[] sizes = new int[32];
    /** Whether the header of each packet came from the known headers and is still to be checked. */
    boolean[] unchecked = new boolean[32];
    /** Where a known header disagreed with the file: decoding goes on from there reading headers; -1 if none. */
    long resumeAt;
    /**
     * The size the last packet declares when the file ends inside it (its {@link #sizes} entry is
     * what is left of it), else -1: see {@link CutPacket}.
     */
    int cutDeclared = -1;
    /** Packets claimed. */
    int count;
    /** Packets decoded (the first ones of those claimed). */
    int packets;
    /** The packets end after this part. */
    boolean end;
    /** Damage met after the complete packets of the part (or an Error of the lane, rethrown by the reader). */
    Throwable error;
    /** The decoder of this part, which decodes it from a fresh state (the consumer reads its state). */
    final PacketDecoder decoder;

    Part(PacketLayout layout, int capacity) {
        decoder = layout.newDecoder(drops);
        batch = new Batch(new EventPacket(capacity));
    }

    /** Empties the part to become part {@code index}, decoding from a fresh state that skips elements before {@code skipBeforeUs}. */
    void reset(long index, long skipBeforeUs) {
        decoder.restart(skipBeforeUs);
        batch.clear();
        drops.clear();
        this.index = index;
        count = packets = 0;
        end = false;
        error = null;
        resumeAt = -1;
        cutDeclared = -1;
    }

    /** Appends a packet; {@code known}: its header came from the data table and is still to be checked. */
    void add(long at, int streamId, int size, boolean known) {
        if (count == offsets.length) {
            offsets = Arrays.copyOf(offsets, count * 2);
            streams = Arrays.copyOf(streams, count * 2);
            sizes = Arrays.copyOf(sizes, count * 2);
            unchecked = Arrays.copyOf(unchecked, count * 2);
        }
        offsets[count] = at;
        streams[count] = streamId;
        unchecked[count] = known;
        sizes[count++] = size;
    }

    /** The size packet {@code i} declares: its size, unless the file ends inside it. */
    int declared(int i) {
        return i == count - 1 && cutDeclared >= 0 ? cutDeclared : sizes[i];
    }

    /** File offset just after packet {@code i}, header and stored payload. */
    long endOf(int i) {
        return offsets[i] + 8 + sizes[i];
    }
}
