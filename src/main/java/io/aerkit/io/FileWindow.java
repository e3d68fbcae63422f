package io.aerkit.io;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * A sliding window over a file for binary decoders: a heap ByteBuffer refilled from a FileChannel,
 * with the absolute file offset of the buffer's position always known (for error messages and
 * indexes). Memory is the window size, whatever the file size.
 */
public final class FileWindow implements Closeable {
    private final FileChannel channel;
    private final ByteBuffer buf;
    private final long size;
    /** File offset of buf index 0. */
    private long base;

    public FileWindow(Path path, int windowBytes, ByteOrder order) throws IOException {
        channel = FileChannel.open(path, StandardOpenOption.READ);
        size = channel.size();
        buf = ByteBuffer.allocate(windowBytes).order(order);
        buf.limit(0);
    }

    /** Total file size in bytes. */
    public long size() { return size; }

    /** Absolute file offset of the next unread byte. */
    public long position() { return base + buf.position(); }

    /** Bytes left in the file from the current position. */
    public long remainingInFile() { return size - position(); }

    /** The window; read from its position up to its limit. */
    public ByteBuffer buffer() { return buf; }

    /**
     * Makes at least {@code n} bytes available from the current position (n ≤ window size).
     * Returns false when the file ends first (then what is left is still in the window).
     */
    public boolean require(int n) throws IOException {
        if (buf.remaining() >= n) return true;
        if (n > buf.capacity()) throw new IllegalArgumentException("request of " + n + " bytes exceeds the window of " + buf.capacity());
        base += buf.position();
        buf.compact();
        while (buf.position() < n) {
            int r = channel.read(buf, base + buf.position());
            if (r < 0) break;
            if (r == 0 && base + buf.position() >= size) break;
        }
        buf.flip();
        return buf.remaining() >= n;
    }

    /** Fills the window as far as possible (for decoders that loop over whatever is there). */
    public int fill() throws IOException {
        require(buf.capacity());
        return buf.remaining();
    }

    /** Moves to an absolute file offset. */
    public void seek(long offset) {
        if (offset < 0 || offset > size) throw new IllegalArgumentException("seek to " + offset + " outside 0.." + size);
        base = offset;
        buf.clear().limit(0);
    }

    /** Skips {@code n} bytes (possibly past the window). */
    public void skip(long n) {
        long target = position() + n;
        if (target <= base + buf.limit()) buf.position((int) (target - base));
        else seek(Math.min(target, size));
    }

    /** Reads {@code n} bytes at an absolute offset without moving the window (for tables, headers). */
    public ByteBuffer readAt(long offset, int n) throws IOException {
        ByteBuffer b = ByteBuffer.allocate(n).order(buf.order());
        while (b.hasRemaining()) {
            int r = channel.read(b, offset + b.position());
            if (r < 0) break;
        }
        b.flip();
        return b;
    }

    @Override
    public void close() throws IOException { channel.close(); }
}
