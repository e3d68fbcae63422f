package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Path;

/**
 * Reads, decompresses and decodes the packets of one AEDAT 4.0 file in "lanes": background threads
 * working ahead of the reader, and the reader's own thread, which decodes a part itself whenever the
 * part it needs next is not ready yet (rather than wait for it). {@code aedat4.lanes} counts both:
 * 2, the default on two cores, is the reader's thread and one background thread; 1 is the reader's
 * thread alone, with no other thread.
 *
 * <p>The packets are grouped into parts of consecutive packets of about a batch of events. A lane
 * claims the next part under a lock: it takes the headers of the part's packets from the file's
 * data table where the table lists them (no I/O; each such header is checked against the file
 * when its packet is read, and the first that disagrees sends the claims back to that packet,
 * reading headers from the file from there on), and otherwise with positional reads of 8 bytes.
 * Then, outside the lock, it reads, decompresses and decodes the packets into a {@link Batch} of
 * the part's own. The reader takes the parts in file order. Parts are claimed, not dealt out in
 * turn, so a lane the operating system holds back (on a busy machine) delays one part, not every
 * other one.
 *
 * <p>Each part is decoded from a fresh ordering state. The consumer checks with
 * {@link PacketDecoder#follows} that this changes nothing (no element of the part is older than the
 * last one kept before it, which holds for every sorted file) and otherwise decodes the part again
 * itself, in sequence ({@link #redecode}), so the result is always that of one sequential decoder.
 *
 * <p>Why lanes: uncompressed, one thread decoding while another only read the file was bound by
 * the memory traffic of the extra copy and the per-packet hand-off (110–160 M events/s); two
 * threads each copying a packet from a mapping into a cache-sized array and decoding it there
 * do far better (docs/performance.md). Why the reader's thread is a lane: on two cores, two
 * background lanes and a waiting reader made three threads for two cores, and every hand-off a
 * wake-up; and a reader that decodes when it would wait never waits for a lane to be scheduled.
 * Compressed, the lanes decompress in parallel.
 *
 * <p>An error (damage, truncation) arrives in the part where it happened, after the complete
 * packets before it. Memory: {@value #DEPTH} parts per lane. Used by one consumer thread.
 *
 * <p>This class keeps the parts in file order for the consumer and ties the concerns together,
 * each in a class of its own: {@link PartPool} (the parts), {@link PacketClaims} (which packets
 * make the next part, over the data table), {@link PacketWork} (one thread's reading and decoding),
 * {@link CutPacket} (the events of a packet the file ends inside), {@link MappingFaults} (a file
 * that shrinks under its mapping) and {@link LaneWorkers} (the background threads' life cycle).
 */
final class PacketLanes implements AutoCloseable {
    private static final int DEPTH = 3;
    /** Format option: number of lanes (1..8), the reader's own thread included. */
    static final String LANES_OPTION = "aedat4.lanes";
    /** Format option: false reads with positional reads instead of a memory mapping. */
    static final String MAP_OPTION = "aedat4.map";

    private final Path path;
    private final FileChannel channel;
    private final Compression compression;
    private final PacketLayout layout;
    private final boolean map;
    private final PartPool pool;
    /** Decoded parts waiting for the consumer, part i in slot i % length (guarded by itself). */
    private final Part[] ready;
    private final LaneWorkers workers;
    private final PacketClaims claims;
    private long nextIndex;
    private Part current;
    /** The consumer's own means of reading packets (for {@link #help} and {@link #redecode}); made when first needed. */
    private PacketWork sequential;

    PacketLanes(Path path, FileChannel channel, Compression compression, int lanes, boolean map, int batchEvents, PacketLayout layout) {
        this.path = path;
        this.channel = channel;
        this.compression = compression;
        this.layout = layout;
        int laneCount = Math.max(1, Math.min(8, lanes));
        this.map = map;
        // about one batch of events per part: 16 bytes an event stored, about a third of that
        // compressed (DV's LZ4 and ZSTD files hold 2–3.5× less); at most a few MiB per part
        long perEvent = compression == Compression.NONE ? Aedat4Schema.EVENT_BYTES : 5;
        long partBytes = Math.max(1 << 14, Math.min(4L << 20, (long) batchEvents * perEvent));
        int parts = DEPTH * laneCount;
        ready = new Part[parts];
        // sized for a part's events up front (at most 64 Ki events), so that arrays do not grow
        // part by part; made by the lanes when first needed, so that opening a file stays cheap
        pool = new PartPool(layout, Math.max(1024, Math.min(batchEvents, 1 << 16)), parts);
        workers = new LaneWorkers(laneCount - 1);
        claims = new PacketClaims(path, channel, compression, layout, partBytes, workers::stopping);
    }

