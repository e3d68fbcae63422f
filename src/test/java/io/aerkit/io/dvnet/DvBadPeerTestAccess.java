package io.aerkit.io.dvnet;

import io.aerkit.event.EventPacket;

import java.io.IOException;
import java.util.List;

/** The bad-peer tests' helpers, for tests in other packages. */
public final class DvBadPeerTestAccess {
    private DvBadPeerTestAccess() { }

    /** A one-client server sending {@code bytes}, then closing. */
    public static final class Peer implements AutoCloseable {
        private final DvBadPeerTest.Peer p;

        Peer(DvBadPeerTest.Peer p) { this.p = p; }

        public String address() { return p.address(); }

        @Override public void close() throws IOException { p.close(); }
    }

    public static Peer peer(byte[] bytes) throws IOException { return new Peer(new DvBadPeerTest.Peer(bytes, 0)); }
    public static byte[] header() { return DvBadPeerTest.header(); }
    public static List<byte[]> packets(EventPacket e) { return DvBadPeerTest.packets(e); }
    public static byte[] concat(byte[]... parts) { return DvBadPeerTest.concat(parts); }
}
