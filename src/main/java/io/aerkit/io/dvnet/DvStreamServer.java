package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.aedat4.Aedat4Stream;
import io.aerkit.io.aedat4.Compression;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedChannelException;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Serves one stream (events, frames, IMU or triggers: one server per stream, as DV's "Net TCP
 * Server") as a DV network stream that dv-processing's {@code NetworkReader} and DV read: each
 * client gets the header, then the packets from the moment it connected. Several clients at once;
 * each has a queue of {@value #CLIENT_QUEUE_PACKETS} packets and a sending thread, so a slow client
 * never blocks the chain: packets that find its queue full are dropped for it alone and counted.
 * {@link #send} encodes each packet once for all clients.
 */
public final class DvStreamServer implements AutoCloseable {
    /** Packets queued per client before the chain's newer packets are dropped for it. */
    static final int CLIENT_QUEUE_PACKETS = 256;
    /** Packets a client's thread writes with one (gathering) system call at most. */
    private static final int WRITE_GATHER_PACKETS = 16;

    /** The kinds of stream a server serves, as typeIdentifier and the option's word. */
    public enum Kind {
        EVENTS("EVTS", "events"), FRAMES("FRME", "frames"), IMU("IMUS", "imu"), TRIGGERS("TRIG", "triggers");

        final String type;
        final String word;

        Kind(String type, String word) {
            this.type = type;
            this.word = word;
        }

        public String word() { return word; }

        public static Kind parse(String w) {
            for (Kind k : values()) if (k.word.equals(w)) return k;
            throw new IllegalArgumentException("unknown stream kind '" + w + "' (events, frames, imu or triggers)");
        }
    }

    private final DvAddress address;
    private final Kind kind;
    private final ServerSocketChannel server;
    private final byte[] header;
    private final Aedat4Stream.Encoder encoder;
    private final List<Client> clients = new CopyOnWriteArrayList<>();
    private final List<Map<String, Object>> finished = new CopyOnWriteArrayList<>();
    private final Thread acceptor;
    private final AtomicLong packetsSent = new AtomicLong();
    private volatile boolean closed;
    /** At the end, how long each client may take to close its side before the server ends the stream. */
    private final long closeWaitMs;

    /** One connected client: its queue, its sender thread, what it was sent and dropped. */
    private final class Client implements Runnable {
        final SocketChannel ch;
        final String peer;
        final BlockingQueue<ByteBuffer> queue = new ArrayBlockingQueue<>(CLIENT_QUEUE_PACKETS);
        /** Packets queued for this client so far; with {@link #sent}, what it still holds (queued or being written). */
        final AtomicLong offered = new AtomicLong();
        final AtomicLong sent = new AtomicLong();
        final AtomicLong droppedPackets = new AtomicLong();
        final AtomicLong droppedEvents = new AtomicLong();
        volatile boolean gone;
        volatile String end = "connected";

        Client(SocketChannel ch) throws IOException {
            this.ch = ch;
            String p;
            try {
                p = String.valueOf(ch.getRemoteAddress());
            } catch (IOException e) {
                p = "?";
            }
            peer = p;
        }

        /** Queues {@code packet} (its own view of the shared bytes) or counts it dropped. */
        void offer(ByteBuffer packet, int events) {
            if (gone) return;
            if (queue.offer(packet.duplicate())) {
                offered.incrementAndGet();
            } else {
                droppedPackets.incrementAndGet();
                droppedEvents.addAndGet(events);
            }
        }

        @Override
        public void run() {
            try {
                ByteBuffer[] out = new ByteBuffer[WRITE_GATHER_PACKETS];
                out[0] = ByteBuffer.wrap(header);
                write(out, 1);
                java.util.List<ByteBuffer> more = new ArrayList<>(WRITE_GATHER_PACKETS);
                while (!closed || !queue.isEmpty()) {
                    ByteBuffer p = queue.poll(50, TimeUnit.MILLISECONDS);
                    if (p == null) continue;
                    // what else is queued goes in the same system call (fewer calls and wake-ups per byte)
                    out[0] = p;
                    more.clear();
                    queue.drainTo(more, WRITE_GATHER_PACKETS - 1);
                    int n = 1;
                    for (ByteBuffer m : more) out[n++] = m;
                    write(out, n);
                    java.util.Arrays.fill(out, 0, n, null);
                    sent.addAndGet(n);
                }
                end = "server closed";
                closeGracefully();
            } catch (IOException e) {
                end = "client left (" + e.getMessage() + ")";
            } catch (InterruptedException e) {
                end = "server closed";
            } finally {
                gone = true;
                try {
                    ch.close();
                } catch (IOException ignored) {
                    // closing
                }
                clients.remove(this);
                finished.add(report());
            }
        }

        /**
         * Ends the stream without losing its tail: waits up to {@link #closeWaitMs} for the client
         * to close its side (dv-processing 2.0.4's NetworkReader drops every packet it has queued
         * but not handed out once the server closes: seen here on loopback), then half-closes and
         * reads until the client closes (for at most as long again). Closing outright while the
         * client's own bytes are unread here would reset the connection, and a reset makes the
         * client's system drop what it received but did not read yet.
         */
        private void closeGracefully() throws IOException {
            ch.configureBlocking(false);
            try (java.nio.channels.Selector sel = java.nio.channels.Selector.open()) {
                ch.register(sel, java.nio.channels.SelectionKey.OP_READ);
                if (untilClientCloses(sel, closeWaitMs)) return;
                ch.shutdownOutput();
                untilClientCloses(sel, Math.max(closeWaitMs, 500));
            }
        }

        /** Reads (and ignores) what the client sends until it closes (true) or {@code ms} pass. */
        private boolean untilClientCloses(java.nio.channels.Selector sel, long ms) throws IOException {
            ByteBuffer junk = ByteBuffer.allocate(4096);
            long deadline = System.nanoTime() + ms * 1_000_000L;
            long left;
            while ((left = deadline - System.nanoTime()) > 0) {
                sel.select(Math.max(1, left / 1_000_000));
                sel.selectedKeys().clear();
                junk.clear();
                if (ch.read(junk) < 0) return true;
            }
            return false;
        }

        /** Writes {@code bs[0, n)} whole (direct buffers go to the socket with no copy through a temporary one). */
        private void write(ByteBuffer[] bs, int n) throws IOException {
            while (bs[n - 1].hasRemaining()) ch.write(bs, 0, n);
        }

        Map<String, Object> report() {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("peer", peer);
            m.put("packets_sent", sent.get());
            m.put("packets_dropped", droppedPackets.get());
            m.put("events_dropped", droppedEvents.get());
            m.put("status", end);
            return m;
        }
    }

    /** Listens on {@code address} (port 0: a free port, see {@link #address()}) for clients of a {@code kind} stream of sensor {@code g}. */
    public DvStreamServer(DvAddress address, Kind kind, SensorGeometry g, Compression compression) throws IOException {
        this(address, kind, g, compression, 0);
    }

    /**
     * As above; at the end, each client may take {@code closeWaitMs} to close its side before the
     * server closes (for clients that lose their queue when the server closes first, as
     * dv-processing's NetworkReader does); 0: the server closes as soon as a client was sent everything.
     */
    public DvStreamServer(DvAddress address, Kind kind, SensorGeometry g, Compression compression, long closeWaitMs) throws IOException {
        this.closeWaitMs = closeWaitMs;
        this.kind = kind;
        if (address.isUnix() && Files.exists(address.socket())) {
            throw new IOException("cannot listen on " + address + ": the file exists (remove it if it is a stale socket)");
        }
        server = address.bind();
        this.address = address.isUnix() ? address : address.withPort(((java.net.InetSocketAddress) server.getLocalAddress()).getPort());
        header = Aedat4Stream.serverHeader(kind.type, kind.word, g, compression);
        encoder = new Aedat4Stream.Encoder(compression);
        acceptor = new Thread(this::accept, "aerkit-stream-out " + this.address);
        acceptor.setDaemon(true);
        acceptor.start();
    }

    /** The address clients connect to (with the port given for port 0). */
    public DvAddress address() { return address; }

    public Kind kind() { return kind; }

    /**
     * The most packets a client holds now, queued or being written (a harness that must not
     * outrun its clients, or that reuses the bytes of a packet it sent, waits on it).
     */
    public int longestQueue() {
        long m = 0;
        for (Client c : clients) m = Math.max(m, c.offered.get() - c.sent.get());
        return (int) m;
    }

    /** Clients connected now. */
    public int clientCount() { return clients.size(); }

    private void accept() {
        while (!closed) {
            try {
                SocketChannel ch = server.accept();
                ch.configureBlocking(true);
                if (!address.isUnix()) ch.socket().setTcpNoDelay(true);
                Client c = new Client(ch);
                clients.add(c);
                Thread t = new Thread(c, "aerkit-stream-out client " + c.peer);
                t.setDaemon(true);
                t.start();
            } catch (ClosedChannelException e) {
                return;
            } catch (IOException e) {
                if (closed) return;
            }
        }
    }

    /**
     * Sends what of {@code b} this server serves: for an events server, {@code passed} (the
     * chain's output; may be null for none), else the batch's frames, IMU samples or triggers.
     * Never blocks. Call from one thread.
     */
    public void send(Batch b, EventPacket passed) {
        if (clients.isEmpty()) return;
        if (kind == Kind.EVENTS) {
            if (passed == null || passed.isEmpty()) return;
            for (int i = 0; i < passed.size(); i += Aedat4Stream.EVENTS_PER_PACKET) {
                int to = Math.min(passed.size(), i + Aedat4Stream.EVENTS_PER_PACKET);
                int n = to - i;
                encoder.events(passed.slice(i, to), p -> deliver(ByteBuffer.wrap(p), n));
            }
        } else {
            encoder.packets(b, kind.type, p -> deliver(ByteBuffer.wrap(p), 0));
        }
    }

    /**
     * Queues {@code packet} for every client as it is: a whole packet already framed and encoded
     * for this server's stream ({@code int32 streamId 0, int32 size, body} in its compression,
     * as {@link Aedat4Stream.Encoder} makes them) of {@code events} events. No encoding: the bytes
     * are shared by the clients' queues and must not change until every client has written them.
     * Never blocks. Call from one thread.
     */
    public void sendEncoded(byte[] packet, int events) {
        sendEncoded(ByteBuffer.wrap(packet), events);
    }

    /**
     * As {@link #sendEncoded(byte[], int)} for the packet at {@code [position, limit)} of
     * {@code packet}: a direct buffer is written to each client's socket as it is (no copy into
     * a temporary native buffer). The buffer's position and limit are not changed.
     */
    public void sendEncoded(ByteBuffer packet, int events) {
        if (clients.isEmpty()) return;
        deliver(packet, events);
    }

    private void deliver(ByteBuffer packet, int events) {
        packetsSent.incrementAndGet();
        for (Client c : clients) c.offer(packet, events);
    }

    /** Per client (connected now or gone): packets sent and dropped. */
    public List<Map<String, Object>> clientReport() {
        List<Map<String, Object>> l = new ArrayList<>(finished);
        for (Client c : clients) l.add(c.report());
        return l;
    }

    /** Packets handed to the clients' queues so far. */
    public long packets() { return packetsSent.get(); }

    /** Stops accepting; each client is sent what is queued for it (for at most {@code lingerMs}), then closed. */
    public void close(long lingerMs) {
        closed = true;
        try {
            server.close();
        } catch (IOException ignored) {
            // closing
        }
        long deadline = System.nanoTime() + lingerMs * 1_000_000;
        while (!clients.isEmpty() && System.nanoTime() < deadline) {
            try {
                Thread.sleep(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
        for (Client c : clients) {
            try {
                c.ch.close();
            } catch (IOException ignored) {
                // closing
            }
        }
        encoder.close();
        if (address.isUnix()) {
            try {
                Files.deleteIfExists(address.socket());
            } catch (IOException ignored) {
                // the socket file stays
            }
        }
    }

    @Override
    public void close() { close(2000); }

    @Override
    public String toString() { return String.format(Locale.ROOT, "%s (%s)", address, kind.word); }
}
