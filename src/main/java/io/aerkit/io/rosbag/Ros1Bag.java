package io.aerkit.io.rosbag;

import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Lz4Frames;
import org.apache.commons.compress.compressors.bzip2.BZip2CompressorInputStream;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashMap;
import java.util.Map;

/**
 * A ROS 1 bag (format 2.0) read by scanning its records from the start: bag header, chunks
 * (uncompressed, bz2 or lz4 frames), their connection and message records, then the index records,
 * which are skipped. The index at the end is never needed, so a bag cut short (recording
 * interrupted: no index, a last chunk cut) gives every complete message, then a truncation error
 * at the chunk's offset.
 *
 * <p>Written here rather than taken from swri-robotics' bag-reader-java: that library parses each
 * message into a tree of field objects (several objects per event of an EventArray) and relies on
 * the index, which a cut bag lacks; aerkit decodes EventArray straight into packet arrays.
 */
final class Ros1Bag implements MessageSource {
    static final byte[] MAGIC = "#ROSBAG V2.0\n".getBytes(StandardCharsets.US_ASCII);
    private static final int OP_MSG_DATA = 0x02, OP_BAG_HEADER = 0x03, OP_INDEX_DATA = 0x04, OP_CHUNK = 0x05,
            OP_CHUNK_INFO = 0x06, OP_CONNECTION = 0x07;
    private static final int MAX_HEADER = 1 << 20;

    private record Conn(String topic, String type) { }

