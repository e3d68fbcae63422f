package io.aerkit.io.dvnet;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.SocketAddress;
import java.net.StandardProtocolFamily;
import java.net.UnixDomainSocketAddress;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Where a DV network stream is: {@code tcp://HOST:PORT} (DV's "Net TCP Server", dv-processing's
 * {@code NetworkWriter(ip, port, stream)}) or {@code unix:/path/to/socket} (DV's "Net Socket
 * Server", {@code NetworkWriter(socketPath, stream)}). TLS is not supported.
 */
public record DvAddress(String host, int port, Path socket) {
    /** True when {@code arg} names a live stream rather than a file ({@code tcp://} or {@code unix:}, possibly several joined by commas). */
    public static boolean isLive(String arg) {
        return arg.startsWith("tcp://") || arg.startsWith("unix:");
    }

    /** Parses one address; IllegalArgumentException with the reason when it is not one. */
    public static DvAddress parse(String s) {
        String a = s.trim();
        if (a.startsWith("unix:")) {
            String p = a.substring(5);
            if (p.startsWith("//")) p = p.substring(2);
            if (p.isEmpty()) throw new IllegalArgumentException("'" + s + "': unix: needs a socket path, as unix:/tmp/dv.sock");
            return new DvAddress(null, -1, Path.of(p));
        }
        if (!a.startsWith("tcp://")) throw new IllegalArgumentException("'" + s + "' is not a stream address (tcp://HOST:PORT or unix:/path/to/socket)");
        String hp = a.substring(6);
        if (hp.endsWith("/")) hp = hp.substring(0, hp.length() - 1);
        int colon = hp.lastIndexOf(':');
        if (colon <= 0 || colon == hp.length() - 1) throw new IllegalArgumentException("'" + s + "': tcp:// needs HOST:PORT, as tcp://127.0.0.1:7777");
        String host = hp.substring(0, colon);
        if (host.startsWith("[") && host.endsWith("]")) host = host.substring(1, host.length() - 1);
        int port;
        try {
            port = Integer.parseInt(hp.substring(colon + 1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + s + "': port '" + hp.substring(colon + 1) + "' is not a number");
        }
        if (port < 0 || port > 65535) throw new IllegalArgumentException("'" + s + "': port " + port + " is outside 0..65535");
        return new DvAddress(host, port, null);
    }

    /** Parses a comma-separated list of addresses (one server per stream: events, frames, IMU, ...). */
    public static List<DvAddress> parseList(String s) {
        List<DvAddress> l = new ArrayList<>();
        for (String part : s.split(",")) if (!part.isBlank()) l.add(parse(part));
        if (l.isEmpty()) throw new IllegalArgumentException("'" + s + "' names no stream");
        return l;
    }

    public boolean isUnix() { return socket != null; }

    SocketAddress socketAddress() {
        return isUnix() ? UnixDomainSocketAddress.of(socket) : new InetSocketAddress(host, port);
    }

    /** A client channel to this address, not yet connected. */
    SocketChannel openClient() throws IOException {
        return isUnix() ? SocketChannel.open(StandardProtocolFamily.UNIX) : SocketChannel.open();
    }

    /** A server channel bound to this address. */
    ServerSocketChannel bind() throws IOException {
        ServerSocketChannel s = isUnix() ? ServerSocketChannel.open(StandardProtocolFamily.UNIX) : ServerSocketChannel.open();
        try {
            s.bind(socketAddress());
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot listen on " + this + ": " + e.getMessage(), e);
        }
        return s;
    }

    /** The same address with the port a server was given (for port 0). */
    DvAddress withPort(int p) { return isUnix() ? this : new DvAddress(host, p, null); }

    @Override
    public String toString() {
        return isUnix() ? "unix:" + socket : "tcp://" + (host.contains(":") ? "[" + host + "]" : host) + ":" + port;
    }
}
