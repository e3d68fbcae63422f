package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;

/**
 * AEDAT 4.0 packets outside a file: what a DV network stream carries (docs/formats.md, "DV
 * network streams"): an int32 length and the IOHeader FlatBuffer, then packets {@code int32
 * streamId, int32 size, body} with no data table. The header parse, the packet decoder and the
 * packet encoder are the file reader's and writer's own ({@link Aedat4Header#parseIoHeader},
 * {@link PacketDecoder#packet}, {@link PacketEncoder}); only the framing is the caller's.
 */
public final class Aedat4Stream {
    /** Largest IOHeader accepted (real ones are under a KiB). */
    public static final int MAX_HEADER_BYTES = 1 << 20;
    /** Largest packet body accepted, compressed or not: bounds memory whatever a size field claims. */
    public static final int MAX_PACKET_BYTES = Codec.MAX_PACKET_BYTES;
    /** Events per packet written (as the file writer). */
    public static final int EVENTS_PER_PACKET = Aedat4Writer.EVENTS_PER_PACKET;

    private Aedat4Stream() { }

    /** Content that is not what the format says; {@code at} is the offset inside the header or packet body. */
    public static final class FormatProblem extends Exception {
        public final long at;

        FormatProblem(long at, String msg, Throwable cause) {
            super(msg, cause);
            this.at = at;
        }
    }

    /** One declared stream. */
    public record Declared(int id, String type, String name, int sizeX, int sizeY, String source) { }

    /** What a stream's IOHeader declares. */
    public static final class Header {
        private final Aedat4Header h;

        private Header(Aedat4Header h) { this.h = h; }

        /** Parses the IOHeader FlatBuffer in {@code b[0, len)}. */
        public static Header parse(byte[] b, int len) throws FormatProblem {
            Aedat4Header h = new Aedat4Header();
            try {
                h.parseIoHeader(ByteBuffer.wrap(b, 0, len).slice().order(ByteOrder.LITTLE_ENDIAN), len);
            } catch (FbException e) {
                throw new FormatProblem(e.at, "corrupt IOHeader: " + e.getMessage(), null);
            } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
                throw new FormatProblem(0, "corrupt IOHeader: an offset points outside its " + len + " bytes", e);
            }
            return new Header(h);
        }

        public Compression compression() { return h.compression(); }
        public SensorGeometry geometry() { return h.geometry(); }

        public List<Declared> streams() {
            List<Declared> l = new ArrayList<>();
            for (StreamInfo s : h.streams().values()) l.add(new Declared(s.id(), s.type(), s.name(), s.sizeX(), s.sizeY(), s.source()));
            return l;
        }

        /**
         * Why {@code other} (the header of a reconnection) is not the same source as this one, or
         * null when it is: the same streams (ids and types), sensor size and camera.
         */
        public String differenceFrom(Header other) {
            if (!geometry().equals(other.geometry())) return "the sensor changed from " + describe(geometry()) + " to " + describe(other.geometry());
            Map<Integer, StreamInfo> a = h.streams();
            Map<Integer, StreamInfo> b = other.h.streams();
            if (a.size() != b.size()) return "the stream declared " + a.size() + " streams and now declares " + b.size();
            for (StreamInfo s : a.values()) {
                StreamInfo t = b.get(s.id());
                if (t == null || !t.type().equals(s.type())) return "stream " + s.id() + " (" + s.type() + ") is now " + (t == null ? "undeclared" : t.type());
            }
            return null;
        }

