package io.aerkit.io.aedat4;

import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.lang.invoke.MethodHandle;
import java.lang.invoke.MethodHandles;
import java.lang.invoke.MethodType;
import java.lang.reflect.Field;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.MappedByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;

/**
 * Copies byte ranges of a file, read front to back, into heap arrays for one thread. Where the JVM
 * lets a mapping be released at once, it reads through a read-only memory mapping of a window of
 * {@value #WINDOW_BYTES} bytes that moves forward with the reads and is unmapped as soon as it is
 * left; otherwise with positional reads.
 *
 * <p>Why a mapping: a positional read into a heap array goes through a JDK buffer (kernel → direct
 * buffer → array), and on this 2-core machine two threads doing that per 64 KiB packet were
 * memory-bound at about 240 M events/s, against 300–400 copying from a mapping (docs/performance.md).
 * Why the explicit unmap: Java 17 has no public way to release a mapping; left to the garbage
 * collector, mappings of a long file would pile up (their pages counted as the process's resident
 * memory) because the small buffer objects rarely trigger a collection. The release is
 * {@code sun.misc.Unsafe.invokeCleaner} (module jdk.unsupported), the method the JDK keeps for
 * exactly this; the window is touched only by the owning thread and never after release.
 */
final class FileBytes implements AutoCloseable {
    static final int WINDOW_BYTES = 16 << 20;
    private static final MethodHandle UNMAP = findUnmap();

    private final Path path;
    private final FileChannel channel;
    private final long fileEnd;
    private final boolean mapped;
    private MappedByteBuffer window;
    private long windowStart;
    private long windowEnd;
    private final ByteBuffer header = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);

    /** Reads of {@code [0, fileEnd)} of the file; {@code map} false forces positional reads. */
    FileBytes(Path path, FileChannel channel, long fileEnd, boolean map) {
        this.path = path;
        this.channel = channel;
        this.fileEnd = fileEnd;
        this.mapped = map && UNMAP != null;
    }

    /**
     * The little-endian int32 pair at {@code offset} (a packet header): stream id, then size.
     * {@code peek} reads it with a positional read even when mapped: for a header whose packet is
     * only stepped over, so that its pages are not faulted into this thread's mapping.
     */
    long header(long offset, boolean peek) throws IOException {
        if (mapped && !peek) {
            ByteBuffer w = cover(offset, 8);
            try {
                w.get((int) (offset - windowStart), header.array(), 0, 8);
            } catch (InternalError e) {
                throw shorter(offset); // as in read
            }
            return ((long) header.getInt(0) << 32) | (header.getInt(4) & 0xFFFFFFFFL);
        }
        header.clear();
        while (header.hasRemaining()) {
            if (channel.read(header, offset + header.position()) < 0) throw shorter(offset + header.position());
        }
        return ((long) header.getInt(0) << 32) | (header.getInt(4) & 0xFFFFFFFFL);
    }

    /** Copies {@code n} bytes at {@code offset} into {@code into} from index 0. */
    void read(long offset, int n, GrowableBytes into) throws IOException {
        into.ensure(n);
        if (mapped) {
            ByteBuffer w = cover(offset, n);
            try {
                w.get((int) (offset - windowStart), into.array(), 0, n);
            } catch (InternalError e) {
                // the JVM's answer to a fault in a mapping: the file shrank after it was opened
                // (in compiled code the JVM throws it later instead: see surfaceFaults)
                throw shorter(offset);
            }
            return;
        }
        ByteBuffer b = ByteBuffer.wrap(into.array(), 0, n);
        while (b.hasRemaining()) {
            if (channel.read(b, offset + b.position()) < 0) throw shorter(offset + b.position());
        }
    }

    private static final Object FAULT_LOCK = new Object();

    /**
     * Throws here, as an InternalError, a fault of a copy this thread made from a mapping since the
     * last call (the file shrank after it was mapped). In compiled code the JVM does not throw it in
     * the copy: the copy goes on with whatever the bytes read as, and the error is left pending
     * until the thread next goes through the VM's exception dispatch or a few other VM entries,
     * which could be anywhere later (it was seen in the reader's {@code Object.wait}, and a native
     * method's return does not do: {@code FileChannel.size}, {@code Thread.holdsLock},
     * {@code Thread.yield} and {@code LockSupport.parkNanos} were tried). An interrupted
     * {@code Object.wait} throws at once, through that dispatch, which throws the pending fault
     * instead; about 2 µs. The thread's own interrupt status is kept.
     */
    static void surfaceFaults() {
        boolean interrupted = Thread.interrupted();
        Thread.currentThread().interrupt();
        synchronized (FAULT_LOCK) {
            try {
                FAULT_LOCK.wait();
            } catch (InterruptedException expected) {
                // the way out of the wait, having passed the dispatch
            } finally {
                // the fault, thrown instead, leaves this call's interrupt set: clear it either way
                Thread.interrupted();
                if (interrupted) Thread.currentThread().interrupt();
            }
        }
    }

    private RecordingFormatException shorter(long at) {
        return new RecordingFormatException(path, at, "file ended while reading (was it truncated during the read?)");
    }

    /** The window, moved so that it holds {@code [offset, offset + n)}. */
    private ByteBuffer cover(long offset, int n) throws IOException {
        if (window != null && offset >= windowStart && offset + n <= windowEnd) return window;
        release();
        long len = Math.min(fileEnd - offset, Math.max(WINDOW_BYTES, n));
        if (len < n) throw shorter(offset + len);
        // mapping past the end would try to extend the file: a file that shrank since it was opened
        // is reported as such
        long now = channel.size();
        if (offset + len > now) {
            if (offset + n > now) throw shorter(Math.max(offset, now));
            len = now - offset;
        }
        window = channel.map(FileChannel.MapMode.READ_ONLY, offset, len);
        window.order(ByteOrder.LITTLE_ENDIAN);
        windowStart = offset;
        windowEnd = offset + len;
        return window;
    }

    private void release() {
        MappedByteBuffer w = window;
        window = null;
        if (w == null) return;
        try {
            UNMAP.invokeExact((ByteBuffer) w);
        } catch (Throwable e) {
            // cannot happen for a mapped buffer that was not released before; the mapping then
            // stays until the garbage collector frees it
        }
    }

    @Override
    public void close() { release(); }

    private static MethodHandle findUnmap() {
        try {
            Class<?> unsafeClass = Class.forName("sun.misc.Unsafe");
            Field f = unsafeClass.getDeclaredField("theUnsafe");
            f.setAccessible(true);
            Object unsafe = f.get(null);
            MethodHandle m = MethodHandles.lookup().findVirtual(unsafeClass, "invokeCleaner",
                    MethodType.methodType(void.class, ByteBuffer.class));
            return m.bindTo(unsafe);
        } catch (ReflectiveOperationException | RuntimeException e) {
            return null;
        }
    }
}
