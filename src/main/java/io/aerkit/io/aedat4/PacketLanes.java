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
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * Reads, decompresses and decodes the packets of one AEDAT 4.0 file on worker threads ("lanes"),
 * ahead of the reader. The packets are grouped into parts of consecutive packets of about a batch of
 * events. A free lane claims the next part: under a lock it reads the headers of the part's packets
 * (positional reads of 8 bytes, so the claim is short), then it reads, decompresses and decodes the
 * packets into a {@link Batch} of the part's own, outside the lock. The consumer takes the parts in
 * file order. Parts are claimed, not dealt out in turn, so a lane the operating system holds back
 * (on a busy machine) delays one part, not every other one.
 *
 * <p>Each part is decoded from a fresh ordering state. The consumer checks with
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
        /** A decoder of this file's sensor that counts its drops into {@code drops}. */
        PacketDecoder newDecoder(DropCounts drops);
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
        }

        private void add(long at, int streamId, int size) {
            if (count == offsets.length) {
                offsets = Arrays.copyOf(offsets, count * 2);
                streams = Arrays.copyOf(streams, count * 2);
                sizes = Arrays.copyOf(sizes, count * 2);
            }
            offsets[count] = at;
            streams[count] = streamId;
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
    private final ArrayBlockingQueue<Part> free;
    private final int partCapacity;
    /** Parts made so far (at most ready.length); guarded by free. */
    private int partsMade;
    /** Decoded parts waiting for the consumer, part i in slot i % length (guarded by itself). */
    private final Part[] ready;
    private final Thread[] workers;
    /** Guards the claim state: the next part's index and first packet, and whether the packets ended. */
    private final Object claimLock = new Object();
    private long claimIndex;
    private long claimPos;
    private boolean claimedAll;
    private long skipBeforeUs;
    /** Reads the headers while claiming (positional reads; used under claimLock only). */
    private FileBytes claimSrc;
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
        free = new ArrayBlockingQueue<>(parts);
        ready = new Part[parts];
        // sized for a part's events up front (at most 64 Ki events), so that arrays do not grow
        // part by part; made by the lanes when first needed, so that opening a file stays cheap
        partCapacity = Math.max(1024, Math.min(batchEvents, 1 << 16));
        workers = new Thread[this.lanes];
        claimSrc = new FileBytes(path, channel, layout.packetsEnd(), false);
    }

    /** The default number of lanes: two where there are two cores, else one. */
    static int defaultLanes() { return Math.min(2, Runtime.getRuntime().availableProcessors()); }

    /**
     * Starts decoding at the packet header at {@code position}, skipping elements before
     * {@code skipBeforeUs} (stopping a previous run).
     */
    void start(long position, long skipBeforeUs) {
        stopWorkers();
        if (current != null) free.add(current);
        current = null;
        synchronized (ready) {
            for (int i = 0; i < ready.length; i++) {
                if (ready[i] != null) free.add(ready[i]);
                ready[i] = null;
            }
        }
        synchronized (claimLock) {
            claimIndex = 0;
            claimPos = position;
            claimedAll = false;
            this.skipBeforeUs = skipBeforeUs;
        }
        stop = false;
        nextIndex = 0;
        for (int l = 0; l < lanes; l++) {
            workers[l] = new Thread(this::run, "aerkit-aedat4-lane-" + l);
            workers[l].setDaemon(true);
            workers[l].start();
        }
    }

    boolean running() { return workers[0] != null; }

    /** The next part in file order; valid until the following call. */
    Part next() throws IOException {
        if (current != null) free.add(current);
        current = null;
        int slot = (int) (nextIndex % ready.length);
        try {
            synchronized (ready) {
                Part p;
                while ((p = ready[slot]) == null || p.index != nextIndex) ready.wait();
                ready[slot] = null;
                current = p;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while reading " + path);
        }
        nextIndex++;
        return current;
    }

    /**
     * Decodes the complete packets of {@code part} again on this thread with {@code decoder} (the
     * consumer's, in sequence), appending to {@code into}; packets of skipped streams are counted
     * into {@code drops} (the decoder counts its own drops where it was made to).
     */
    void redecode(Part part, PacketDecoder decoder, Batch into, DropCounts drops) throws IOException {
        if (sequential == null) sequential = new Work();
        for (int i = 0; i < part.packets; i++) {
            sequential.decode(into, decoder, drops, part.offsets[i], part.streams[i], part.sizes[i]);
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

    private void run() {
        try (Work work = new Work()) {
            while (!stop) {
                Part part = takeFree();
                if (part == null) return;
                if (!claim(part)) {
                    free.add(part);
                    return;
                }
                decode(part, work);
                synchronized (ready) {
                    ready[(int) (part.index % ready.length)] = part;
                    ready.notifyAll();
                }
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
                    long h = claimSrc.header(pos, true);
                    int streamId = (int) (h >>> 32);
                    int size = (int) h;
                    checkSize(pos, streamId, size, end);
                    if (bytes > 0 && bytes + 8 + size > partBytes) break; // it starts the next part
                    part.add(pos, streamId, size);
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

    /** Decodes the claimed packets of {@code part}; damage ends the part there. */
    private void decode(Part part, Work work) {
        int i = 0;
        try {
            for (; i < part.count; i++) {
                work.decode(part.batch, part.decoder, part.drops, part.offsets[i], part.streams[i], part.sizes[i]);
                part.packets++;
            }
            return;
        } catch (IOException | RuntimeException e) {
            part.error = e;
        } catch (InternalError e) {
            // a fault in a mapping: the file shrank while it was read
            part.error = new RecordingFormatException(path, part.offsets[i], "the file changed while it was read (" + e.getMessage() + ")");
        } catch (Error e) {
            // e.g. out of memory: the reader rethrows it rather than waiting for this lane
            part.error = e;
        }
        part.end = false;
    }

    private Part takeFree() throws InterruptedException {
        synchronized (free) {
            if (free.isEmpty() && partsMade < ready.length) {
                partsMade++;
                return new Part(layout, partCapacity);
            }
        }
        Part p = null;
        while (!stop && (p = free.poll(20, TimeUnit.MILLISECONDS)) == null) {
            // every part is decoded and waiting for the consumer: wait
        }
        return p;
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
                try {
                    workers[l].join(20);
                } catch (InterruptedException e) {
                    interrupted = true;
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
