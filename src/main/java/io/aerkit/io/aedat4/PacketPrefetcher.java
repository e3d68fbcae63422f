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
 * in place of the packet that caused it, after every packet before it. Memory: {@value #DEPTH}
 * packets in flight. Used by one consumer thread.
 */
final class PacketPrefetcher implements AutoCloseable {
    private static final int DEPTH = 4;

    /** One packet as the consumer receives it: the decompressed FlatBuffer, or skip/end/error. */
    static final class Packet {
        long at;
        int streamId;
        int size;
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
    private final ArrayBlockingQueue<Packet> full = new ArrayBlockingQueue<>(DEPTH);
    private final ArrayBlockingQueue<Packet> free = new ArrayBlockingQueue<>(DEPTH);
    private Thread worker;
    private volatile boolean stop;

    PacketPrefetcher(Path path, FileChannel channel, Compression compression, Layout layout) {
        this.path = path;
        this.channel = channel;
        this.compression = compression;
        this.layout = layout;
        for (int i = 0; i < DEPTH; i++) free.add(new Packet());
    }

    /** Starts reading at the packet header at {@code position} (stopping a previous run). */
    void start(long position) {
        stopWorker();
        stop = false;
        worker = new Thread(() -> run(position), "aerkit-aedat4-prefetch");
        worker.setDaemon(true);
        worker.start();
    }

    boolean running() { return worker != null; }

    /** The next packet; give it back with {@link #recycle} once decoded. */
    Packet next() throws IOException {
        try {
            return full.take();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted while reading " + path);
        }
    }

    void recycle(Packet p) { free.add(p); }

    private void run(long position) {
        try (Codec codec = new Codec(compression)) {
            long pos = position;
            while (!stop) {
                Packet p = free.poll(20, TimeUnit.MILLISECONDS);
                if (p == null) continue;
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
                while (!stop && !(queued = full.offer(p, 20, TimeUnit.MILLISECONDS))) {
                    // the consumer is behind: wait
                }
                if (!queued) {
                    free.add(p);
                    return;
                }
                if (p.end || p.error != null) return;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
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

    private void stopWorker() {
        if (worker == null) return;
        stop = true;
        boolean interrupted = false;
        while (worker.isAlive()) {
            Packet p;
            while ((p = full.poll()) != null) free.add(p);
            try {
                worker.join(20);
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        Packet p;
        while ((p = full.poll()) != null) free.add(p);
        worker = null;
        if (interrupted) Thread.currentThread().interrupt();
    }

    @Override
    public void close() { stopWorker(); }
}
