package io.aerkit.io.rosbag;

import com.github.luben.zstd.Zstd;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Lz4Frames;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashMap;
import java.util.Map;

/**
 * MCAP storage (rosbag2's mcap plug-in), scanned from the start: Schema, Channel and Message
 * records, at top level or inside Chunk records (uncompressed, lz4 frames or zstd), up to the
 * DataEnd record; the summary section after it (indexes, statistics) is not needed, so a file cut
 * short gives every message of its complete chunks.
 *
 * <p>Written here: no Java MCAP library is published; only the data-section records above are read.
 * Record: opcode uint8, length uint64, content; strings are uint32 length + UTF-8; all little-endian.
 */
final class McapBag implements MessageSource {
    static final byte[] MAGIC = {(byte) 0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    private static final int OP_HEADER = 0x01, OP_FOOTER = 0x02, OP_SCHEMA = 0x03, OP_CHANNEL = 0x04, OP_MESSAGE = 0x05,
            OP_CHUNK = 0x06, OP_DATA_END = 0x0F;
    private static final long MAX_RECORD = 1L << 30;

    private record Channel(String topic, String type, String encoding) { }

    private final Path path;
    private final FileChannel ch;
    private final long size;
    private long pos;
    private boolean ended;
    private final Map<Integer, String> schemas = new HashMap<>();
    private final Map<Integer, Channel> channels = new HashMap<>();
    private ByteBuffer buf = ByteBuffer.allocate(1 << 20).order(ByteOrder.LITTLE_ENDIAN);
    private byte[] plain = new byte[1 << 20];
    private final Lz4Frames lz4 = new Lz4Frames();

    McapBag(Path path) throws IOException {
        this.path = path;
        this.ch = FileChannel.open(path, StandardOpenOption.READ);
        this.size = ch.size();
        ByteBuffer m = read(0, (int) Math.min(MAGIC.length, size));
        if (m.limit() < MAGIC.length || !java.util.Arrays.equals(m.array(), 0, MAGIC.length, MAGIC, 0, MAGIC.length)) {
            ch.close();
            throw new RecordingFormatException(path, 0, "not an MCAP file (expected the magic 0x89 'MCAP0' CR LF)");
        }
        pos = MAGIC.length;
    }

    private ByteBuffer read(long at, int n) throws IOException {
        if (buf.capacity() < n) buf = ByteBuffer.allocate(Math.max(n, buf.capacity() * 2)).order(ByteOrder.LITTLE_ENDIAN);
        buf.clear().limit(n);
        while (buf.hasRemaining()) {
            if (ch.read(buf, at + buf.position()) < 0) break;
        }
        buf.flip();
        return buf;
    }

    @Override
    public void rewind() {
        pos = MAGIC.length;
        ended = false;
    }

    @Override
    public void close() throws IOException { ch.close(); }

    @Override
    public boolean next(Sink sink) throws IOException {
        while (!ended) {
            if (pos >= size) {
                throw RecordingFormatException.truncated(path, pos, "truncated: the file ends at byte " + pos + " before MCAP's DataEnd record");
            }
            long at = pos;
            if (size - at < 9) throw RecordingFormatException.truncated(path, at, "truncated: the file ends inside the opcode and length of the record at byte " + at);
            ByteBuffer h = read(at, 9);
            int op = h.get(0) & 0xFF;
            long len = h.getLong(1);
            if (len < 0 || len > MAX_RECORD) throw new RecordingFormatException(path, at, "MCAP record (opcode " + op + ") of " + len + " bytes");
            if (size - at - 9 < len) {
                throw RecordingFormatException.truncated(path, at, "truncated: the file ends " + (size - at - 9) + " bytes into the "
                        + len + "-byte MCAP record (opcode " + op + ") at byte " + at);
            }
            pos = at + 9 + len;
            switch (op) {
                case OP_SCHEMA, OP_CHANNEL, OP_MESSAGE -> {
                    ByteBuffer b = read(at + 9, (int) len);
                    record(sink, op, b, 0, (int) len, at, -1);
                    if (op == OP_MESSAGE) return true;
                }
                case OP_CHUNK -> {
                    chunk(sink, read(at + 9, (int) len), (int) len, at);
                    return true;
                }
                case OP_DATA_END, OP_FOOTER -> ended = true;
                default -> { }   // header, indexes, attachments, metadata, statistics: not needed
            }
        }
        return false;
    }

    /** A field of {@code n} bytes at {@code p} must end by {@code end}. */
    private void need(int p, long n, int end, long at, String what) throws RecordingFormatException {
        if (n < 0 || p < 0 || p > end || n > end - p) throw new RecordingFormatException(path, at, "MCAP " + what + ": a field runs past the record");
    }

    private void chunk(Sink sink, ByteBuffer b, int len, long at) throws IOException {
        {
            int p = 8 + 8;
            need(0, 8 + 8 + 8 + 4 + 4, len, at, "chunk");
            long usize = b.getLong(p);
            p += 8 + 4;   // uncompressed size, crc
            int cl = b.getInt(p);
            need(p + 4, cl, len, at, "chunk");
            String comp = new String(b.array(), p + 4, cl, StandardCharsets.UTF_8);
            p += 4 + cl;
            need(p, 8, len, at, "chunk");
            long rl = b.getLong(p);
            p += 8;
            if (rl < 0 || rl > len - p) throw new RecordingFormatException(path, at, "MCAP chunk: its records' length " + rl + " runs past the record");
            if (usize < 0 || usize > MAX_RECORD) throw new RecordingFormatException(path, at, "MCAP chunk of " + usize + " uncompressed bytes");
            ByteBuffer d;
            int dl;
            switch (comp) {
                case "" -> {
                    d = b;
                    dl = p + (int) rl;
                }
                case "zstd" -> {
                    if (plain.length < usize) plain = new byte[(int) usize];
                    long r = Zstd.decompressByteArray(plain, 0, (int) usize, b.array(), p, (int) rl);
                    if (Zstd.isError(r)) throw new RecordingFormatException(path, at, "MCAP zstd chunk does not decompress: " + Zstd.getErrorName(r));
                    d = ByteBuffer.wrap(plain).order(ByteOrder.LITTLE_ENDIAN);
                    dl = (int) r;
                    p = 0;
                }
                case "lz4" -> {
                    try {
                        dl = lz4.decode(b.array(), p, (int) rl, (int) usize);
                    } catch (Lz4Frames.BadFrame e) {
                        throw new RecordingFormatException(path, at, "MCAP lz4 chunk does not decompress: " + e.getMessage());
                    }
                    d = ByteBuffer.wrap(lz4.output()).order(ByteOrder.LITTLE_ENDIAN);
                    p = 0;
                }
                default -> throw new RecordingFormatException(path, at, "MCAP chunk compression '" + comp + "' is not one of none, lz4, zstd");
            }
            if (dl - p != usize) throw new RecordingFormatException(path, at, "MCAP chunk holds " + (dl - p) + " bytes of records, its header says " + usize);
            int q = p;
            while (q < dl) {
                if (dl - q < 9) throw new RecordingFormatException(path, at, "MCAP chunk: a record header at offset " + (q - p) + " runs past the chunk");
                int op = d.get(q) & 0xFF;
                long l = d.getLong(q + 1);
                if (l < 0 || l > dl - q - 9) throw new RecordingFormatException(path, at, "MCAP chunk: the record at offset " + (q - p) + " runs past the chunk");
                record(sink, op, d, q + 9, (int) l, at, q - p);
                q += 9 + (int) l;
            }
        }
    }

    private String string(ByteBuffer b, int[] p, int end, long at) throws RecordingFormatException {
        need(p[0], 4, end, at, "string length");
        int n = b.getInt(p[0]);
        need(p[0] + 4, n, end, at, "string");
        String s = new String(b.array(), b.arrayOffset() + p[0] + 4, n, StandardCharsets.UTF_8);
        p[0] += 4 + n;
        return s;
    }

    /** One Schema, Channel or Message record's content at {@code [off, off+len)}; {@code inChunk} its offset in a chunk, or -1. */
    private void record(Sink sink, int op, ByteBuffer b, int off, int len, long at, int inChunk) throws RecordingFormatException {
        int end = off + len;
        String where = inChunk < 0 ? "" : " at offset " + inChunk + " of the chunk's records";
        {
            int[] p = {off};
            switch (op) {
                case OP_SCHEMA -> {
                    need(off, 2, end, at, "schema" + where);
                    int id = b.getShort(p[0]) & 0xFFFF;
                    p[0] += 2;
                    schemas.put(id, string(b, p, end, at));
                }
                case OP_CHANNEL -> {
                    need(off, 4, end, at, "channel" + where);
                    int id = b.getShort(p[0]) & 0xFFFF;
                    int schema = b.getShort(p[0] + 2) & 0xFFFF;
                    p[0] += 4;
                    String topic = string(b, p, end, at);
                    String enc = string(b, p, end, at);
                    String type = schemas.get(schema);
                    if (type == null) throw new RecordingFormatException(path, at, "MCAP channel " + id + " (" + topic + ")" + where + " names schema " + schema + ", not declared before it");
                    channels.put(id, new Channel(topic, type, enc));
                }
                case OP_MESSAGE -> {
                    if (len < 22) throw new RecordingFormatException(path, at, "MCAP message" + where + " of " + len + " bytes is shorter than its 22-byte header");
                    int id = b.getShort(off) & 0xFFFF;
                    Channel c = channels.get(id);
                    if (c == null) throw new RecordingFormatException(path, at, "MCAP message" + where + " on channel " + id + ", not declared before it");
                    boolean cdr = c.encoding.equals("cdr");
                    if (!cdr && !c.encoding.equals("ros1")) {
                        sink.undecodable(c.topic, c.type, c.encoding);
                        return;
                    }
                    try {
                        sink.message(c.topic, c.type, b, off + 22, len - 22, cdr);
                    } catch (RosMsg.TooShort e) {
                        throw new RecordingFormatException(path, at, "MCAP message" + where + " (" + c.topic + ", " + c.type + "): " + e.getMessage());
                    }
                }
                default -> { }
            }
        }
    }
}
