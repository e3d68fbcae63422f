package io.aerkit.io;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * Base for readers: a subclass decodes the file in whatever chunks are natural to its format
 * ({@link #decodeNext}); this class cuts the stream into batches by count and by time as the
 * {@link ReadOptions} say, keeping every stream in time order.
 *
 * <p>Errors: a decoder that meets damage appends every complete record decoded before it and then
 * calls {@link #failAfterPending}; the error is thrown once all those records were returned, so a
 * truncated file yields all its complete events first.
 */
public abstract class AbstractRecordingReader implements RecordingReader {
    protected final Path path;
    protected final ReadOptions options;
    protected final DropCounts dropped = new DropCounts();
    private final Batch pending = new Batch();
    private int eventPos;
    private int framePos;
    private int imuPos;
    private int trigPos;
    private boolean sourceDone;
    private IOException deferred;
    private long sliceEnd = Long.MIN_VALUE;
    private long sliceOrigin = Long.MIN_VALUE;

    protected AbstractRecordingReader(Path path, ReadOptions options) {
        this.path = path;
        this.options = options;
    }

    @Override public final Path path() { return path; }
    @Override public final DropCounts dropped() { return dropped; }
    @Override public abstract SensorGeometry geometry();

    /**
     * Appends the next chunk of decoded data to {@code chunk} (which starts empty); each stream in
     * time order. Returns false when the file is exhausted (having appended nothing).
     */
    protected abstract boolean decodeNext(Batch chunk) throws IOException;

    /** Records an error to be thrown after the data already decoded has been returned. */
    protected final void failAfterPending(IOException e) {
        if (deferred == null) deferred = e;
        sourceDone = true;
    }

    /** Drops everything pending (for seek implementations), then decoding restarts. */
    protected final void discardPending() {
        pending.clear();
        eventPos = framePos = imuPos = trigPos = 0;
        sourceDone = false;
        sliceEnd = Long.MIN_VALUE;
    }

    @Override
    public final boolean read(Batch into) throws IOException {
        into.clear();
        int max = options.maxEvents();
        long slice = options.sliceUs();
        while (true) {
            if (pendingExhausted()) {
                if (sourceDone || !refill()) break;
                continue;
            }
            long next = nextPendingTime();
            if (slice > 0 && sliceEnd == Long.MIN_VALUE) {
                if (sliceOrigin == Long.MIN_VALUE) sliceOrigin = next;
                // slices are [origin + k·slice, origin + (k+1)·slice): the first one holding data
                sliceEnd = sliceOrigin + (Math.floorDiv(next - sliceOrigin, slice) + 1) * slice;
            }
            long limit = slice > 0 ? sliceEnd : Long.MAX_VALUE;
            EventPacket ev = pending.events();
            if (slice == 0 && eventPos == 0 && into.isEmpty() && ev.size() <= max && ev.size() >= max / 2) {
                // a fresh chunk that fills at least half a batch: hand it over without copying and
                // return it as the batch (smaller chunks are gathered by copying, as before)
                into.events().swapContents(ev);
                eventPos = 0;
                moveAux(into, Long.MAX_VALUE);
                break;
            }
            int end = Math.min(ev.size(), eventPos + (max - into.events().size()));
            // search only the events not yet returned, so that the position always advances
            if (slice > 0) end = Math.min(end, eventPos + ev.slice(eventPos, ev.size()).lowerBound(limit));
            if (end > eventPos) into.events().addAll(ev.slice(eventPos, end));
            eventPos = end;
            moveAux(into, Math.min(limit, eventPos < ev.size() ? ev.t(eventPos) : Long.MAX_VALUE));
            if (into.events().size() >= max) break;
            if (slice > 0 && !pendingExhausted() && nextPendingTime() >= limit) {
                sliceEnd = Long.MIN_VALUE;
                break;
            }
        }
        if (into.isEmpty() && deferred != null) {
            IOException e = deferred;
            deferred = null;
            throw e;
        }
        return !into.isEmpty();
    }

    private boolean refill() throws IOException {
        pending.clear();
        eventPos = framePos = imuPos = trigPos = 0;
        boolean got;
        try {
            got = decodeNext(pending);
        } catch (RecordingFormatException e) {
            failAfterPending(e);
            return !pendingExhausted();
        }
        if (!got) {
            sourceDone = true;
            return false;
        }
        return true;
    }

    private boolean pendingExhausted() {
        return eventPos >= pending.events().size() && framePos >= pending.frames().size()
                && imuPos >= pending.imu().size() && trigPos >= pending.triggers().size();
    }

    private long nextPendingTime() {
        long t = Long.MAX_VALUE;
        if (eventPos < pending.events().size()) t = Math.min(t, pending.events().t(eventPos));
        if (framePos < pending.frames().size()) t = Math.min(t, pending.frames().get(framePos).timestampUs());
        if (imuPos < pending.imu().size()) t = Math.min(t, pending.imu().t(imuPos));
        if (trigPos < pending.triggers().size()) t = Math.min(t, pending.triggers().t(trigPos));
        return t;
    }

    private void moveAux(Batch into, long before) {
        List<Frame> fr = pending.frames();
        while (framePos < fr.size() && fr.get(framePos).timestampUs() < before) into.frames().add(fr.get(framePos++));
        ImuPacket imu = pending.imu();
        while (imuPos < imu.size() && imu.t(imuPos) < before) into.imu().addFrom(imu, imuPos++);
        TriggerPacket tr = pending.triggers();
        while (trigPos < tr.size() && tr.t(trigPos) < before) into.triggers().add(tr.t(trigPos), tr.type(trigPos++));
    }
}