    /** The default number of lanes: two (the reader's thread and one other) where there are two cores, else one. */
    static int defaultLanes() { return Math.min(2, Runtime.getRuntime().availableProcessors()); }

    /**
     * Starts decoding at the packet header at {@code position}, skipping elements before
     * {@code skipBeforeUs} (stopping a previous run).
     */
    void start(long position, long skipBeforeUs) {
        stopWorkers();
        if (current != null) pool.release(current);
        current = null;
        releaseReady();
        claims.restart(position, skipBeforeUs);
        nextIndex = 0;
        workers.start(this::run);
    }

    boolean running() { return workers.running(); }

    /** The next part in file order; valid until the following call. */
    Part next() throws IOException {
        if (current != null) pool.release(current);
        current = null;
        int slot = (int) (nextIndex % ready.length);
        try {
            while (current == null) {
                synchronized (ready) {
                    Part p = ready[slot];
                    if (p != null && p.index == nextIndex) {
                        ready[slot] = null;
                        current = p;
                        break;
                    }
                }
                // not decoded yet: decode a part here rather than wait, if one is left to claim
                if (help()) continue;
                synchronized (ready) {
                    Part p;
                    while ((p = ready[slot]) == null || p.index != nextIndex) ready.wait();
                    ready[slot] = null;
                    current = p;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while reading " + path);
        }
        if (current.resumeAt >= 0) resumeAfter(current);
        nextIndex++;
        return current;
    }

    /**
     * Decodes the complete packets of {@code part} again on this thread with {@code decoder} (the
     * consumer's, in sequence), appending to {@code into}; packets of skipped streams are counted
     * into {@code drops} (the decoder counts its own drops where it was made to).
     */
    void redecode(Part part, PacketDecoder decoder, Batch into, DropCounts drops) throws IOException {
        own().redecode(part, decoder, into, drops);
    }

    /**
     * A known header disagreed with the file inside {@code part} (which ends before that
     * packet): parts claimed after it are dropped, and claiming goes on from that packet reading
     * every header from the file.
     */
    private void resumeAfter(Part part) {
        stopWorkers();
        releaseReady();
        claims.resumeFrom(part.index + 1, part.resumeAt);
        workers.start(this::run);
    }

    /** Returns every decoded part still waiting for the consumer to the free parts (lanes stopped). */
    private void releaseReady() {
        synchronized (ready) {
            for (int i = 0; i < ready.length; i++) {
                if (ready[i] != null) pool.release(ready[i]);
                ready[i] = null;
            }
        }
    }

    /**
     * On the consumer's thread: claims the next unclaimed part and decodes it here, as a lane
     * would. False when every part is claimed or none is free.
     */
    private boolean help() {
        Part part = pool.poll();
        if (part == null) return false;
        if (!claims.claim(part)) {
            pool.release(part);
            return false;
        }
        own().decode(part);
        publish(part);
        return true;
    }

    private PacketWork own() {
        if (sequential == null) sequential = new PacketWork(path, channel, compression, layout, map);
        return sequential;
    }

    private void publish(Part part) {
        synchronized (ready) {
            ready[(int) (part.index % ready.length)] = part;
            ready.notifyAll();
        }
    }

    /** A background lane: claim a free part, decode it, publish it, until stopped or nothing is left. */
    private void run() {
        try (PacketWork work = new PacketWork(path, channel, compression, layout, map)) {
            while (!workers.stopping()) {
                Part part = pool.take(workers::stopping);
                if (part == null) return;
                if (!claims.claim(part)) {
                    pool.release(part);
                    return;
                }
                work.decode(part);
                publish(part);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void stopWorkers() { workers.stop(pool::wakeAll); }

    @Override
    public void close() {
        stopWorkers();
        current = null;
        if (sequential != null) sequential.close();
        sequential = null;
        claims.close();
    }
}
