package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.ArrayDeque;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Future;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;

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
 */
final class PacketLanes implements AutoCloseable {
    private static final int DEPTH = 3;
    /**
     * The background lanes' threads, shared by every reader: a reader's lanes run on threads that
     * already exist (a new thread took 0.3–1 ms to start on this 2-core VM, and a seek restarts
     * the lanes); a thread idle for 30 s ends.
     */
    private static final ExecutorService POOL = new ThreadPoolExecutor(0, Integer.MAX_VALUE, 30, TimeUnit.SECONDS,
            new SynchronousQueue<>(), r -> {
                Thread t = new Thread(r, "aerkit-aedat4-lane");
                t.setDaemon(true);
                return t;
            });
    /** Format option: number of lanes (1..8), the reader's own thread included. */
    static final String LANES_OPTION = "aedat4.lanes";
    /** Format option: false reads with positional reads instead of a memory mapping. */
    static final String MAP_OPTION = "aedat4.map";

    /** What the reader needs the lanes to know about the file. */
    interface Layout {
        long packetsEnd();
        boolean hasTable();
        /** 0 events, 1 frames, 2 IMU, 3 triggers, or -1 for a stream that is not decoded. */
        int kind(int streamId);
        /** The drop reason of a packet of a stream that is not decoded. */
        String skippedReason(int streamId);
        /** A decoder of this file's sensor that counts its drops into {@code drops}. */
        PacketDecoder newDecoder(DropCounts drops);
        /**
         * Packet headers known without reading them (the data table's): header offsets,
         * ascending, and {@code streamId << 32 | size} at each; two empty arrays when none.
         */
        long[][] knownHeaders();
    }

    /** Consecutive packets, decoded: what travels from a lane to the consumer. */
    static final class Part {
        final Batch batch;
        final DropCounts drops = new DropCounts();
        /** Position of the part in the file's sequence of parts. */
        long index;
        /** The part's packets: header offset, stream and size; the first {@code packets} are decoded. */
        long[] offsets = new long[32];
        int[] streams = new int[32];
        int[] sizes = new int[32];
        /** Whether the header of each packet came from the known headers and is still to be checked. */
        boolean[] unchecked = new boolean[32];
        /** Where a known header disagreed with the file: decoding goes on from there reading headers; -1 if none. */
        long resumeAt;
        /**
         * The size the last packet declares when the file ends inside it (its {@link #sizes} entry is
         * what is left of it), else -1: an uncompressed event packet cut short still has complete
         * events, which are decoded before the part's truncation {@link #error}.
         */
        int cutDeclared = -1;
        int count;
        int packets;
        /** The packets end after this part. */
        boolean end;
        /** Damage met after the complete packets of the part (or an Error of the lane, rethrown by the reader). */
        Throwable error;
        /** The decoder of this part, which decodes it from a fresh state (the consumer reads its state). */
        final PacketDecoder decoder;

        Part(Layout layout, int capacity) {
            decoder = layout.newDecoder(drops);
            batch = new Batch(new io.aerkit.event.EventPacket(capacity));
        }

        private void reset(long index, long skipBeforeUs) {
            decoder.restart(skipBeforeUs);
            batch.clear();
            drops.clear();
            this.index = index;
            count = packets = 0;
            end = false;
            error = null;
            resumeAt = -1;
            cutDeclared = -1;
        }

        private void add(long at, int streamId, int size, boolean known) {
            if (count == offsets.length) {
                offsets = Arrays.copyOf(offsets, count * 2);
                streams = Arrays.copyOf(streams, count * 2);
                sizes = Arrays.copyOf(sizes, count * 2);
                unchecked = Arrays.copyOf(unchecked, count * 2);
            }
            offsets[count] = at;
            streams[count] = streamId;
            unchecked[count] = known;
            sizes[count++] = size;
        }
    }

