package io.aerkit.io.prophesee;

import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.TriggerPacket;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * The decode step of a Prophesee reader: turns whole words of a (mapped) buffer into events written
 * straight into an {@link EventPacket}'s raw arrays. All state that carries across words (time
 * base, current row, ...) lives in fields, so a chunk can end anywhere on a word boundary and the
 * state can be saved into and restored from a seek index.
 *
 * <p>Discards are counted in plain fields in the loop and moved to a {@link DropCounts} once per
 * chunk, so the hot loop never touches a map.
 */
abstract class WordDecoder {
    static final VarHandle INT_LE = MethodHandles.byteBufferViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    static final VarHandle SHORT_LE = MethodHandles.byteBufferViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);

    /** Sensor bounds; events outside are dropped as "outside_sensor". */
    int width = 1 << 14;
    int height = 1 << 14;

    long outsideSensor;
    long beforeTimeHigh;
    long skippedWords;
    long unknownWords;
    long badPolarity;
    /**
     * Events whose stored time was before the previous event's: they are kept with the previous
     * timestamp, so the stream never goes back in time (what faery and Metavision return).
     */
    long clamped;

    /** Bytes per word (EVT2 4, EVT3 2, DAT the record size). */
    abstract int wordBytes();

    /** Upper bound of events one word can produce. */
    abstract int maxEventsPerWord();

    /**
     * Decodes the words at absolute indices {@code [from, to)} of {@code buf} ({@code to - from} a multiple of {@link #wordBytes()}),
     * appending events to {@code out} (whose capacity the caller made large enough) and triggers.
     */
    abstract void decode(ByteBuffer buf, int from, int to, EventPacket out, TriggerPacket triggers);

    /** Number of longs {@link #save} writes. */
    abstract int stateSize();

    abstract void save(long[] dst, int at);

    abstract void restore(long[] src, int at);

    /** Back to the state at the start of the data. */
    abstract void reset();

    void setBounds(int w, int h) {
        width = w;
        height = h;
    }

    /** Moves the counts gathered since the last call into {@code d}. */
    void flushCounts(DropCounts d) {
        d.add("outside_sensor", outsideSensor);
        d.add("before_time_high", beforeTimeHigh);
        d.add("skipped_words", skippedWords);
        d.add("unknown_words", unknownWords);
        d.add("bad_polarity", badPolarity);
        outsideSensor = beforeTimeHigh = skippedWords = unknownWords = badPolarity = 0;
    }
}
