package io.aerkit.io.aedat4;

import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.function.BooleanSupplier;

/**
 * The claim protocol: which packets make the next part. Lanes claim parts one at a time under one
 * lock, in file order; a claim reads only packet headers, never payloads, so it is short.
 *
 * <p>Where the file's data table lists a packet, its header is taken from there (no I/O), marked
 * unchecked: the lane checks it against the file when it reads the packet, and the first that
 * disagrees ({@link PacketWork.KnownHeaderMismatch}) sends the claims back to that packet
 * ({@link #resumeFrom}), reading every header from the file from there on. Elsewhere a header is
 * read with a positional read of 8 bytes. A part holds packets of about {@code partBytes} stored
 * bytes (its first packet always belongs to it). A file ending inside a packet ends the claims with
 * the truncation error in the part ({@link CutPacket} for the events still decoded before it).
 */
final class PacketClaims implements AutoCloseable {
    private final Path path;
    private final Compression compression;
    private final PacketLayout layout;
    private final long partBytes;
    /** True once the lanes stop: no more claims. */
    private final BooleanSupplier stopping;
    /** Guards the claim state below. */
    private final Object lock = new Object();
    private long claimIndex;
    private long claimPos;
    private boolean claimedAll;
    private long skipBeforeUs;
    /** Reads the headers while claiming (positional reads; used under the lock only). */
    private final FileBytes src;
    /** The known headers (see {@link PacketLayout#knownHeaders}); used while {@link #useKnown}. */
    private final long[] knownAt;
    private final long[] knownHeader;
    /** Cleared for good once a known header disagrees with the file. */
    private boolean useKnown;
    /** The first known header not before the claim position. */
    private int knownNext;

    PacketClaims(Path path, FileChannel channel, Compression compression, PacketLayout layout, long partBytes, BooleanSupplier stopping) {
        this.path = path;
        this.compression = compression;
        this.layout = layout;
        this.partBytes = partBytes;
        this.stopping = stopping;
        src = new FileBytes(path, channel, layout.packetsEnd(), false);
        long[][] known = layout.knownHeaders();
        knownAt = known[0];
        knownHeader = known[1];
        useKnown = knownAt.length > 0;
    }

    /** Claims start again with part 0 at the packet header at {@code position}, skipping elements before {@code skipBeforeUs}. */
    void restart(long position, long skipBeforeUs) {
        synchronized (lock) {
            claimIndex = 0;
            claimPos = position;
            claimedAll = false;
            knownNext = 0;
            this.skipBeforeUs = skipBeforeUs;
        }
    }

    /**
     * A known header disagreed with the file at {@code position}: the next claim is part
     * {@code index} from there, and every header is read from the file from now on.
     */
    void resumeFrom(long index, long position) {
        synchronized (lock) {
            useKnown = false;
            claimIndex = index;
            claimPos = position;
            claimedAll = false;
        }
    }

    /**
     * Makes {@code part} the next part of the file: the headers of its packets, up to
     * {@code partBytes}, the end of the packets or damage (kept in the part). False when nothing is
     * left to claim or the lanes stop.
     */
    boolean claim(Part part) {
        synchronized (lock) {
            if (claimedAll || stopping.getAsBoolean()) return false;
            long pos = claimPos;
            part.reset(claimIndex++, skipBeforeUs);
            long end = layout.packetsEnd();
            long bytes = 0;
            try {
                while (true) {
                    if (pos >= end) {
                        part.end = true;
                        claimedAll = true;
                        break;
                    }
                    if (end - pos < 8) throw new RecordingFormatException(path, pos, "file ends inside a packet header (" + (end - pos) + " of 8 bytes)");
                    long h = 0;
                    boolean known = false;
                    if (useKnown) {
                        // the data table's header for this position, if it lists one that fits
                        while (knownNext < knownAt.length && knownAt[knownNext] < pos) knownNext++;
                        if (knownNext < knownAt.length && knownAt[knownNext] == pos) {
                            int size = (int) knownHeader[knownNext];
                            known = size >= 0 && size <= Codec.MAX_PACKET_BYTES && size <= end - pos - 8;
                            h = knownHeader[knownNext];
                        }
                    }
                    if (!known) h = src.header(pos, true);
                    int streamId = (int) (h >>> 32);
                    int size = (int) h;
                    long at = pos;
                    long left = end - pos - 8;
                    if (CutPacket.hasEvents(size, left, layout.kind(streamId))) {
                        // its complete events are read (in the next part when this one is full), then the truncation error
                        if (bytes > 0 && bytes + 8 + left > partBytes) break;
                        part.add(pos, streamId, (int) left, false);
                        part.cutDeclared = size;
                        pos = end;
                    }
                    checkSize(at, streamId, size, end);
                    if (bytes > 0 && bytes + 8 + size > partBytes) break; // it starts the next part
                    part.add(pos, streamId, size, known);
                    pos += 8 + size;
                    bytes += 8 + size;
                }
            } catch (IOException | RuntimeException | Error e) {
                // an Error too: the part is claimed, so it must reach the consumer, which rethrows it
                part.error = e;
                claimedAll = true;
            }
            claimPos = pos;
            return true;
        }
    }

    private void checkSize(long at, int streamId, int size, long end) throws RecordingFormatException {
        if (size < 0 || size > Codec.MAX_PACKET_BYTES) {
            throw new RecordingFormatException(path, at + 4, "impossible packet size " + size + (size < 0 ? " (negative)" : "") + " (stream " + streamId + ")");
        }
        if (size > end - at - 8) {
            throw new RecordingFormatException(path, at, "packet of stream " + streamId + " declares " + size
                    + " bytes but only " + (end - at - 8) + " remain" + (layout.hasTable() ? " before the data table" : " in the file")
                    + " (truncated file?)");
        }
    }

    @Override
    public void close() { src.close(); }
}