        private static String describe(SensorGeometry g) {
            return g.width() + "x" + g.height() + (g.camera().isEmpty() ? "" : " '" + g.camera() + "'");
        }
    }

    /**
     * The bytes a server sends first: the int32 length and the IOHeader of one stream (id 0) of
     * {@code type} (EVTS, FRME, IMUS or TRIG) from sensor {@code g}, dataTablePosition -1.
     */
    public static byte[] serverHeader(String type, String name, SensorGeometry g, Compression compression) {
        String src = g.camera().isEmpty() ? "aerkit" : g.camera();
        boolean sized = type.equals("EVTS") || type.equals("FRME");
        String info = StreamInfo.write(List.of(new StreamInfo(0, type, name, sized ? g.width() : 0, sized ? g.height() : 0, src)), compression.name());
        ByteBuffer h = PacketEncoder.ioHeader(compression, info, -1);
        ByteBuffer out = ByteBuffer.allocate(4 + h.remaining()).order(ByteOrder.LITTLE_ENDIAN);
        out.putInt(h.remaining()).put(h);
        return out.array();
    }

    /** Decodes the packet bodies of one stream, as the file reader does. Not thread-safe. */
    public static final class Decoder implements AutoCloseable {
        private final Header header;
        private final DropCounts drops;
        private final Codec codec;
        private final PacketDecoder decoder;
        /** A compressed body's copy for the codec, and its decompressed bytes. */
        private final GrowableBytes raw = new GrowableBytes(1 << 16);
        private final GrowableBytes unpacked = new GrowableBytes(1 << 16);
        private final int[] firstOfKind = {Integer.MIN_VALUE, Integer.MIN_VALUE, Integer.MIN_VALUE, Integer.MIN_VALUE};

        /** Drops (outside the sensor, out of order, skipped streams) are counted into {@code drops}. */
        public Decoder(Header header, DropCounts drops) {
            this.header = header;
            this.drops = drops;
            codec = new Codec(header.compression());
            SensorGeometry g = header.geometry();
            decoder = new PacketDecoder(g.width(), g.height(), drops);
            String[] types = {"EVTS", "FRME", "IMUS", "TRIG"};
            for (StreamInfo s : header.h.streams().values()) {
                for (int k = 0; k < 4; k++) if (s.type().equals(types[k]) && firstOfKind[k] == Integer.MIN_VALUE) firstOfKind[k] = s.id();
            }
        }

        /** True when {@code streamId} is declared by the header. */
        public boolean declares(int streamId) { return header.h.streams().containsKey(streamId); }

        /**
         * Decodes the body of a packet of {@code streamId}, {@code body[0, size)} (little-endian,
         * heap or direct: a socket's read buffer, decoded where it is when the stream is
         * uncompressed), into {@code into}. A declared stream of a type aerkit does not decode
         * (POSE, BBOX, ...) is skipped and counted as {@code stream_<TYPE>_packets}; false then.
         * The limit of {@code body} is set to {@code size}.
         */
        public boolean decode(int streamId, ByteBuffer body, int size, Batch into) throws FormatProblem {
            StreamInfo s = header.h.streams().get(streamId);
            if (s == null) throw new FormatProblem(0, "a packet of stream " + streamId + ", which the header does not declare", null);
            int kind = -1;
            for (int k = 0; k < 4; k++) if (firstOfKind[k] == streamId) kind = k;
            if (kind < 0) {
                drops.increment("stream_" + s.type() + "_packets");
                return false;
            }
            try {
                decoder.packet(kind, codec, body, size, raw, unpacked, into);
            } catch (Codec.DecodeException e) {
                throw new FormatProblem(e.at, "undecodable " + header.compression() + " packet of " + size + " bytes: " + e.getMessage(), null);
            } catch (FbException e) {
                throw new FormatProblem(e.at, "corrupt packet FlatBuffer: " + e.getMessage(), null);
            } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
                throw new FormatProblem(0, "corrupt packet FlatBuffer: offset outside the packet (" + e.getMessage() + ")", e);
            }
            return true;
        }

        @Override public void close() { codec.close(); }
    }

    /**
     * Encodes a server's packets (stream id 0), each with its 8-byte packet header, as the file
     * writer encodes its packets. Not thread-safe.
     */
    public static final class Encoder implements AutoCloseable {
        private final PacketEncoder enc;

        public Encoder(Compression compression) { enc = new PacketEncoder(compression); }

        /** Hands the packets of {@code type} (EVTS, FRME, IMUS, TRIG) in {@code b} to {@code sink}, as fresh arrays. */
        public void packets(Batch b, String type, Consumer<byte[]> sink) {
            switch (type) {
                case "EVTS" -> events(b.events(), sink);
                case "FRME" -> { for (Frame f : b.frames()) sink.accept(framed(enc.frame(f))); }
                case "IMUS" -> { if (!b.imu().isEmpty()) sink.accept(framed(enc.imu(b.imu()))); }
                case "TRIG" -> { if (!b.triggers().isEmpty()) sink.accept(framed(enc.triggers(b.triggers()))); }
                default -> throw new IllegalArgumentException("no packets of type " + type);
            }
        }

        /** The EVTS packets of {@code ev}, at most {@value Aedat4Writer#EVENTS_PER_PACKET} events each. */
        public void events(EventPacket ev, Consumer<byte[]> sink) {
            for (int i = 0; i < ev.size(); i += EVENTS_PER_PACKET) sink.accept(framed(enc.events(ev, i, Math.min(ev.size(), i + EVENTS_PER_PACKET))));
        }

        /**
         * Adds {@code deltaUs} in place to the timestamp of every event of {@code packet}, an
         * uncompressed EVTS packet as {@link #events} makes them (int32 stream id, int32 size, the
         * size-prefixed FlatBuffer): the 8-byte timestamps at the offsets the FlatBuffer's root
         * table and vector give, nothing else touched. Returns the number of events. For a harness
         * that resends one encoded packet with later timestamps instead of encoding it again.
         */
        public static int shiftEventTimestamps(byte[] packet, long deltaUs) {
            return shiftEventTimestamps(ByteBuffer.wrap(packet), deltaUs);
        }

        /**
         * As {@link #shiftEventTimestamps(byte[], long)} for the packet at {@code [position, limit)}
         * of {@code packet} (heap or direct); its position, limit and byte order are not changed.
         */
        public static int shiftEventTimestamps(ByteBuffer packet, long deltaUs) {
            ByteBuffer b = packet.slice().order(ByteOrder.LITTLE_ENDIAN);
            int len = b.limit();
            int fb = 12; // after the stream id, the size and the FlatBuffer's own size prefix
            if (len < fb + 8 || b.get(fb + 4) != 'E' || b.get(fb + 5) != 'V' || b.get(fb + 6) != 'T' || b.get(fb + 7) != 'S') {
                throw new IllegalArgumentException("not an uncompressed EVTS packet");
            }
            int root = fb + b.getInt(fb);
            int vt = root - b.getInt(root);
            int vtBytes = b.getShort(vt) & 0xFFFF;
            int field = 4 + 2 * Aedat4Schema.ELEMENTS < vtBytes ? b.getShort(vt + 4 + 2 * Aedat4Schema.ELEMENTS) & 0xFFFF : 0;
            if (field == 0) return 0;
            int ref = root + field;
            int vec = ref + b.getInt(ref);
            int n = b.getInt(vec);
            if (n < 0 || vec + 4 + (long) n * Aedat4Schema.EVENT_BYTES > len) throw new IllegalArgumentException("EVTS vector outside the packet");
            for (int i = 0, o = vec + 4; i < n; i++, o += Aedat4Schema.EVENT_BYTES) b.putLong(o, b.getLong(o) + deltaUs);
            return n;
        }

        private static byte[] framed(ByteBuffer body) {
            ByteBuffer out = ByteBuffer.allocate(8 + body.remaining()).order(ByteOrder.LITTLE_ENDIAN);
            out.putInt(0).putInt(body.remaining()).put(body);
            return out.array();
        }

        @Override public void close() { enc.close(); }
    }
}
