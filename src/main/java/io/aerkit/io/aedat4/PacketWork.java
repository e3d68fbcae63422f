package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;

/**
 * One thread's means of reading, decompressing and decoding packets: its own view of the file
 * ({@link FileBytes}, from a mapping where the JVM allows), codec and buffers. Each lane thread has
 * one, and the reader's thread one of its own. Not thread-safe.
 */
final class PacketWork implements AutoCloseable {
    private final Path path;
    private final FileChannel channel;
    private final Compression compression;
    private final PacketLayout layout;
    private final boolean mapped;
    private final FileBytes src;
    private final Codec codec;
    private final GrowableBytes raw = new GrowableBytes(1 << 16);
    private final GrowableBytes unpacked = new GrowableBytes(1 << 16);

    /** A header the data table gave is not the one in the file. */
    static final class KnownHeaderMismatch extends Exception {
        KnownHeaderMismatch() { super(null, null, false, false); }
    }

    /** {@code mapped}: copy from a mapping of the file where the JVM allows (else positional reads). */
    PacketWork(Path path, FileChannel channel, Compression compression, PacketLayout layout, boolean mapped) {
        this.path = path;
        this.channel = channel;
        this.compression = compression;
        this.layout = layout;
        this.mapped = mapped;
        src = new FileBytes(path, channel, layout.packetsEnd(), mapped);
        codec = new Codec(compression);
    }

    /**
     * Decodes the claimed packets of {@code part} into it; damage ends the part there (in
     * {@link Part#error}), a known header that disagrees with the file sets {@link Part#resumeAt},
     * and a fault of the mapping makes the whole part unusable ({@link MappingFaults}).
     */
    void decode(Part part) {
        int i = 0;
        Throwable failure = null;
        try {
            for (; i < part.count; i++) {
                decode(part.batch, part.decoder, part.drops, part.offsets[i], part.streams[i], part.sizes[i], part.declared(i), part.unchecked[i]);
                part.packets++;
            }
        } catch (KnownHeaderMismatch e) {
            // what the claim read after this packet (even damage) followed the wrong header
            part.resumeAt = part.offsets[i];
            part.error = null;
            part.end = false;
        } catch (IOException | RuntimeException | Error e) {
            // Errors too (e.g. out of memory): the reader rethrows them rather than wait for this lane
            failure = e;
        }
        // whatever ended the loop, the copies made so far (packet i included) may have faulted
        if (part.count > 0) {
            int last = Math.min(i, part.count - 1);
            try {
                MappingFaults.checkNotShrunk(channel, mapped, part.endOf(last));
            } catch (IOException e) {
                if (failure == null) failure = e;
            } catch (InternalError e) {
                failure = e;
            }
        }
        if (failure instanceof InternalError e) {
            // a fault in a mapping: the file shrank while it was read; which packet faulted is not
            // known (FileBytes.surfaceFaults), so none of the part is used
            part.packets = 0;
            part.resumeAt = -1;
            failure = MappingFaults.changed(path, part, e);
        }
        if (failure != null) {
            part.error = failure;
            part.end = false;
        }
    }

    /**
     * Decodes the complete packets of {@code part} again with {@code decoder} (the consumer's, in
     * sequence), appending to {@code into}; packets of skipped streams are counted into
     * {@code drops} (the decoder counts its own drops where it was made to).
     */
    void redecode(Part part, PacketDecoder decoder, Batch into, DropCounts drops) throws IOException {
        try {
            try {
                // these packets were decoded (and their headers checked) once already
                for (int i = 0; i < part.packets; i++) {
                    decode(into, decoder, drops, part.offsets[i], part.streams[i], part.sizes[i], part.declared(i), false);
                }
            } finally {
                // however the loop ended, its copies may have faulted
                MappingFaults.checkNotShrunk(channel, mapped, part.packets > 0 ? part.endOf(part.packets - 1) : 0);
            }
        } catch (KnownHeaderMismatch e) {
            throw new AssertionError("no header is checked when decoding again", e);
        } catch (InternalError e) {
            throw MappingFaults.changed(path, part, e);
        }
    }

    /**
     * Decodes the packet at {@code at} (header included) into {@code into}; with {@code check},
     * first checks that the header in the file is {@code streamId, size}.
     */
    private void decode(Batch into, PacketDecoder decoder, DropCounts drops, long at, int streamId, int size, int declared, boolean check)
            throws IOException, KnownHeaderMismatch {
        // through the mapping, in the page the payload's copy faults in anyway
        if (check && src.header(at, false) != (((long) streamId << 32) | (size & 0xFFFFFFFFL))) throw new KnownHeaderMismatch();
        int kind = layout.kind(streamId);
        if (kind < 0) {
            drops.increment(layout.skippedReason(streamId));
            return;
        }
        src.read(at + 8, size, raw);
        if (declared != size) {
            CutPacket.decode(raw, size, declared, codec, unpacked, decoder, into.events());
            return;
        }
        try {
            decoder.packet(kind, codec, raw, size, unpacked, into);
        } catch (Codec.DecodeException e) {
            throw new RecordingFormatException(path, at + 8 + e.at, "undecodable " + compression + " packet of "
                    + size + " bytes at byte " + at + ": " + e.getMessage());
        } catch (FbException e) {
            throw corrupt(at, e.at, e.getMessage(), null);
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            // kept as the cause: the fuzz tests check that only flatbuffers-java threw it
            throw corrupt(at, 0, "offset outside the packet (" + e.getMessage() + ")", e);
        }
    }

    private RecordingFormatException corrupt(long at, int inner, String msg, Throwable cause) {
        boolean plain = compression == Compression.NONE;
        String where = plain ? "" : " (offset " + inner + " after decompression)";
        return new RecordingFormatException(path, plain ? at + 8 + inner : at, "corrupt packet FlatBuffer at byte " + at + where + ": " + msg, cause);
    }

    @Override
    public void close() {
        src.close();
        codec.close();
    }
}
