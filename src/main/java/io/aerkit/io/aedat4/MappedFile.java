package io.aerkit.io.aedat4;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.MappedByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * A read-only memory mapping of a file, one region of up to {@value #REGION_BYTES} bytes at a
 * time (moved forward as the reader advances). Packets are decoded straight from the mapping:
 * no read() copy into the heap, and the heap stays constant whatever the file size (the mapping
 * lives in the page cache).
 */
final class MappedFile implements Closeable {
    static final int REGION_BYTES = 256 << 20;

    private final FileChannel channel;
    private final long size;
    private MappedByteBuffer map;
    private long mapStart;
    private long mapEnd;

    MappedFile(Path path) throws IOException {
        channel = FileChannel.open(path, StandardOpenOption.READ);
        size = channel.size();
    }

    long size() { return size; }

    /**
     * A little-endian buffer holding file bytes {@code [offset, offset + n)} (which must lie in the
     * file), at absolute index {@code offset - base()}.
     */
    ByteBuffer cover(long offset, int n) throws IOException {
        if (map == null || offset < mapStart || offset + n > mapEnd) {
            long len = Math.min(size - offset, Math.max(REGION_BYTES, n));
            map = channel.map(FileChannel.MapMode.READ_ONLY, offset, len);
            map.order(ByteOrder.LITTLE_ENDIAN);
            mapStart = offset;
            mapEnd = offset + len;
        }
        return map;
    }

    /** File offset of index 0 of the buffer {@link #cover} returned last. */
    long base() { return mapStart; }

    @Override
    public void close() throws IOException {
        map = null;
        channel.close();
    }
}
