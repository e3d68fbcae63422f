package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * Decodes batches on a thread of its own, a few ahead of playback, so reading and filtering use
 * two cores. Batches circulate between a free and a full queue and are reused (no allocation per
 * batch). While it runs, the prefetch thread alone uses the reader; {@link #stop} hands the reader
 * back (for seeking) without interrupting it, since an interrupt would close a FileChannel.
 */
final class Prefetcher {
    private static final int DEPTH = 64;
    private final RecordingReader reader;
    private final ArrayBlockingQueue<Batch> free = new ArrayBlockingQueue<>(DEPTH);
    private final ArrayBlockingQueue<Batch> full = new ArrayBlockingQueue<>(DEPTH + 1);
    private final Batch end = new Batch();
    private final Thread thread;
    private volatile boolean stop;
    private volatile String error;

    Prefetcher(RecordingReader reader) {
        this.reader = reader;
        for (int i = 0; i < DEPTH; i++) free.add(new Batch());
        thread = new Thread(this::run, "aerkit-prefetch");
        thread.setDaemon(true);
        thread.start();
    }

    private void run() {
        try {
            while (!stop) {
                Batch b = free.poll(50, TimeUnit.MILLISECONDS);
                if (b == null) continue;
                boolean more;
                try {
                    more = reader.read(b);
                } catch (IOException | RuntimeException e) {
                    error = e.getMessage() != null ? e.getMessage() : e.toString();
                    more = false;
                }
                Batch out = more ? b : end;
                while (!stop && !full.offer(out, 50, TimeUnit.MILLISECONDS)) {
                    // playback is paused or slower than decoding: wait for room
                }
                if (!more) return;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * The next batch, waiting at most {@code timeoutMs}: null on time-out, {@link #isEnd} at the
     * end of the recording or after a read error ({@link #error}). Give batches back with {@link #recycle}.
     */
    Batch take(long timeoutMs) throws InterruptedException { return full.poll(timeoutMs, TimeUnit.MILLISECONDS); }

    boolean isEnd(Batch b) { return b == end; }

    void recycle(Batch b) { if (b != end) free.offer(b); }

    /** The read error that ended the stream, or null. */
    String error() { return error; }

    /** Stops decoding and waits until the reader is free again. */
    void stop() {
        stop = true;
        try {
            thread.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