    private final Path path;
    private final FileChannel channel;
    private final Compression compression;
    private final Layout layout;
    private final int lanes;
    private final boolean map;
    /** Stored bytes of packets per part (the first packet of a part always belongs to it). */
    private final long partBytes;
    /** Parts not in use (guarded by itself; lanes wait on it for one). */
    private final ArrayDeque<Part> free;
    private final int partCapacity;
    /** Parts made so far (at most ready.length); guarded by free. */
    private int partsMade;
    /** Decoded parts waiting for the consumer, part i in slot i % length (guarded by itself). */
    private final Part[] ready;
    /** The background lanes' runs on {@link #POOL} (lanes − 1 of them). */
    private final Future<?>[] workers;
    private boolean started;
    /** Guards the claim state: the next part's index and first packet, and whether the packets ended. */
    private final Object claimLock = new Object();
    private long claimIndex;
    private long claimPos;
    private boolean claimedAll;
    private long skipBeforeUs;
    /** Reads the headers while claiming (positional reads; used under claimLock only). */
    private FileBytes claimSrc;
    /** The known headers (see {@link Layout#knownHeaders}); used while {@link #useKnown}. */
    private final long[] knownAt;
    private final long[] knownHeader;
    /** Cleared for good once a known header disagrees with the file; guarded by claimLock. */
    private boolean useKnown;
    /** The first known header not before the claim position; guarded by claimLock. */
    private int knownNext;
    private long nextIndex;
    private Part current;
    private Work sequential;
    private volatile boolean stop;

    PacketLanes(Path path, FileChannel channel, Compression compression, int lanes, boolean map, int batchEvents, Layout layout) {
        this.path = path;
        this.channel = channel;
        this.compression = compression;
        this.layout = layout;
        this.lanes = Math.max(1, Math.min(8, lanes));
        this.map = map;
        // about one batch of events per part: 16 bytes an event stored, about a third of that
        // compressed (DV's LZ4 and ZSTD files hold 2–3.5× less); at most a few MiB per part
        long perEvent = compression == Compression.NONE ? Aedat4Schema.EVENT_BYTES : 5;
        partBytes = Math.max(1 << 14, Math.min(4L << 20, (long) batchEvents * perEvent));
        int parts = DEPTH * this.lanes;
        free = new ArrayDeque<>(parts);
        ready = new Part[parts];
        // sized for a part's events up front (at most 64 Ki events), so that arrays do not grow
        // part by part; made by the lanes when first needed, so that opening a file stays cheap
        partCapacity = Math.max(1024, Math.min(batchEvents, 1 << 16));
        workers = new Future<?>[this.lanes - 1];
        claimSrc = new FileBytes(path, channel, layout.packetsEnd(), false);
        long[][] known = layout.knownHeaders();
        knownAt = known[0];
        knownHeader = known[1];
        useKnown = knownAt.length > 0;
    }

    /** The default number of lanes: two (the reader's thread and one other) where there are two cores, else one. */
    static int defaultLanes() { return Math.min(2, Runtime.getRuntime().availableProcessors()); }

    /**
     * Starts decoding at the packet header at {@code position}, skipping elements before
     * {@code skipBeforeUs} (stopping a previous run).
     */
    void start(long position, long skipBeforeUs) {
        stopWorkers();
        if (current != null) release(current);
        current = null;
        releaseReady();
        synchronized (claimLock) {
            claimIndex = 0;
            claimPos = position;
            claimedAll = false;
            knownNext = 0;
            this.skipBeforeUs = skipBeforeUs;
        }
        nextIndex = 0;
        startWorkers();
    }

    /** Returns every decoded part still waiting for the consumer to the free parts (lanes stopped). */
    private void releaseReady() {
        synchronized (ready) {
            for (int i = 0; i < ready.length; i++) {
                if (ready[i] != null) release(ready[i]);
                ready[i] = null;
            }
        }
    }

    private void startWorkers() {
        stop = false;
        started = true;
        for (int l = 0; l < workers.length; l++) workers[l] = POOL.submit(this::run);
    }

    /**
     * A known header disagreed with the file inside {@code part} (which ends before that
     * packet): parts claimed after it are dropped, and claiming goes on from that packet reading
     * every header from the file.
     */
    private void resumeAfter(Part part) {
        stopWorkers();
        releaseReady();
        synchronized (claimLock) {
            useKnown = false;
            claimIndex = part.index + 1;
            claimPos = part.resumeAt;
            claimedAll = false;
        }
        startWorkers();
    }

