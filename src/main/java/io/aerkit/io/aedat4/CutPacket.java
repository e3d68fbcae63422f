package io.aerkit.io.aedat4;

import io.aerkit.event.EventPacket;

import java.nio.ByteBuffer;

/**
 * A packet the file ends inside (a truncated recording). When it is an uncompressed event packet,
 * its complete events are still there: the claim takes what is left of it as the part's last
 * packet ({@link Part#cutDeclared} keeps the size it declares), those events are decoded, and then
 * the part carries the truncation error. Any other cut packet is only the error.
 */
final class CutPacket {
    private CutPacket() { }

    /**
     * Whether a packet declaring {@code size} bytes of which only {@code left} are in the file has
     * events to decode: an uncompressed event packet ({@code kind} 0) of a possible size.
     */
    static boolean hasEvents(int size, long left, Compression compression, int kind) {
        return size > left && size <= Codec.MAX_PACKET_BYTES && left > 0 && compression == Compression.NONE && kind == 0;
    }

    /** Decodes the complete events in the first {@code size} bytes of {@code raw}, of a packet declaring {@code declared}. */
    static void decode(ByteBuffer raw, int size, int declared, PacketDecoder decoder, EventPacket into) {
        raw.limit(size);
        decoder.eventsOfCutPacket(raw, size, declared, into);
    }
}
