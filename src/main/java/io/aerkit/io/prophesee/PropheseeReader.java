package io.aerkit.io.prophesee;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;

/**
 * Reader for the Prophesee formats (EVT 2.0, EVT 3.0, DAT): the {@code %} header, then fixed-size
 * words decoded chunk by chunk by a {@link WordDecoder} straight into the pending packet.
 *
 * <p>Timestamps are reported as stored. Files that faery wrote store them relative to the
 * {@code % t0} header value, which {@link #t0Us()} exposes. When the header says nothing about the
 * sensor size, the file is decoded once at open to find it from the largest coordinates (that pass
 * also completes the seek index). Seeking uses checkpoints recorded on the first pass through the
 * file ({@link SeekIndex}); seeking past what was indexed decodes forward, discarding, to build it.
 */
public final class PropheseeReader extends AbstractRecordingReader {
    /** Upper bound of one chunk of words (the chunk also bounds the decoded events). */
    private static final int MAX_CHUNK_BYTES = 1 << 21;
    private static final long CHECKPOINT_SPACING = 1 << 20;

    private final String format;
    private final WordDecoder decoder;
    private final MappedWindow window;
    private final PropheseeHeader header;
    private final long dataStart;
    private final int chunkBytes;
    private final SensorGeometry geometry;
    private final Long t0;
    private final SeekIndex index;
    private long maxTime = Long.MIN_VALUE;
    private long skipBefore = Long.MIN_VALUE;
    private long clamped;

    PropheseeReader(Path path, ReadOptions options, String format, WordDecoder decoder, PropheseeHeader header,
                    long dataStart) throws IOException {
        super(path, options);
        this.format = format;
        this.decoder = decoder;
        this.header = header;
        this.dataStart = dataStart;
        int wb = decoder.wordBytes();
        // a chunk's events must fit in memory whatever the words say: bound words × events per word
        int maxWords = Math.max(1, (1 << 16) / decoder.maxEventsPerWord());
        this.chunkBytes = Math.min(MAX_CHUNK_BYTES / wb, maxWords) * wb;
        this.window = new MappedWindow(path);
        try {
            this.t0 = header.t0(path);
            this.index = new SeekIndex(decoder.stateSize());
            window.seek(dataStart);
            SensorGeometry g = header.geometry(path);
            this.geometry = g != null ? g : scanGeometry();
        } catch (IOException | RuntimeException e) {
            window.close();
            throw e;
        }
        decoder.setBounds(geometry.width(), geometry.height());
    }

    @Override public String format() { return format; }
    @Override public SensorGeometry geometry() { return geometry; }

    /** The header's {@code % t0} (µs) that faery's timestamps are relative to, or null. */
    public Long t0Us() { return t0; }

    /**
     * Events stored with a time before their predecessor's; they were returned with the
     * predecessor's timestamp (the documented policy: time never goes back, nothing is dropped).
     */
    public long timeClamped() { return clamped; }

    @Override
    public DropCounts adjusted() {
        DropCounts d = new DropCounts();
        d.add("time_clamped", clamped);
        return d;
    }

    /** The parsed {@code %} header. */
    public PropheseeHeader header() { return header; }

