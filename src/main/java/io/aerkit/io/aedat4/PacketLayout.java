package io.aerkit.io.aedat4;

import io.aerkit.event.DropCounts;

/** What the reader tells the {@link PacketLanes} about the file: where packets end, what each stream is. */
interface PacketLayout {
    long packetsEnd();

    boolean hasTable();

    /** 0 events, 1 frames, 2 IMU, 3 triggers, or -1 for a stream that is not decoded. */
    int kind(int streamId);

    /** The drop reason of a packet of a stream that is not decoded. */
    String skippedReason(int streamId);

    /** A decoder of this file's sensor that counts its drops into {@code drops}. */
    PacketDecoder newDecoder(DropCounts drops);

    /**
     * Packet headers known without reading them (the data table's): header offsets, ascending,
     * and {@code streamId << 32 | size} at each; two empty arrays when none.
     */
    long[][] knownHeaders();
}