    private final Path path;
    private final FileChannel ch;
    private final long size;
    private long pos;
    private final Map<Integer, Conn> conns = new HashMap<>();
    private ByteBuffer raw = ByteBuffer.allocate(1 << 20).order(ByteOrder.LITTLE_ENDIAN);
    private ByteBuffer plain = ByteBuffer.allocate(1 << 20).order(ByteOrder.LITTLE_ENDIAN);
    private final ByteBuffer small = ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN);
    private long chunks;
    private long chunkCount = -1;
    private long indexPos = -1;

    /** Fields of one record header. */
    private static final class Header {
        int op = -1;
        int conn = -1;
        String topic;
        String compression;
        long size = -1;
        long indexPos = -1;
        long chunkCount = -1;
    }

    private final Header hdr = new Header();
    private final Lz4Frames lz4 = new Lz4Frames();

    Ros1Bag(Path path) throws IOException {
        this.path = path;
        this.ch = FileChannel.open(path, StandardOpenOption.READ);
        this.size = ch.size();
        ByteBuffer m = ByteBuffer.allocate(MAGIC.length);
        while (m.hasRemaining() && ch.read(m, m.position()) > 0) { }
        if (m.position() < MAGIC.length || !java.util.Arrays.equals(m.array(), MAGIC)) {
            ch.close();
            int n = 0;
            while (n < m.position() && m.get(n) >= 0x20 && m.get(n) < 0x7F) n++;
            throw new RecordingFormatException(path, 0, "'" + new String(m.array(), 0, n, StandardCharsets.US_ASCII)
                    + "' is not a ROS bag of format 2.0, the one aerkit reads (expected '#ROSBAG V2.0' and a line end)");
        }
        pos = MAGIC.length;
    }

    /**
     * The types of the connection records of the index (at the bag header's index_pos), or null
     * when the bag has no readable index (a bag cut short, or before the header was read).
     */
    @Override
    public java.util.Set<String> types() {
        if (indexPos <= MAGIC.length || indexPos >= size) return null;
        java.util.Set<String> types = new java.util.HashSet<>();
        try {
            long at = indexPos;
            while (at + 8 <= size) {
                int hl = readAt(small, at, 4).getInt(0);
                if (hl < 0 || hl > MAX_HEADER || size - at - 4 < (long) hl + 4) return null;
                ByteBuffer h = readAt(raw = grow(raw, hl), at + 4, hl);
                parseHeader(h, 0, hl, at);
                int op = hdr.op;
                long dl = readAt(small, at + 4 + hl, 4).getInt(0) & 0xFFFFFFFFL;
                if (size - at - 8 - hl < dl) return null;
                if (op == OP_CONNECTION) {
                    if (dl > MAX_HEADER) return null;
                    int conn = hdr.conn;
                    String topic = hdr.topic;
                    connection(conn, topic, readAt(raw = grow(raw, (int) dl), at + 8 + hl, (int) dl), 0, (int) dl, at);
                    types.add(conns.get(conn).type());
                }
                at += 8 + hl + dl;
            }
        } catch (IOException e) {
            return null;
        }
        return types;
    }

    /** The chunk count of the bag header (0 in a bag whose recording was cut), or -1 before it was read. */
    long chunkCount() { return chunkCount; }

    /** Chunks read so far. */
    long chunksRead() { return chunks; }

    @Override
    public void rewind() {
        pos = MAGIC.length;
        chunks = 0;
    }

    @Override
    public void close() throws IOException { ch.close(); }

    private ByteBuffer readAt(ByteBuffer into, long at, int n) throws IOException {
        into.clear().limit(n);
        while (into.hasRemaining()) {
            int r = ch.read(into, at + into.position());
            if (r < 0) break;
        }
        into.flip();
        return into;
    }

    private static ByteBuffer grow(ByteBuffer b, int n) {
        if (b.capacity() >= n) return b;
        return ByteBuffer.allocate(Math.max(n, b.capacity() * 2)).order(ByteOrder.LITTLE_ENDIAN);
    }

    @Override
    public boolean next(Sink sink) throws IOException {
        while (true) {
            if (pos >= size) {
                if (indexPos > 0 && chunkCount > 0 && chunks < chunkCount) {
                    throw RecordingFormatException.truncated(path, pos, "truncated: the bag header promises " + chunkCount
                            + " chunks, the file ends after " + chunks);
                }
                return false;
            }
            long at = pos;
            if (size - at < 4) throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside a record's header length");
            int hl = readAt(small, at, 4).getInt(0);
            if (hl < 0 || hl > MAX_HEADER) throw new RecordingFormatException(path, at, "record header length " + hl + " is impossible (0.." + MAX_HEADER + ")");
            if (size - at - 4 < (long) hl + 4) {
                if (indexSection()) throw RecordingFormatException.indexUnreadable(path, at, "every chunk was read; the index after them is cut short");
                throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside the header of the record at byte " + at);
            }
            raw = grow(raw, hl);
            ByteBuffer h = readAt(raw, at + 4, hl);
            parseHeader(h, 0, hl, at);
            int op = hdr.op;
            long dl = readAt(small, at + 4 + hl, 4).getInt(0) & 0xFFFFFFFFL;
            long dataAt = at + 8 + hl;
            long avail = size - dataAt;
            pos = dataAt + dl;
            switch (op) {
                case OP_BAG_HEADER -> {
                    indexPos = hdr.indexPos;
                    chunkCount = hdr.chunkCount;
                    if (avail < dl) throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside the bag header record");
                }
                case OP_CHUNK -> {
                    chunk(sink, at, dataAt, dl, avail);
                    return true;
                }
                case OP_CONNECTION -> {
                    if (avail < dl) {
                        if (indexSection()) throw RecordingFormatException.indexUnreadable(path, at, "every chunk was read; the index after them is cut short");
                        throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside the connection record at byte " + at);
                    }
                    if (dl > MAX_HEADER) throw new RecordingFormatException(path, at, "connection record of " + dl + " bytes");
                    int conn = hdr.conn;
                    String topic = hdr.topic;
                    ByteBuffer d = readAt(raw = grow(raw, (int) dl), dataAt, (int) dl);
                    connection(conn, topic, d, 0, (int) dl, at);
                }
                case OP_INDEX_DATA, OP_CHUNK_INFO -> {
                    if (avail < dl) {
                        if (indexSection()) throw RecordingFormatException.indexUnreadable(path, at, "every chunk was read; the index after them is cut short");
                        throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside the index record at byte " + at);
                    }
                }
                default -> throw new RecordingFormatException(path, at, "record op " + op + " is not one of ROS bag 2.0 (2..7)");
            }
        }
    }

    /** True when the bag header promised chunks and all were read (what follows is the index). */
    private boolean indexSection() { return chunkCount > 0 && chunks >= chunkCount; }

    private void connection(int conn, String topic, ByteBuffer d, int off, int len, long at) throws RecordingFormatException {
        String type = null;
        String dataTopic = null;
        int p = off;
        while (p + 4 <= off + len) {
            int fl = d.getInt(p);
            if (fl < 0 || p + 4 + fl > off + len) throw new RecordingFormatException(path, at, "connection " + conn + ": a field runs past its record");
            int eq = -1;
            for (int i = p + 4; i < p + 4 + fl; i++) if (d.get(i) == '=') { eq = i; break; }
            if (eq > 0) {
                String name = ascii(d, p + 4, eq - p - 4);
                if (name.equals("type")) type = ascii(d, eq + 1, p + 4 + fl - eq - 1);
                else if (name.equals("topic")) dataTopic = ascii(d, eq + 1, p + 4 + fl - eq - 1);
            }
            p += 4 + fl;
        }
        if (conn < 0) throw new RecordingFormatException(path, at, "connection record without a 'conn' field");
        if (type == null) throw new RecordingFormatException(path, at, "connection " + conn + " names no message type");
        conns.put(conn, new Conn(topic != null ? topic : dataTopic, type));
    }

    private static String ascii(ByteBuffer b, int at, int n) {
        byte[] s = new byte[n];
        b.get(at, s);
        return new String(s, StandardCharsets.UTF_8);
    }

    private void parseHeader(ByteBuffer h, int off, int len, long at) throws RecordingFormatException {
        hdr.op = -1;
        hdr.conn = -1;
        hdr.topic = null;
        hdr.compression = null;
        hdr.size = -1;
        hdr.indexPos = -1;
        hdr.chunkCount = -1;
        int p = off;
        int end = off + len;
        while (p < end) {
            if (end - p < 4) throw new RecordingFormatException(path, at, "record header: a field length runs past the header");
            int fl = h.getInt(p);
            if (fl < 0 || fl > end - p - 4) throw new RecordingFormatException(path, at, "record header: a field of " + fl + " bytes runs past the header");
            int f = p + 4;
            int eq = -1;
            for (int i = f; i < f + fl; i++) if (h.get(i) == '=') { eq = i; break; }
            if (eq < 0) throw new RecordingFormatException(path, at, "record header: a field without '='");
            int nl = eq - f;
            int v = eq + 1;
            int vl = f + fl - v;
            if (is(h, f, nl, "op") && vl == 1) hdr.op = h.get(v) & 0xFF;
            else if (is(h, f, nl, "conn") && vl == 4) hdr.conn = h.getInt(v);
            else if (is(h, f, nl, "topic")) hdr.topic = ascii(h, v, vl);
            else if (is(h, f, nl, "compression")) hdr.compression = ascii(h, v, vl);
            else if (is(h, f, nl, "size") && vl == 4) hdr.size = h.getInt(v) & 0xFFFFFFFFL;
            else if (is(h, f, nl, "index_pos") && vl == 8) hdr.indexPos = h.getLong(v);
            else if (is(h, f, nl, "chunk_count") && vl == 4) hdr.chunkCount = h.getInt(v) & 0xFFFFFFFFL;
            p = f + fl;
        }
        if (hdr.op < 0) throw new RecordingFormatException(path, at, "record header without an 'op' field");
    }

    private static boolean is(ByteBuffer h, int at, int n, String name) {
        if (n != name.length()) return false;
        for (int i = 0; i < n; i++) if (h.get(at + i) != name.charAt(i)) return false;
        return true;
    }

    /** Reads, decompresses and parses the chunk whose data of {@code dl} bytes starts at {@code dataAt}. */
    private void chunk(Sink sink, long at, long dataAt, long dl, long avail) throws IOException {
        String comp = hdr.compression;
        long usize = hdr.size;
        if (comp == null || usize < 0) throw new RecordingFormatException(path, at, "chunk header without compression or size");
        if (dl > Integer.MAX_VALUE - 16 || usize > Integer.MAX_VALUE - 16) throw new RecordingFormatException(path, at, "chunk of " + dl + " bytes (" + usize + " uncompressed) is too large");
        boolean cut = avail < dl;
        int have = (int) Math.min(dl, avail);
        chunks++;
        ByteBuffer data;
        int len;
        switch (comp) {
            case "none" -> {
                raw = grow(raw, have);
                data = readAt(raw, dataAt, have);
                len = have;
                if (!cut && usize != dl) throw new RecordingFormatException(path, at, "uncompressed chunk of " + dl + " bytes says size " + usize);
            }
            case "bz2" -> {
                raw = grow(raw, have);
                ByteBuffer c = readAt(raw, dataAt, have);
                plain = grow(plain, (int) usize);
                len = bunzip(c.array(), have, plain.array(), (int) usize, at, cut);
                data = plain.clear().limit(len);
            }
            case "lz4" -> {
                raw = grow(raw, have);
                ByteBuffer c = readAt(raw, dataAt, have);
                int got;
                try {
                    got = lz4.decode(c.array(), 0, have, (int) usize);
                    if (!cut && got != usize) throw new RecordingFormatException(path, at, "lz4 chunk decompresses to " + got + " bytes, its header says " + usize);
                } catch (Lz4Frames.BadFrame e) {
                    if (!cut) throw new RecordingFormatException(path, at, "lz4 chunk does not decompress: " + e.getMessage() + " at byte " + e.at + " of the chunk's data");
                    got = e.produced;   // a cut chunk: the whole blocks before the cut are used
                }
                data = ByteBuffer.wrap(lz4.output()).order(ByteOrder.LITTLE_ENDIAN);
                len = got;
            }
            default -> throw new RecordingFormatException(path, at, "chunk compression '" + comp + "' is not one of none, bz2, lz4");
        }
        int q = records(sink, data, len, at, cut || len < usize);
        if (cut) {
            throw RecordingFormatException.truncated(path, at, "truncated: the file ends " + have + " bytes into the " + dl
                    + "-byte chunk at byte " + at + "; its complete messages were read (" + q + " bytes of "
                    + usize + " uncompressed)");
        }
    }

    /** Decompresses a bz2 chunk; for a cut chunk, as far as the stream goes. Returns the bytes produced. */
    private int bunzip(byte[] src, int n, byte[] dst, int usize, long at, boolean cut) throws RecordingFormatException {
        String comp = "bz2";
        int got = 0;
        try (InputStream in = new BZip2CompressorInputStream(new ByteArrayInputStream(src, 0, n))) {
            while (got < usize) {
                int r = in.read(dst, got, usize - got);
                if (r < 0) break;
                got += r;
            }
            if (!cut && got < usize) throw new RecordingFormatException(path, at, comp + " chunk decompresses to " + got + " bytes, its header says " + usize);
            if (!cut && in.read() >= 0) throw new RecordingFormatException(path, at, comp + " chunk decompresses to more than the " + usize + " bytes its header says");
        } catch (RecordingFormatException e) {
            throw e;
        } catch (IOException | RuntimeException e) {
            if (!cut) throw new RecordingFormatException(path, at, comp + " chunk does not decompress: " + e.getMessage(), e);
            // a cut chunk: what came out before the cut is used
        }
        return got;
    }

    /**
     * Parses the connection and message records of a chunk's {@code len} plain bytes; returns how far
     * it got. {@code partial}: the chunk was cut, so a record running past the end is the cut.
     */
    private int records(Sink sink, ByteBuffer d, int len, long chunkAt, boolean partial) throws RecordingFormatException {
        int q = 0;
        while (q < len) {
            if (len - q < 4) break;
            int hl = d.getInt(q);
            if (hl < 0 || hl > len - q - 8) break;
            int dlq = d.getInt(q + 4 + hl);
            if (dlq < 0 || dlq > len - q - 8 - hl) break;
            parseHeader(d, q + 4, hl, chunkAt);
            int dataAt = q + 8 + hl;
            if (hdr.op == OP_CONNECTION) {
                connection(hdr.conn, hdr.topic, d, dataAt, dlq, chunkAt);
            } else if (hdr.op == OP_MSG_DATA) {
                Conn c = conns.get(hdr.conn);
                if (c == null) throw new RecordingFormatException(path, chunkAt, "chunk at byte " + chunkAt + ": a message at offset " + q
                        + " on connection " + hdr.conn + ", which no connection record declared");
                try {
                    sink.message(c.topic, c.type, d, dataAt, dlq, false);
                } catch (RosMsg.TooShort e) {
                    throw new RecordingFormatException(path, chunkAt, "chunk at byte " + chunkAt + ", message at offset " + q
                            + " of its uncompressed data (" + c.topic + ", " + c.type + "): " + e.getMessage());
                }
            } else {
                throw new RecordingFormatException(path, chunkAt, "chunk at byte " + chunkAt + ": record op " + hdr.op + " at offset " + q
                        + " (a chunk holds only connections, op 7, and messages, op 2)");
            }
            q = dataAt + dlq;
        }
        if (q < len && !partial) {
            throw new RecordingFormatException(path, chunkAt, "chunk at byte " + chunkAt + ": the record at offset " + q
                    + " of its uncompressed data runs past the chunk's " + len + " bytes");
        }
        return q;
    }
}
