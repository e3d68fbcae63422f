package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * Reads, decompresses and decodes the packets of one AEDAT 4.0 file on worker threads ("lanes"),
 * ahead of the reader. The packets are grouped into parts of consecutive packets (about a batch of
 * events each, decided from the packet headers alone, so every lane cuts the file the same way);
 * lane k decodes parts k, k + lanes, ... into a {@link Batch} of its own, skipping over the other
 * lanes' packets by their headers. The consumer takes the parts in file order.
 *
 * <p>Each lane decodes a part from a fresh ordering state. The consumer checks with
 * {@link PacketDecoder#follows} that this changes nothing (no element of the part is older than the
 * last one kept before it, which holds for every sorted file) and otherwise decodes the part again
 * itself, in sequence ({@link #redecode}), so the result is always that of one sequential decoder.
 *
 * <p>Why lanes: uncompressed, one thread decoding while another only read the file was bound by
 * the memory traffic of the extra copy and the per-packet hand-off (110–160 M events/s); two
 * threads each copying a packet from a mapping into a cache-sized array and decoding it there
 * reach 300 and more (docs/performance.md). Compressed, the lanes decompress in parallel.
 *
 * <p>An error (damage, truncation) arrives in the part where it happened, after the complete
 * packets before it. Memory: {@value #DEPTH} parts per lane. Used by one consumer thread.
 */
final class PacketLanes implements AutoCloseable {
    private static final int DEPTH = 3;
    /** Format option: number of lanes (1..8). */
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
        PacketDecoder newDecoder();
    }

    /** Consecutive packets, decoded: what travels from a lane to the consumer. */
    static final class Part {
        final int lane;
        final Batch batch;
        final DropCounts drops = new DropCounts();
        /** Offset of the first packet's header, and of the header after the last complete packet. */
        long start;
        long next;
        int packets;
        /** The packets end after this part. */
        boolean end;
        /** Damage met after the complete packets of the part (or an Error of the lane, rethrown by the reader). */
        Throwable error;
        /** The decoder of this part, which decodes it from a fresh state (the consumer reads its state). */
        final PacketDecoder decoder;

        Part(int lane, PacketDecoder decoder, int capacity) {
            this.lane = lane;
            batch = new Batch(new io.aerkit.event.EventPacket(capacity));
            this.decoder = decoder;
            decoder.countDropsInto(drops);
        }

        private void reset(long at, long skipBeforeUs) {
            decoder.restart(skipBeforeUs);
            batch.clear();
            drops.clear();
            start = next = at;
            packets = 0;
            end = false;
            error = null;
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
    private final ArrayBlockingQueue<Part>[] full;
    private final ArrayBlockingQueue<Part>[] free;
    private final Thread[] workers;
    private long nextIndex;
    private Part current;
    private Work sequential;
    private volatile boolean stop;

    @SuppressWarnings("unchecked")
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
        full = new ArrayBlockingQueue[this.lanes];
        free = new ArrayBlockingQueue[this.lanes];
        workers = new Thread[this.lanes];
        for (int l = 0; l < this.lanes; l++) {
            full[l] = new ArrayBlockingQueue<>(DEPTH);
            free[l] = new ArrayBlockingQueue<>(DEPTH);
            // sized for a part's events up front (at most 64 Ki events), so that arrays do not
            // grow part by part after every open or seek
            for (int i = 0; i < DEPTH; i++) free[l].add(new Part(l, layout.newDecoder(), Math.max(1024, Math.min(batchEvents, 1 << 16))));
        }
    }

    /** The default number of lanes: two where there are two cores, else one. */
    static int defaultLanes() { return Math.min(2, Runtime.getRuntime().availableProcessors()); }

    /**
     * Starts decoding at the packet header at {@code position}, skipping elements before
     * {@code skipBeforeUs} (stopping a previous run).
     */
    void start(long position, long skipBeforeUs) {
        stopWorkers();
        if (current != null) {
            free[current.lane].add(current);
            current = null;
        }
        stop = false;
        nextIndex = 0;
        for (int l = 0; l < lanes; l++) {
            int lane = l;
            workers[l] = new Thread(() -> run(lane, position, skipBeforeUs), "aerkit-aedat4-lane-" + l);
            workers[l].setDaemon(true);
            workers[l].start();
        }
    }

    boolean running() { return workers[0] != null; }

    /** The next part in file order; valid until the following call. */
    Part next() throws IOException {
        if (current != null) free[current.lane].add(current);
        current = null;
        try {
            current = full[(int) (nextIndex % lanes)].take();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while reading " + path);
        }
        nextIndex++;
        return current;
    }

    /**
     * Decodes the complete packets of {@code part} again on this thread with {@code decoder} (the
     * consumer's, in sequence), appending to {@code into} and counting into {@code drops}.
     */
    void redecode(Part part, PacketDecoder decoder, Batch into, DropCounts drops) throws IOException {
        if (sequential == null) sequential = new Work();
        decoder.countDropsInto(drops);
        long pos = part.start;
        for (int i = 0; i < part.packets; i++) {
            long h = sequential.src.header(pos, false);
            int size = (int) h;
            sequential.decode(into, decoder, drops, pos, (int) (h >>> 32), size);
            pos += 8 + size;
        }
    }

    /** One thread's means of reading and decoding packets. */
    private final class Work implements AutoCloseable {
        final FileBytes src = new FileBytes(path, channel, layout.packetsEnd(), map);
        final Codec codec = new Codec(compression);
        final GrowableBytes raw = new GrowableBytes(1 << 16);
        final GrowableBytes unpacked = new GrowableBytes(1 << 16);

        /** Decodes the packet at {@code at} (header included) into {@code into}. */
        void decode(Batch into, PacketDecoder decoder, DropCounts drops, long at, int streamId, int size) throws IOException {
            int kind = layout.kind(streamId);
            if (kind < 0) {
                drops.increment(layout.skippedReason(streamId));
                return;
            }
            src.read(at + 8, size, raw);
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
                throw corrupt(at, e.at, e.getMessage());
            } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
                throw corrupt(at, 0, "offset outside the packet (" + e.getMessage() + ")");
            }
        }

        @Override
        public void close() {
            src.close();
            codec.close();
        }
    }

    private RecordingFormatException corrupt(long at, int inner, String msg) {
        boolean plain = compression == Compression.NONE;
        String where = plain ? "" : " (offset " + inner + " after decompression)";
        return new RecordingFormatException(path, plain ? at + 8 + inner : at, "corrupt packet FlatBuffer at byte " + at + where + ": " + msg);
    }

    private void run(int lane, long position, long skipBeforeUs) {
        try (Work work = new Work()) {
            long end = layout.packetsEnd();
            long pos = position;
            for (long index = 0; !stop; index++) {
                boolean mine = index % lanes == lane;
                Part part = null;
                if (mine) {
                    part = takeFree(lane);
                    if (part == null) return;
                    part.reset(pos, skipBeforeUs);
                }
                boolean last = false;
                Throwable error = null;
                long bytes = 0;
                try {
                    while (true) {
                        if (pos >= end) {
                            last = true;
                            break;
                        }
                        if (end - pos < 8) throw new RecordingFormatException(path, pos, "file ends inside a packet header (" + (end - pos) + " of 8 bytes)");
                        // another lane's packet is only stepped over: its header is peeked at, not mapped in
                        long h = work.src.header(pos, !mine);
                        int streamId = (int) (h >>> 32);
                        int size = (int) h;
                        checkSize(pos, streamId, size, end);
                        if (bytes > 0 && bytes + 8 + size > partBytes) break; // it starts the next part
                        if (mine) {
                            work.decode(part.batch, part.decoder, part.drops, pos, streamId, size);
                            part.packets++;
                        }
                        pos += 8 + size;
                        bytes += 8 + size;
                    }
                } catch (IOException | RuntimeException e) {
                    error = e;
                    last = true;
                } catch (InternalError e) {
                    // a fault in a mapping: the file shrank while it was read
                    error = new RecordingFormatException(path, pos, "the file changed while it was read (" + e.getMessage() + ")");
                    last = true;
                } catch (Error e) {
                    // e.g. out of memory: the reader rethrows it rather than waiting for this lane
                    error = e;
                    last = true;
                }
                if (!mine && last) {
                    // another lane's part holds the end or the damage and that lane reports it; this
                    // lane ends its own next part the same way, so the consumer never waits for a
                    // part that will not come (it stops at the first end it meets)
                    part = takeFree(lane);
                    if (part == null) return;
                    part.reset(pos, skipBeforeUs);
                    mine = true;
                }
                if (mine) {
                    part.next = pos;
                    part.end = last && error == null;
                    part.error = error;
                    if (!offerFull(lane, part)) return;
                }
                if (last) return;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private Part takeFree(int lane) throws InterruptedException {
        Part p = null;
        while (!stop && (p = free[lane].poll(20, TimeUnit.MILLISECONDS)) == null) {
            // every part of this lane is with the consumer: wait
        }
        return p;
    }

    private boolean offerFull(int lane, Part p) throws InterruptedException {
        while (!stop) {
            if (full[lane].offer(p, 20, TimeUnit.MILLISECONDS)) return true;
            // the consumer is behind: wait
        }
        free[lane].add(p);
        return false;
    }

    private void checkSize(long at, int streamId, int size, long end) throws RecordingFormatException {
        if (size < 0 || size > Codec.MAX_PACKET_BYTES) {
            throw new RecordingFormatException(path, at + 4, "impossible packet size " + Integer.toUnsignedString(size) + " (stream " + streamId + ")");
        }
        if (size > end - at - 8) {
            throw new RecordingFormatException(path, at, "packet of stream " + streamId + " declares " + size
                    + " bytes but only " + (end - at - 8) + " remain" + (layout.hasTable() ? " before the data table" : " in the file")
                    + " (truncated file?)");
        }
    }

    private void stopWorkers() {
        if (workers[0] == null) return;
        stop = true;
        boolean interrupted = false;
        for (int l = 0; l < lanes; l++) {
            while (workers[l].isAlive()) {
                drain(l);
                try {
                    workers[l].join(20);
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
            drain(l);
            workers[l] = null;
        }
        if (interrupted) Thread.currentThread().interrupt();
    }

    private void drain(int lane) {
        Part p;
        while ((p = full[lane].poll()) != null) free[lane].add(p);
    }

    @Override
    public void close() {
        stopWorkers();
        current = null;
        if (sequential != null) sequential.close();
        sequential = null;
    }
}
