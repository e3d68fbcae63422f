package io.aerkit.io.aedat4;

import io.aerkit.event.EventPacket;

import java.nio.ByteBuffer;

/**
 * A packet the file ends inside (a truncated recording). When it is an event packet, its complete
 * events may still be there: the claim takes what is left of it as the part's last packet
 * ({@link Part#cutDeclared} keeps the size it declares), those events are decoded, and then the
 * part carries the truncation error. Uncompressed, they are the events whose 16 bytes are all in
 * the file; compressed, those in the output of the frame's complete blocks (LZ4 blocks of at most
 * 64 KiB or 4 MiB, ZSTD blocks of at most 128 KiB). Any other cut packet is only the error.
 */
final class CutPacket {
    private CutPacket() { }

    /**
     * Whether a packet declaring {@code size} bytes of which only {@code left} are in the file may
     * have events to decode: an event packet ({@code kind} 0) of a possible size.
     */
    static boolean hasEvents(int size, long left, int kind) {
        return size > left && size <= Codec.MAX_PACKET_BYTES && left > 0 && kind == 0;
    }

    /**
     * Decodes the complete events in the first {@code size} bytes of {@code raw}, of a packet
     * declaring {@code declared} (decompressing what can be of them into {@code unpacked} first).
     */
    static void decode(GrowableBytes raw, int size, int declared, Codec codec, GrowableBytes unpacked, PacketDecoder decoder, EventPacket into) {
        if (codec.compression == Compression.NONE) {
            ByteBuffer b = raw.buffer();
            b.limit(size);
            decoder.eventsOfCutPacket(b, size, declared, into);
            return;
        }
        int n = codec.decompressCut(raw.array(), 0, size, unpacked);
        ByteBuffer b = unpacked.buffer();
        b.limit(n);
        // the whole packet's decompressed size is unknown: the FlatBuffer's own size prefix is only bounded
        decoder.eventsOfCutPacket(b, n, Codec.MAX_PACKET_BYTES + 4, into);
    }
}
