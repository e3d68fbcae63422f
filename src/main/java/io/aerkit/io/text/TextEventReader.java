package io.aerkit.io.text;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * Base for readers of event text files with one event per line, {@code t x y p}: the time either in
 * decimal seconds (Event Camera Dataset) or integer µs (CSV), fields separated by blanks or by a
 * given character. Blank lines and {@code #} comment lines are skipped.
 *
 * <p>Policy, as for the binary readers: time never goes back (an event stamped before its
 * predecessor gets the predecessor's time; {@link #timeClamped()} counts them); events outside the
 * sensor are dropped and counted as "outside_sensor"; a polarity other than 0, 1 (or -1 for OFF),
 * a negative or oversized coordinate, or a malformed line is an error naming the file and line,
 * raised after every event before it was returned. Seeking uses an index of (offset, line, state)
 * recorded per chunk on the first pass.
 */
public abstract class TextEventReader extends AbstractRecordingReader {
    private static final int CHUNK_LINES = 1 << 14;

    protected final LineScanner events;
    private final char separator;
    private final boolean seconds;
    private SensorGeometry geometry;
    private long lastTime = Long.MIN_VALUE;
    private long maxTime = Long.MIN_VALUE;
    private long clamped;
    private boolean eventsDone;
    private long skipBefore = Long.MIN_VALUE;
    // seek index: one entry per chunk
    private long[] idxOffset = new long[64];
    private long[] idxLine = new long[64];
    private long[] idxKey = new long[64];
    private long[] idxLast = new long[64];
    private int idxSize;
    private boolean idxComplete;
    /** False while indexing ahead for a seek, so drops are not counted for lines not returned. */
    private boolean counting = true;

    protected TextEventReader(Path path, ReadOptions options, Path eventsFile, char separator, boolean secondsTime)
            throws IOException {
        super(path, options);
        this.events = new LineScanner(eventsFile);
        this.separator = separator;
        this.seconds = secondsTime;
    }

    /** Sets the geometry; when null, one pass over the events finds it from the largest coordinates. */
    protected final void initGeometry(SensorGeometry known, String camera) throws IOException {
        if (known != null) {
            geometry = known;
            return;
        }
        geometry = SensorGeometry.of(1 << 14, 1 << 14);
        EventPacket scratch = new EventPacket();
        int maxX = 0;
        int maxY = 0;
        boolean more = true;
        counting = false;
        while (more) {
            try {
                more = decodeEvents(scratch);
            } catch (RecordingFormatException e) {
                // reported again when reading reaches it; the size comes from the lines before it
                more = false;
            }
            for (int i = 0; i < scratch.size(); i++) {
                maxX = Math.max(maxX, scratch.x(i));
                maxY = Math.max(maxY, scratch.y(i));
            }
            scratch.clear();
        }
        counting = true;
        geometry = new SensorGeometry(maxX + 1, maxY + 1, camera);
        restart(0);
    }

    @Override public SensorGeometry geometry() { return geometry; }

    /** Events whose time was before their predecessor's and were given the predecessor's time. */
    public long timeClamped() { return clamped; }

    @Override
    public DropCounts adjusted() {
        DropCounts d = new DropCounts();
        d.add("time_clamped", clamped);
        return d;
    }

    /** Called after each chunk of events: append frames, IMU samples, ... with t ≤ {@code upToUs} (all when done). */
    protected void appendAux(Batch chunk, long upToUs, boolean done) throws IOException { }

    /** Moves auxiliary streams to the first item at or after {@code timeUs}. */
    protected void seekAux(long timeUs) { }

    @Override
    protected final boolean decodeNext(Batch chunk) throws IOException {
        if (eventsDone) {
            appendAux(chunk, Long.MAX_VALUE, true);
            return !chunk.isEmpty();
        }
        RecordingFormatException error = null;
        boolean more;
        try {
            more = decodeEvents(chunk.events());
        } catch (RecordingFormatException e) {
            error = e;
            more = false;
        }
        EventPacket ev = chunk.events();
        if (skipBefore != Long.MIN_VALUE) dropBefore(ev);
        if (!more) eventsDone = true;
        if (error != null) {
            appendAux(chunk, ev.isEmpty() ? Long.MIN_VALUE : ev.lastTimestamp(), false);
            failAfterPending(error);
            return true;
        }
        appendAux(chunk, eventsDone ? Long.MAX_VALUE : (ev.isEmpty() ? Long.MIN_VALUE : ev.lastTimestamp()), eventsDone);
        return more || !chunk.isEmpty();
    }

    /** Parses up to a chunk of event lines; false when the file has no more. */
    private boolean decodeEvents(EventPacket out) throws IOException {
        long offset = events.nextLineOffset();
        if (offset > (idxSize == 0 ? -1 : idxOffset[idxSize - 1])) addCheckpoint(offset);
        LineScanner s = events;
        int w = geometry.width();
        int h = geometry.height();
        int n = 0;
        while (n < CHUNK_LINES) {
            if (!s.next()) {
                idxComplete = true;
                return n > 0;
            }
            int c = s.firstChar();
            // blank and comment lines; CSV's column header is the only line starting with a letter
            if (c < 0 || c == '#' || (!seconds && c == 't')) continue;
            long t = seconds ? s.nextSecondsAsMicros(separator, "a time in seconds") : s.nextLong(separator, "a time in µs");
            long x = s.nextLong(separator, "x");
            long y = s.nextLong(separator, "y");
            long p = s.nextLong(separator, "a polarity (0 or 1)");
            s.expectEnd("t x y p");
            if (x < 0 || y < 0 || x > Short.MAX_VALUE || y > Short.MAX_VALUE) {
                throw s.error("impossible pixel address x=" + x + " y=" + y);
            }
            if (p != 0 && p != 1 && p != -1) throw s.error("impossible polarity " + p + " (expected 0 or 1)");
            n++;
            if (x >= w || y >= h) {
                if (counting) dropped.increment("outside_sensor");
                continue;
            }
            if (t < lastTime) {
                t = lastTime;
                if (counting) clamped++;
            }
            lastTime = t;
            maxTime = Math.max(maxTime, t);
            out.add(t, (int) x, (int) y, p == 1);
        }
        return true;
    }

    private void addCheckpoint(long offset) {
        if (idxSize == idxOffset.length) {
            int c = idxSize * 2;
            idxOffset = Arrays.copyOf(idxOffset, c);
            idxLine = Arrays.copyOf(idxLine, c);
            idxKey = Arrays.copyOf(idxKey, c);
            idxLast = Arrays.copyOf(idxLast, c);
        }
        idxOffset[idxSize] = offset;
        idxLine[idxSize] = events.lineNumber();
        idxKey[idxSize] = maxTime;
        idxLast[idxSize] = lastTime;
        idxSize++;
    }

    private void restart(int checkpoint) {
        if (idxSize == 0) {
            events.reposition(0, 0);
            lastTime = maxTime = Long.MIN_VALUE;
        } else {
            events.reposition(idxOffset[checkpoint], idxLine[checkpoint]);
            lastTime = idxLast[checkpoint];
            maxTime = idxKey[checkpoint];
        }
        eventsDone = false;
    }

    private void dropBefore(EventPacket ev) {
        int first = ev.lowerBound(skipBefore);
        if (first > 0) {
            EventPacket rest = ev.slice(first, ev.size()).copy();
            ev.clear();
            ev.addAll(rest);
        }
        if (!ev.isEmpty()) skipBefore = Long.MIN_VALUE;
    }

    @Override public boolean canSeek() { return true; }

    @Override
    public void seek(long timeUs) throws IOException {
        discardPending();
        if (!idxComplete && (idxSize == 0 || idxKey[idxSize - 1] < timeUs)) {
            restart(Math.max(0, idxSize - 1));
            EventPacket scratch = new EventPacket();
            counting = false;
            try {
                while ((idxSize == 0 || idxKey[idxSize - 1] < timeUs) && decodeEvents(scratch)) scratch.clear();
            } catch (RecordingFormatException e) {
                // reported again when reading reaches it
            } finally {
                counting = true;
            }
        }
        int lo = 0;
        int hi = idxSize;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (idxKey[mid] < timeUs) lo = mid + 1; else hi = mid;
        }
        restart(Math.max(0, lo - 1));
        skipBefore = timeUs;
        seekAux(timeUs);
    }

    @Override
    public void close() throws IOException { events.close(); }
}
