package io.aerkit.io.aedat4;

import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * Reads and decompresses the packets of one AEDAT 4.0 file on a worker thread, a few packets
 * ahead of the reader: on two cores, decompression (or, uncompressed, the page faults of the
 * file read) overlaps with the FlatBuffer decoding. Packets arrive in file order; an error arrives
 * in place of the packet that caused it, after every packet before it. Each packet is a complete
 * LZ4 or ZSTD frame, so compressed packets can be decompressed by several lanes in parallel. Memory:
 * {@value #DEPTH} packets in flight per lane. Used by one consumer thread.
 */
final class PacketPrefetcher implements AutoCloseable {
    private static final int DEPTH = 4;
    /** System property: decompression lanes (threads) for compressed files, 1..8 (default 1). */
    static final String LANES_PROPERTY = "aerkit.aedat4.lanes";

    /** One packet as the consumer receives it: the decompressed FlatBuffer, or skip/end/error. */
    static final class Packet {
        long at;
        int streamId;
        int size;
        int lane;
        boolean decode;
        boolean end;
        Throwable error;
        int len;
        final GrowableBytes raw = new GrowableBytes(1 << 16);
        final GrowableBytes unpacked = new GrowableBytes(1 << 16);
        ByteBuffer data;
    }

    /** What the worker needs to know about the file. */
    interface Layout {
        long packetsEnd();
        boolean hasTable();
        boolean decoded(int streamId);
    }

    private final Path path;
    private final FileChannel channel;
    private final Compression compression;
    private final Layout layout;
    /** Worker lanes: lane k decompresses packets k, k + lanes, ... (packets are independent frames). */
    private final int lanes;
    private final ArrayBlockingQueue<Packet>[] full;
    private final ArrayBlockingQueue<Packet>[] free;
    private final Thread[] workers;
    private long nextIndex;
    private volatile boolean stop;

    @SuppressWarnings("unchecked")
    PacketPrefetcher(Path path, FileChannel channel, Compression compression, Layout layout) {
        this.path = path;
        this.channel = channel;
        this.compression = compression;
        this.layout = layout;
        // one lane by default: on this shared 2-core machine a second decompression lane measured
        // no faster; on an idle multi-core machine -Daerkit.aedat4.lanes=2 lets two cores decompress
        // (docs/formats.md, "AEDAT 4.0")
        lanes = compression == Compression.NONE ? 1 : Math.max(1, Math.min(8, Integer.getInteger(LANES_PROPERTY, 1)));
        full = new ArrayBlockingQueue[lanes];
        free = new ArrayBlockingQueue[lanes];
        workers = new Thread[lanes];
        for (int l = 0; l < lanes; l++) {
            full[l] = new ArrayBlockingQueue<>(DEPTH);
            free[l] = new ArrayBlockingQueue<>(DEPTH);
            for (int i = 0; i < DEPTH; i++) {
                Packet p = new Packet();
                p.lane = l;
                free[l].add(p);
            }
        }
    }

    /** Starts reading at the packet header at {@code position} (stopping a previous run). */
    void start(long position) {
        stopWorkers();
        stop = false;
        nextIndex = 0;
        for (int l = 0; l < lanes; l++) {
            int lane = l;
            workers[l] = new Thread(() -> run(lane, position), "aerkit-aedat4-prefetch-" + l);
            workers[l].setDaemon(true);
            workers[l].start();
        }
    }

    boolean running() { return workers[0] != null; }

    /** The next packet in file order; give it back with {@link #recycle} once decoded. */
    Packet next() throws IOException {
        try {
            Packet p = full[(int) (nextIndex % lanes)].take();
            nextIndex++;
            return p;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while reading " + path);
        }
    }

    void recycle(Packet p) { free[p.lane].add(p); }

    private void run(int lane, long position) {
        ByteBuffer hdr = ByteBuffer.allocate(8).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        try (Codec codec = new Codec(compression)) {
            long pos = position;
            for (long index = 0; !stop; index++) {
                if (index % lanes != lane) {
                    // another lane's packet: only step over it; at the end or at damage, the
                    // packet's own lane reports, so this lane just stops
                    long next = skip(pos, hdr);
                    if (next < 0) return;
                    pos = next;
                    continue;
                }
                Packet p = null;
                while (!stop && (p = free[lane].poll(20, TimeUnit.MILLISECONDS)) == null) {
                    // every packet of this lane is with the consumer: wait
                }
                if (p == null) return;
                p.error = null;
                p.end = false;
                p.decode = false;
                p.at = pos;
                try {
                    pos = fill(p, pos, codec);
                } catch (IOException | RuntimeException e) {
                    p.error = e;
                }
                boolean queued = false;
                while (!stop && !(queued = full[lane].offer(p, 20, TimeUnit.MILLISECONDS))) {
                    // the consumer is behind: wait
                }
                if (!queued) {
                    free[lane].add(p);
                    return;
                }
                if (p.end || p.error != null) return;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Offset of the packet after the one at {@code at}, or -1 at the end or when its header is bad. */
    private long skip(long at, ByteBuffer hdr) {
        long end = layout.packetsEnd();
        if (end - at < 8) return -1;
        try {
            hdr.clear();
            while (hdr.hasRemaining()) if (channel.read(hdr, at + hdr.position()) < 0) return -1;
        } catch (IOException e) {
            return -1;
        }
        int size = hdr.getInt(4);
        if (size < 0 || size > Codec.MAX_PACKET_BYTES || size > end - at - 8) return -1;
        return at + 8 + size;
    }

    /** Fills {@code p} with the packet at {@code at}; returns the next packet's offset. */
    private long fill(Packet p, long at, Codec codec) throws IOException {
        long end = layout.packetsEnd();
        if (at >= end) {
            p.end = true;
            return at;
        }
        if (end - at < 8) throw new RecordingFormatException(path, at, "file ends inside a packet header (" + (end - at) + " of 8 bytes)");
        ByteBuffer w = readFully(at, 8, p.raw);
        int h = 0;
        int streamId = w.getInt(h);
        int size = w.getInt(h + 4);
        if (size < 0 || size > Codec.MAX_PACKET_BYTES) {
            throw new RecordingFormatException(path, at + 4, "impossible packet size " + Integer.toUnsignedString(size) + " (stream " + streamId + ")");
        }
        if (size > end - at - 8) {
            throw new RecordingFormatException(path, at, "packet of stream " + streamId + " declares " + size
                    + " bytes but only " + (end - at - 8) + " remain" + (layout.hasTable() ? " before the data table" : " in the file")
                    + " (truncated file?)");
        }
        p.streamId = streamId;
        p.size = size;
        if (!layout.decoded(streamId)) return at + 8 + size;
        p.decode = true;
        // positional reads straight into the packet's heap array: decoding loops over a heap array
        // run about twice as fast as over a mapped (direct) buffer, and no mapping outlives its use
        readFully(at + 8, size, p.raw);
        if (compression == Compression.NONE) {
            p.data = p.raw.buffer();
            p.len = size;
        } else {
            try {
                p.len = codec.decompress(p.raw.array(), 0, size, p.unpacked);
            } catch (Codec.DecodeException e) {
                throw new RecordingFormatException(path, at + 8 + e.at, "undecodable " + compression + " packet of "
                        + size + " bytes at byte " + at + ": " + e.getMessage());
            }
            p.data = p.unpacked.buffer();
        }
        return at + 8 + size;
    }

    /** Reads {@code n} bytes at {@code offset} into {@code into} from 0 (they lie in the file). */
    private ByteBuffer readFully(long offset, int n, GrowableBytes into) throws IOException {
        into.ensure(n);
        ByteBuffer b = ByteBuffer.wrap(into.array(), 0, n);
        while (b.hasRemaining()) {
            int r = channel.read(b, offset + b.position());
            if (r < 0) throw new RecordingFormatException(path, offset + b.position(), "file ended while reading (was it truncated during the read?)");
        }
        return into.buffer();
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
        Packet p;
        while ((p = full[lane].poll()) != null) free[lane].add(p);
    }

    @Override
    public void close() { stopWorkers(); }
}
