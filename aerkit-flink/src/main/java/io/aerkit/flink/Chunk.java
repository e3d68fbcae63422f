package io.aerkit.flink;

/**
 * What the recordings source emits, in time order per recording: a {@link #HEADER} (the sensor and
 * calibration the chain is initialised with), the recording's batches as {@link #BATCH}es (encoded
 * by {@link BatchCodec}), then one {@link #END} (the reader's summary members, or the error that
 * stopped it). A Flink POJO: public fields and a no-argument constructor, so Flink serialises it
 * without Kryo.
 */
public final class Chunk {
    public static final int HEADER = 0;
    public static final int BATCH = 1;
    public static final int END = 2;

    /** The recording's output folder name (its path under the input directory). */
    public String recording;
    /** The key: one of the emitting reader's subtask's key groups (RecordingSource.routeKey). */
    public int route;
    public int kind;
    /** Position in the recording's sequence: the header is 0, the first batch 1. */
    public long seq;
    /** The last event time of a batch (µs, the recording's own clock); the event time Flink sees. */
    public long timeUs;
    /** The encoded header, batch or end. */
    public byte[] data;

    public Chunk() { }

    public Chunk(String recording, int kind, long seq, long timeUs, byte[] data) {
        this.recording = recording;
        this.kind = kind;
        this.seq = seq;
        this.timeUs = timeUs;
        this.data = data;
    }
}
