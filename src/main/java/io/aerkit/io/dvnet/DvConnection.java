package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingFormatException.Kind;
import io.aerkit.io.aedat4.Aedat4Stream;

import java.io.EOFException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * One client connection to a DV network stream server, read on its own thread: the header (checked
 * again on every reconnection: a different sensor or different streams is an error), then packets
 * decoded into batches and queued for the reader ({@link DvStreamReader}). Memory is bounded: the
 * queue holds at most {@link LiveOptions#queuePackets} packets, and a packet's declared size is
 * checked against {@link Aedat4Stream#MAX_PACKET_BYTES} before anything is read into it.
 */
final class DvConnection implements Runnable {
    /** What the reader takes from the queue: a decoded packet, or the end (with an error, or null at a clean end). */
    record Chunk(Batch batch, long arrivalNanos, IOException error, boolean end) { }

    private static final long FIRST_BACKOFF_MS = 50;
    private static final long MAX_BACKOFF_MS = 1000;
    /** The read buffer's first size: 8 packets of 32,768 events (DV's own packets are far smaller). */
    static final int READ_BUFFER_BYTES = 4 << 20;

    final DvAddress address;
    final String name;
    private final LiveOptions options;
    private final Runnable signal;
    final BlockingQueue<Chunk> queue;
    /** Batches the reader gave back, to decode into again. */
    final BlockingQueue<Batch> free;
    private final DropCounts drops = new DropCounts();
    private final List<String> log = new ArrayList<>();
    /**
     * The connection's bytes as they were read, in read mode: [position, limit) received and not
     * parsed yet. Direct, so the socket reads into it with no copy through a temporary native
     * buffer, and an uncompressed packet is decoded where it lies; one read takes whatever the
     * socket holds (several packets when the chain was busy). It grows (doubling, up to one whole
     * packet of {@link Aedat4Stream#MAX_PACKET_BYTES}) only when it is full of received bytes, so
     * a size claimed but not sent costs nothing.
     */
    private ByteBuffer in = emptyBuffer(READ_BUFFER_BYTES);
    /** System.nanoTime() of the last read that brought bytes: the arrival of a packet it completed. */
    private long lastReadNanos;
    private Aedat4Stream.Header header;
    private Aedat4Stream.Decoder decoder;
    private SocketChannel channel;
    private volatile Selector selector;
    /** Bytes received on the current connection (the offset errors name, with the buffered ones: the parse position). */
    private long received;
    private long packets;
    private long bytes;
    private int reconnects;
    private volatile boolean stopping;
    /** The reader was closed: nobody takes from the queue any more. */
    private volatile boolean closed;
    private Thread thread;

    DvConnection(DvAddress address, LiveOptions options, Runnable signal) {
        this.address = address;
        this.name = address.toString();
        this.options = options;
        this.signal = signal;
        queue = new ArrayBlockingQueue<>(options.queuePackets() + 1);
        free = new ArrayBlockingQueue<>(options.queuePackets() + 2);
    }

    Aedat4Stream.Header header() { return header; }

    /** Connects and reads the header, retrying within the reconnect time; the error of the last attempt otherwise. */
    void open() throws IOException {
        IOException last = null;
        long deadline = System.nanoTime() + (long) (options.reconnectSeconds() * 1e9);
        long backoff = FIRST_BACKOFF_MS;
        while (true) {
            try {
                connect();
                log("connected");
                return;
            } catch (RecordingFormatException e) {
                closeChannel();
                throw e; // a bad header does not get better
            } catch (IOException e) {
                closeChannel();
                last = e;
            }
            if (stopping || System.nanoTime() + backoff * 1_000_000 > deadline) break;
            sleep(backoff);
            backoff = Math.min(MAX_BACKOFF_MS, backoff * 2);
        }
        throw new IOException(name + ": cannot connect: " + message(last), last);
    }

    void start() {
        thread = new Thread(this, "aerkit-live " + name);
        thread.setDaemon(true);
        thread.start();
    }

    /** Ends the connection: what was queued stays to be read, then the end. */
    void stop() {
        stopping = true;
        // the connection's thread ends at the next packet boundary (so the packet it is reading is
        // not lost) and closes its own channel: wake it where it waits for bytes
        Selector sel = selector;
        if (sel != null) sel.wakeup();
        if (thread == null) closeChannel();
    }

    /** Stops, and forgets what is queued. */
    void close() {
        closed = true;
        stop();
        queue.clear();
        if (thread != null) thread.interrupt();
    }

    void join(long ms) throws InterruptedException {
        if (thread != null) thread.join(ms);
    }

    @Override
    public void run() {
        IOException error = null;
        try {
            while (!stopping) {
                IOException lost = readPackets();
                if (stopping) break;
                if (lost instanceof RecordingFormatException f && f.kind() == Kind.DAMAGED) {
                    error = f; // a bad peer: no retry
                    break;
                }
                log("lost: " + lost.getMessage());
                if (!reconnect()) {
                    // the server is gone: a clean end at a packet boundary, else what was lost
                    if (!(lost instanceof EOFException)) error = lost;
                    break;
                }
            }
        } catch (IOException e) {
            error = e;
        } catch (InterruptedException e) {
            // stopped
        } catch (RuntimeException | Error e) {
            error = new IOException(name + ": " + e, e);
        } finally {
            closeChannel();
            if (decoder != null) decoder.close();
        }
        if (error != null) log("failed: " + error.getMessage());
        else log(stopping ? "stopped" : "ended");
        putEnd(new Chunk(null, System.nanoTime(), error, true));
    }

    private void putEnd(Chunk c) {
        // the queue keeps a place beyond the packets' for the end; wait while the reader drains it
        while (!closed) {
            try {
                if (queue.offer(c, 50, TimeUnit.MILLISECONDS)) break;
            } catch (InterruptedException e) {
                // stopping: the end must still be queued
            }
        }
        signal.run();
    }

    /**
     * Reads packets until the connection ends; returns why: an EOFException at a packet
     * boundary, a truncation (the peer went away inside a packet, or stalled), a broken connection,
     * or a RecordingFormatException of kind DAMAGED for content that is not a DV stream.
     */
    private IOException readPackets() throws InterruptedException {
        try {
            // after stop, the packets already read whole are still decoded (nothing read is lost)
            while (!stopping || (!closed && wholePacketBuffered())) {
                long at = received - in.remaining();
                if (!need(8, true)) return new EOFException(name + ": the server closed the connection");
                int p = in.position();
                int streamId = in.getInt(p);
                int size = in.getInt(p + 4);
                if (!decoder.declares(streamId)) {
                    throw RecordingFormatException.ofStream(name, at, Kind.DAMAGED, "packet header names stream " + streamId
                            + ", which the stream's header does not declare (not a DV stream, or out of step)", null);
                }
                if (size < 0 || size > Aedat4Stream.MAX_PACKET_BYTES) {
                    throw RecordingFormatException.ofStream(name, at, Kind.DAMAGED, "packet declares " + Integer.toUnsignedString(size)
                            + " bytes, over the limit of " + Aedat4Stream.MAX_PACKET_BYTES, null);
                }
                try {
                    need(8 + size, false);
                } catch (EOFException e) {
                    throw RecordingFormatException.ofStream(name, at, Kind.TRUNCATED, "the connection ended " + (received - at - 8)
                            + " bytes into a packet of " + size + " bytes (packet lost)", null);
                }
                p = in.position(); // need() may have moved the bytes
                long arrival = lastReadNanos;
                Batch b = free.poll();
                if (b == null) b = new Batch();
                b.clear();
                boolean kept;
                synchronized (this) {
                    try {
                        kept = decoder.decode(streamId, in.slice(p + 8, size).order(ByteOrder.LITTLE_ENDIAN), size, b);
                    } catch (Aedat4Stream.FormatProblem e) {
                        throw RecordingFormatException.ofStream(name, at, Kind.DAMAGED, "packet of stream " + streamId + ", " + size + " bytes: "
                                + e.getMessage(), e.getCause());
                    }
                    packets++;
                    bytes += 8 + size;
                }
                in.position(p + 8 + size);
                if (!kept || b.isEmpty()) continue;
                offer(new Chunk(b, arrival, null, false));
            }
            return new EOFException(name + ": stopped");
        } catch (RecordingFormatException e) {
            return e;
        } catch (IOException e) {
            return stopping ? new EOFException(name + ": stopped") : new IOException(name + ": connection lost at byte " + received + ": " + message(e), e);
        } catch (java.nio.channels.ClosedSelectorException e) {
            if (stopping) return new EOFException(name + ": stopped");
            throw e;
        }
    }

    private void offer(Chunk c) throws InterruptedException {
        if (options.overflow() == LiveOptions.Overflow.DROP) {
            if (queue.remainingCapacity() <= 1 || !queue.offer(c)) {
                synchronized (this) {
                    drops.increment("live_overflow_packets");
                    drops.add("live_overflow_events", c.batch().events().size());
                    drops.add("live_overflow_frames", c.batch().frames().size());
                    drops.add("live_overflow_imu", c.batch().imu().size());
                    drops.add("live_overflow_triggers", c.batch().triggers().size());
                }
                free.offer(c.batch());
                return;
            }
        } else {
            // block: wait for the chain (leaving the last place for the end)
            while (!stopping) {
                if (queue.remainingCapacity() > 1 && queue.offer(c)) break;
                synchronized (queue) {
                    queue.wait(5);
                }
            }
            if (stopping && !queue.contains(c)) {
                // stopped while waiting: keep the packet anyway (nothing read is lost on Ctrl-C)
                while (!closed && !queue.offer(c, 50, TimeUnit.MILLISECONDS)) {
                    signal.run();
                }
            }
        }
        signal.run();
    }

    private boolean wholePacketBuffered() {
        if (in.remaining() < 8) return false;
        int size = in.getInt(in.position() + 4);
        return size >= 0 && in.remaining() - 8 >= size;
    }

    /** Wakes a connection blocked on a full queue (the reader took something). */
    void taken() {
        synchronized (queue) {
            queue.notifyAll();
        }
    }

    private boolean reconnect() throws IOException, InterruptedException {
        if (options.reconnectSeconds() <= 0) return false;
        long deadline = System.nanoTime() + (long) (options.reconnectSeconds() * 1e9);
        long backoff = FIRST_BACKOFF_MS;
        while (!stopping) {
            if (System.nanoTime() + backoff * 1_000_000 > deadline) return false;
            Thread.sleep(backoff);
            backoff = Math.min(MAX_BACKOFF_MS, backoff * 2);
            Aedat4Stream.Header before = header;
            try {
                connect();
            } catch (RecordingFormatException e) {
                throw e;
            } catch (IOException e) {
                closeChannel();
                continue;
            }
            String diff = before.differenceFrom(header);
            if (diff != null) {
                throw RecordingFormatException.ofStream(name, 0, Kind.DAMAGED, "on reconnection the stream's header is not the one before: " + diff, null);
            }
            synchronized (this) {
                reconnects++;
            }
            log("reconnected");
            return true;
        }
        return false;
    }

    private void connect() throws IOException {
        closeChannel();
        received = 0;
        in.clear().flip();
        channel = address.openClient();
        // blocking connect (local or LAN servers answer at once or refuse)
        channel.connect(address.socketAddress());
        channel.configureBlocking(false);
        selector = Selector.open();
        channel.register(selector, SelectionKey.OP_READ);
        if (!need(4, true)) throw new EOFException(name + ": the server closed the connection before sending its header");
        int n = in.getInt(in.position());
        if (n < 8 || n > Aedat4Stream.MAX_HEADER_BYTES) {
            throw RecordingFormatException.ofStream(name, 0, Kind.DAMAGED, "not a DV network stream: the header length is "
                    + Integer.toUnsignedString(n) + " (a DV stream starts with the IOHeader's length, 8.." + Aedat4Stream.MAX_HEADER_BYTES
                    + "; first bytes " + hex(in, 4) + ")", null);
        }
        try {
            need(4 + n, false);
        } catch (EOFException e) {
            throw RecordingFormatException.ofStream(name, 4, Kind.DAMAGED, "the connection ended inside the " + n + "-byte IOHeader", null);
        }
        byte[] h = new byte[n];
        in.get(in.position() + 4, h);
        in.position(in.position() + 4 + n);
        Aedat4Stream.Header parsed;
        try {
            parsed = Aedat4Stream.Header.parse(h, n);
        } catch (Aedat4Stream.FormatProblem e) {
            throw RecordingFormatException.ofStream(name, 4 + e.at, Kind.DAMAGED, "not a DV network stream: " + e.getMessage(), e.getCause());
        }
        if (header == null || decoder == null || parsed.compression() != header.compression()) {
            if (decoder != null) decoder.close();
            decoder = new Aedat4Stream.Decoder(parsed, drops);
        }
        header = parsed;
    }

    /**
     * Makes {@code n} bytes available in {@link #in} from its position, reading as much as the
     * socket holds each time. False when the peer closed before any byte was buffered and
     * {@code boundary} (a clean end between packets); an EOFException when it closed with fewer
     * bytes; a stall after {@link LiveOptions#stallSeconds} with no byte.
     */
    private boolean need(int n, boolean boundary) throws IOException {
        if (in.remaining() >= n) return true;
        long stallNanos = (long) (options.stallSeconds() * 1e9);
        long lastByte = System.nanoTime();
        while (in.remaining() < n) {
            makeRoom(n);
            int pos = in.position();
            in.position(in.limit()).limit(in.capacity());
            int r;
            try {
                r = channel.read(in);
            } finally {
                in.limit(in.position()).position(pos);
            }
            if (r < 0) {
                if (boundary && !in.hasRemaining()) return false;
                throw new EOFException(name + ": the connection ended");
            }
            if (r > 0) {
                received += r;
                lastByte = lastReadNanos = System.nanoTime();
                continue;
            }
            long left = stallNanos - (System.nanoTime() - lastByte);
            if (left <= 0) {
                throw RecordingFormatException.ofStream(name, received, Kind.TRUNCATED, String.format(Locale.ROOT,
                        "the server stalled: no data for %.1f s%s", options.stallSeconds(), boundary && !in.hasRemaining() ? "" : " inside a packet"), null);
            }
            selector.select(Math.max(1, left / 1_000_000));
            selector.selectedKeys().clear();
            if (stopping) throw new EOFException(name + ": stopped");
        }
        return true;
    }

    /**
     * Room after the buffered bytes to read towards {@code n} of them: the buffered bytes move to
     * the front when the space after them is short of {@code n}; the buffer doubles (at most to
     * {@code n}) only when the bytes already received fill it.
     */
    private void makeRoom(int n) {
        if (in.position() + (long) n <= in.capacity() && in.limit() < in.capacity()) return;
        if (in.remaining() == in.capacity()) {
            ByteBuffer bigger = emptyBuffer((int) Math.min(n, 2L * in.capacity()));
            bigger.limit(in.remaining());
            bigger.put(0, in, in.position(), in.remaining());
            in = bigger;
        } else {
            in.compact().flip();
        }
    }

    private static ByteBuffer emptyBuffer(int capacity) {
        ByteBuffer b = ByteBuffer.allocateDirect(capacity).order(ByteOrder.LITTLE_ENDIAN);
        b.limit(0);
        return b;
    }

    private void closeChannel() {
        try {
            if (selector != null) selector.close();
        } catch (IOException ignored) {
            // closing
        }
        try {
            if (channel != null) channel.close();
        } catch (IOException ignored) {
            // closing
        }
    }

    private synchronized void log(String what) {
        log.add(String.format(Locale.ROOT, "%tT.%<tL %s", System.currentTimeMillis(), what));
    }

    /** Drops counted by this connection's decoder and queue, added into {@code into}. */
    synchronized void addDropsTo(DropCounts into) { into.addAll(drops); }

    synchronized long packets() { return packets; }
    synchronized long bytes() { return bytes; }
    synchronized int reconnects() { return reconnects; }
    synchronized List<String> log() { return List.copyOf(log); }

    private static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static String hex(ByteBuffer b, int n) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < n; i++) sb.append(String.format(Locale.ROOT, "%02x", b.get(b.position() + i)));
        return sb.toString();
    }

    private static String message(Throwable e) {
        if (e == null) return "no attempt";
        String m = e.getMessage();
        return m == null ? e.getClass().getSimpleName() : m;
    }
}
