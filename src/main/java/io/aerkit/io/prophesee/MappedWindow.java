package io.aerkit.io.prophesee;

import java.io.Closeable;
import java.io.IOException;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.MappedByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * A window over a file as a memory-mapped region of up to 16 MiB, moved along the file as it is
 * read. Used instead of {@link io.aerkit.io.FileWindow} (which copies the file twice, kernel →
 * temporary direct buffer → heap window) because the Prophesee decoders move so little work per
 * byte that those copies cost as much as the decoding: the decoders read the mapping in place.
 *
 * <p>A region is unmapped as soon as the window moves on (through {@code Unsafe.invokeCleaner};
 * no other reference to it exists), so address space and page-cache residency stay at one region.
 */
final class MappedWindow implements Closeable {
    private static final long REGION = 1L << 24;

    private final FileChannel channel;
    private final long size;
    /** File offset of map index 0. */
    private long base;
    private MappedByteBuffer map;

    MappedWindow(Path path) throws IOException {
        channel = FileChannel.open(path, StandardOpenOption.READ);
        size = channel.size();
    }

    long size() { return size; }

    /** File offset of the next unread byte. */
    long position() { return map == null ? base : base + map.position(); }

    /** The mapping (little-endian); read from its position to its limit. */
    ByteBuffer buffer() throws IOException {
        if (map == null) remap(base);
        return map;
    }

    /** Makes at least {@code n} bytes available from the position unless the file ends first; false then. */
    boolean require(int n) throws IOException {
        ByteBuffer b = buffer();
        if (b.remaining() >= n) return true;
        long pos = position();
        if (base + b.limit() < size) remap(pos);
        return map.remaining() >= n;
    }

    void skip(long n) throws IOException { seek(Math.min(size, position() + n)); }

    void seek(long offset) {
        if (offset < 0 || offset > size) throw new IllegalArgumentException("seek to " + offset + " outside 0.." + size);
        release();
        base = offset;
    }

    private void remap(long offset) throws IOException {
        release();
        base = offset;
        map = channel.map(FileChannel.MapMode.READ_ONLY, offset, Math.min(REGION, size - offset));
        map.order(ByteOrder.LITTLE_ENDIAN);
    }

    private void release() {
        if (map != null) {
            base = position();
            unmap(map);
            map = null;
        }
    }

    @Override
    public void close() throws IOException {
        release();
        channel.close();
    }

    private static final Object UNSAFE;
    private static final Method INVOKE_CLEANER;

    static {
        Object u = null;
        Method m = null;
        try {
            Class<?> c = Class.forName("sun.misc.Unsafe");
            Field f = c.getDeclaredField("theUnsafe");
            f.setAccessible(true);
            u = f.get(null);
            m = c.getMethod("invokeCleaner", ByteBuffer.class);
        } catch (ReflectiveOperationException | RuntimeException e) {
            // without it, regions are unmapped by the garbage collector instead
        }
        UNSAFE = u;
        INVOKE_CLEANER = m;
    }

    private static void unmap(MappedByteBuffer b) {
        if (INVOKE_CLEANER == null) return;
        try {
            INVOKE_CLEANER.invoke(UNSAFE, b);
        } catch (ReflectiveOperationException | RuntimeException e) {
            // left to the garbage collector
        }
    }
}