    boolean running() { return started; }

    /** The next part in file order; valid until the following call. */
    Part next() throws IOException {
        if (current != null) release(current);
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
        try {
            try {
                // these packets were decoded (and their headers checked) once already
                for (int i = 0; i < part.packets; i++) {
                    own().decode(into, decoder, drops, part.offsets[i], part.streams[i], part.sizes[i], declared(part, i), false);
                }
            } finally {
                // however the loop ended, its copies may have faulted
                checkNotShrunk(part.packets > 0 ? part.offsets[part.packets - 1] + 8 + part.sizes[part.packets - 1] : 0);
            }
        } catch (KnownHeaderMismatch e) {
            throw new AssertionError("no header is checked when decoding again", e);
        } catch (InternalError e) {
            throw changed(part, e);
        }
    }

    /**
     * On the consumer's thread: claims the next unclaimed part and decodes it here, as a lane
     * would. False when every part is claimed or none is free.
     */
    private boolean help() {
        Part part = freePart();
        if (part == null) return false;
        if (!claim(part)) {
            release(part);
            return false;
        }
        decode(part, own());
        publish(part);
        return true;
    }

    /** The consumer's own means of reading packets (for {@link #help} and {@link #redecode}). */
    private Work own() {
        if (sequential == null) sequential = new Work(map);
        return sequential;
    }

    private void publish(Part part) {
        synchronized (ready) {
            ready[(int) (part.index % ready.length)] = part;
            ready.notifyAll();
        }
    }

    /** One thread's means of reading and decoding packets. */
    private final class Work implements AutoCloseable {
        final FileBytes src;
        final Codec codec = new Codec(compression);
        final GrowableBytes raw = new GrowableBytes(1 << 16);
        final GrowableBytes unpacked = new GrowableBytes(1 << 16);

        /** {@code mapped}: copy from a mapping of the file where the JVM allows (else positional reads). */
        Work(boolean mapped) { src = new FileBytes(path, channel, layout.packetsEnd(), mapped); }

        /**
         * Decodes the packet at {@code at} (header included) into {@code into}; with {@code check},
         * first checks that the header in the file is {@code streamId, size}.
         */
        void decode(Batch into, PacketDecoder decoder, DropCounts drops, long at, int streamId, int size, int declared, boolean check)
                throws IOException, KnownHeaderMismatch {
            // through the mapping, in the page the payload's copy faults in anyway
            if (check && src.header(at, false) != (((long) streamId << 32) | (size & 0xFFFFFFFFL))) throw new KnownHeaderMismatch();
            int kind = layout.kind(streamId);
            if (kind < 0) {
                drops.increment(layout.skippedReason(streamId));
                return;
            }
            src.read(at + 8, size, raw);
            if (declared != size) {
                // the first size bytes of an uncompressed event packet of declared bytes
                ByteBuffer cut = raw.buffer();
                cut.limit(size);
                decoder.eventsOfCutPacket(cut, size, declared, into.events());
                return;
            }
            ByteBuffer bb;
            int len;
            if (compression == Compression.NONE) {
                bb = raw.buffer();
                len = size;
            } else {
                try {
                    len = codec.decompress(raw.array(), 0, size, unpacked);
                } catch (Codec.DecodeException e) {
                    throw new RecordingFormatException(path, at + 8 + e.at, "undecodable " + compression + " packet of "
                            + size + " bytes at byte " + at + ": " + e.getMessage());
                }
                bb = unpacked.buffer();
            }
            // reads past the packet fail: the view ends where the packet does
            bb.limit(len);
            try {
                switch (kind) {
                    case 0 -> decoder.events(bb, 0, len, into.events());
                    case 1 -> decoder.frame(bb, 0, len, into.frames());
                    case 2 -> decoder.imu(bb, 0, len, into.imu());
                    default -> decoder.triggers(bb, 0, len, into.triggers());
                }
            } catch (FbException e) {
                throw corrupt(at, e.at, e.getMessage(), null);
            } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
                // kept as the cause: the fuzz tests check that only flatbuffers-java threw it
                throw corrupt(at, 0, "offset outside the packet (" + e.getMessage() + ")", e);
            }
        }