    /** Decodes the whole file once without bounds to find the sensor size (and complete the index). */
    private SensorGeometry scanGeometry() throws IOException {
        Batch scratch = new Batch(new EventPacket(chunkBytes / decoder.wordBytes() * decoder.maxEventsPerWord()));
        DropCounts ignored = new DropCounts();
        int maxX = 0;
        int maxY = 0;
        try {
            while (decodeChunk(scratch, ignored)) {
                EventPacket ev = scratch.events();
                short[] xs = ev.xs();
                short[] ys = ev.ys();
                for (int i = 0, n = ev.size(); i < n; i++) {
                    maxX = Math.max(maxX, xs[i]);
                    maxY = Math.max(maxY, ys[i]);
                }
                scratch.clear();
            }
        } catch (RecordingFormatException e) {
            // damage is reported when the events are read; the size comes from what precedes it
        }
        rewind(0);
        maxTime = Long.MIN_VALUE;
        return new SensorGeometry(maxX + 1, maxY + 1, header.camera());
    }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        boolean more = decodeChunk(chunk, dropped);
        if (skipBefore != Long.MIN_VALUE && more) dropBeforeSeekTarget(chunk);
        return more;
    }

    /** Decodes one chunk of words; false at the end of the data. */
    private boolean decodeChunk(Batch chunk, DropCounts drops) throws IOException {
        long offset = window.position();
        int wb = decoder.wordBytes();
        ByteBuffer buf = window.buffer();
        // move the mapping only when less than a word is left in it
        if (buf.remaining() < wb) {
            window.require(chunkBytes);
            buf = window.buffer();
        }
        int avail = Math.min(buf.remaining(), chunkBytes);
        avail -= avail % wb;
        if (avail == 0) {
            index.complete = true;
            int left = buf.remaining();
            if (left == 0) return false;
            window.skip(left);
            throw RecordingFormatException.truncated(path, offset, RecordingFormatException.endsInto(left, wb, format + " " + (wb == 8 ? "record" : "word")));
        }
        // a checkpoint per MiB: seeks decode at most that much extra, the index stays ~48 bytes/MiB
        if (index.size() == 0 || offset >= index.lastOffset() + CHECKPOINT_SPACING) {
            int k = index.add(offset, maxTime);
            decoder.save(index.states(), index.stateAt(k));
        }
        EventPacket ev = chunk.events();
        int before = ev.size();
        ev.ensureCapacity(before + avail / wb * decoder.maxEventsPerWord());
        int pos = buf.position();
        decoder.decode(buf, pos, pos + avail, ev, chunk.triggers());
        buf.position(pos + avail);
        if (drops == dropped) clamped += decoder.clamped;
        decoder.clamped = 0;
        decoder.flushCounts(drops);
        long m = maxTime;
        // the decoders never let event time go back, so the chunk's last event holds its maximum
        if (ev.size() > before) m = Math.max(m, ev.timestamps()[ev.size() - 1]);
        TriggerPacket tr = chunk.triggers();
        for (int i = 0; i < tr.size(); i++) m = Math.max(m, tr.t(i));
        maxTime = m;
        return true;
    }

    /** After a seek: removes the events and triggers before the target from the first chunks. */
    private void dropBeforeSeekTarget(Batch chunk) {
        EventPacket ev = chunk.events();
        long[] ts = ev.timestamps();
        int n = ev.size();
        int first = 0;
        while (first < n && ts[first] < skipBefore) first++;
        if (first > 0) {
            System.arraycopy(ts, first, ts, 0, n - first);
            System.arraycopy(ev.xs(), first, ev.xs(), 0, n - first);
            System.arraycopy(ev.ys(), first, ev.ys(), 0, n - first);
            System.arraycopy(ev.polarities(), first, ev.polarities(), 0, n - first);
            ev.setSize(n - first);
        }
        TriggerPacket tr = chunk.triggers();
        if (!tr.isEmpty() && tr.t(0) < skipBefore) {
            TriggerPacket kept = new TriggerPacket();
            for (int i = 0; i < tr.size(); i++) if (tr.t(i) >= skipBefore) kept.add(tr.t(i), tr.type(i));
            tr.clear();
            tr.addAll(kept);
        }
        if (first < n) skipBefore = Long.MIN_VALUE;
    }

    private void rewind(int checkpoint) {
        if (index.size() == 0) {
            window.seek(dataStart);
            decoder.reset();
            return;
        }
        window.seek(index.offset(checkpoint));
        decoder.restore(index.states(), index.stateAt(checkpoint));
    }

    @Override public boolean canSeek() { return true; }

    @Override
    public void seek(long timeUs) throws IOException {
        discardPending();
        if (!index.complete && index.lastKey() < timeUs) {
            // index forward from the last checkpoint until one lies past the target
            rewind(Math.max(0, index.size() - 1));
            maxTime = index.lastKey();
            Batch scratch = new Batch(new EventPacket(chunkBytes / decoder.wordBytes() * decoder.maxEventsPerWord()));
            DropCounts ignored = new DropCounts();
            try {
                while (index.lastKey() < timeUs && decodeChunk(scratch, ignored)) scratch.clear();
            } catch (RecordingFormatException e) {
                // the damage is reported again when reading reaches it
            }
        }
        int k = index.lastBelow(timeUs);
        rewind(k);
        maxTime = index.size() == 0 ? Long.MIN_VALUE : index.key(k);
        skipBefore = timeUs;
    }

    @Override
    public void close() throws IOException { window.close(); }
}