        @Override
        public void close() {
            src.close();
            codec.close();
        }
    }

    /** A header the data table gave is not the one in the file. */
    private static final class KnownHeaderMismatch extends Exception {
        KnownHeaderMismatch() { super(null, null, false, false); }
    }

    /** The error of a part a fault in the mapping made unusable (the file shrank while it was read). */
    private RecordingFormatException changed(Part part, InternalError e) {
        return new RecordingFormatException(path, part.offsets[0], "the file changed while it was read (" + e.getMessage() + ")");
    }

    private RecordingFormatException corrupt(long at, int inner, String msg, Throwable cause) {
        boolean plain = compression == Compression.NONE;
        String where = plain ? "" : " (offset " + inner + " after decompression)";
        return new RecordingFormatException(path, plain ? at + 8 + inner : at, "corrupt packet FlatBuffer at byte " + at + where + ": " + msg, cause);
    }

    private void run() {
        try (Work work = new Work(map)) {
            while (!stop) {
                Part part = takeFree();
                if (part == null) return;
                if (!claim(part)) {
                    release(part);
                    return;
                }
                decode(part, work);
                publish(part);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * Makes {@code part} the next part of the file: reads the headers of its packets, up to
     * {@link #partBytes}, the end of the packets or damage. False when nothing is left to claim.
     */
    private boolean claim(Part part) {
        synchronized (claimLock) {
            if (claimedAll || stop) return false;
            long pos = claimPos;
            part.reset(claimIndex++, skipBeforeUs);
            long end = layout.packetsEnd();
            long bytes = 0;
            try {
                while (true) {
                    if (pos >= end) {
                        part.end = true;
                        claimedAll = true;
                        break;
                    }
                    if (end - pos < 8) throw new RecordingFormatException(path, pos, "file ends inside a packet header (" + (end - pos) + " of 8 bytes)");
                    long h = 0;
                    boolean known = false;
                    if (useKnown) {
                        // the data table's header for this position, if it lists one that fits
                        while (knownNext < knownAt.length && knownAt[knownNext] < pos) knownNext++;
                        if (knownNext < knownAt.length && knownAt[knownNext] == pos) {
                            int size = (int) knownHeader[knownNext];
                            known = size >= 0 && size <= Codec.MAX_PACKET_BYTES && size <= end - pos - 8;
                            h = knownHeader[knownNext];
                        }
                    }
                    if (!known) h = claimSrc.header(pos, true);
                    int streamId = (int) (h >>> 32);
                    int size = (int) h;
                    long at = pos;
                    long left = end - pos - 8;
                    if (size > left && size <= Codec.MAX_PACKET_BYTES && left > 0 && compression == Compression.NONE && layout.kind(streamId) == 0) {
                        // the file ends inside an uncompressed event packet: its complete events are
                        // read (in the next part when this one is full), then the truncation error
                        if (bytes > 0 && bytes + 8 + left > partBytes) break;
                        part.add(pos, streamId, (int) left, false);
                        part.cutDeclared = size;
                        pos = end;
                    }
                    checkSize(at, streamId, size, end);
                    if (bytes > 0 && bytes + 8 + size > partBytes) break; // it starts the next part
                    part.add(pos, streamId, size, known);
                    pos += 8 + size;
                    bytes += 8 + size;
                }
            } catch (IOException | RuntimeException | Error e) {
                // an Error too: the part is claimed, so it must reach the consumer, which rethrows it
                part.error = e;
                claimedAll = true;
            }
            claimPos = pos;
            return true;
        }
    }

    /** The size packet {@code i} of {@code part} declares: its size, unless the file ends inside it. */
    private static int declared(Part part, int i) {
        return i == part.count - 1 && part.cutDeclared >= 0 ? part.cutDeclared : part.sizes[i];
    }

    /** Decodes the claimed packets of {@code part}; damage ends the part there. */
    private void decode(Part part, Work work) {
        int i = 0;
        Throwable failure = null;
        try {
            for (; i < part.count; i++) {
                work.decode(part.batch, part.decoder, part.drops, part.offsets[i], part.streams[i], part.sizes[i], declared(part, i), part.unchecked[i]);
                part.packets++;
            }
        } catch (KnownHeaderMismatch e) {
            // what the claim read after this packet (even damage) followed the wrong header
            part.resumeAt = part.offsets[i];
            part.error = null;
            part.end = false;
        } catch (IOException | RuntimeException | Error e) {
            // Errors too (e.g. out of memory): the reader rethrows them rather than wait for this lane
            failure = e;
        }
        // whatever ended the loop, the copies made so far (packet i included) may have faulted
        if (part.count > 0) {
            int last = Math.min(i, part.count - 1);
            try {
                checkNotShrunk(part.offsets[last] + 8 + part.sizes[last]);
            } catch (IOException e) {
                if (failure == null) failure = e;
            } catch (InternalError e) {
                failure = e;
            }
        }
        if (failure instanceof InternalError e) {
            // a fault in a mapping: the file shrank while it was read; which packet faulted is not
            // known (FileBytes.surfaceFaults), so none of the part is used
            part.packets = 0;
            part.resumeAt = -1;
            failure = changed(part, e);
        }
        if (failure != null) {
            part.error = failure;
            part.end = false;
        }
    }

    /**
     * After copies from the mapping up to file offset {@code end}: a copy can only have faulted
     * (and read garbage, its InternalError left pending: {@link FileBytes#surfaceFaults}) if the
     * file has since become shorter than that, so only then is the pending fault made to surface,
     * and an InternalError is thrown either way. One {@code fstat} per part otherwise.
     */
    private void checkNotShrunk(long end) throws IOException {
        if (!map) return;
        long size = channel.size();
        if (size >= end) return;
        FileBytes.surfaceFaults();
        throw new InternalError("the file is now " + size + " bytes long");
    }

    /** A free part, made if fewer than the limit exist; null when none is free now. */
    private Part freePart() {
        synchronized (free) {
            Part p = free.poll();
            if (p == null && partsMade < ready.length) {
                partsMade++;
                p = new Part(layout, partCapacity);
            }
            return p;
        }
    }

    private void release(Part p) {
        synchronized (free) {
            free.add(p);
            free.notifyAll();
        }
    }

    /** A free part, waiting while every part is decoded and waits for the consumer; null once stopped. */
    private Part takeFree() throws InterruptedException {
        synchronized (free) {
            while (!stop) {
                Part p = freePart();
                if (p != null) return p;
                free.wait();
            }
            return null;
        }
    }

    private void checkSize(long at, int streamId, int size, long end) throws RecordingFormatException {
        if (size < 0 || size > Codec.MAX_PACKET_BYTES) {
            throw new RecordingFormatException(path, at + 4, "impossible packet size " + size + (size < 0 ? " (negative)" : "") + " (stream " + streamId + ")");
        }
        if (size > end - at - 8) {
            throw new RecordingFormatException(path, at, "packet of stream " + streamId + " declares " + size
                    + " bytes but only " + (end - at - 8) + " remain" + (layout.hasTable() ? " before the data table" : " in the file")
                    + " (truncated file?)");
        }
    }

    private void stopWorkers() {
        if (!started) return;
        started = false;
        stop = true;
        synchronized (free) {
            free.notifyAll(); // lanes waiting for a free part
        }
        boolean interrupted = false;
        for (int l = 0; l < workers.length; l++) {
            while (true) {
                try {
                    workers[l].get();
                    break;
                } catch (InterruptedException e) {
                    interrupted = true;
                } catch (ExecutionException e) {
                    break; // run() keeps every failure in its part; nothing else is thrown
                }
            }
            workers[l] = null;
        }
        if (interrupted) Thread.currentThread().interrupt();
    }

    @Override
    public void close() {
        stopWorkers();
        current = null;
        if (sequential != null) sequential.close();
        sequential = null;
        claimSrc.close();
    }
}
