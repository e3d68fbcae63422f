package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.FileWindow;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Map;

/**
 * Reads AEDAT 4.0 (DV, dv-processing, faery, aestream): the IOHeader, then packets
 * {@code int32 streamId, int32 size, payload} until the data table. EVTS, FRME, IMUS and TRIG
 * streams are decoded (the first stream of each type); packets of other streams are skipped and
 * counted as {@code stream_<TYPE>_packets}. Memory is the read window plus the largest packet.
 * Seeks by time through the file data table (or, without one, by decoding from the start).
 */
public final class Aedat4Reader extends AbstractRecordingReader {
    private static final int WINDOW_BYTES = 8 << 20;

    private final FileWindow window;
    private final Aedat4Header header;
    private final Codec codec;
    private final PacketDecoder decoder;
    private final int eventsStream;
    private final int framesStream;
    private final int imuStream;
    private final int triggersStream;

    public Aedat4Reader(Path path, ReadOptions options) throws IOException {
        super(path, options);
        window = new FileWindow(path, WINDOW_BYTES, ByteOrder.LITTLE_ENDIAN);
        try {
            header = Aedat4Header.read(path, window);
        } catch (IOException | RuntimeException e) {
            window.close();
            throw e;
        }
        codec = new Codec(header.compression());
        Map<Integer, StreamInfo> streams = header.streams();
        eventsStream = firstOf(streams, "EVTS");
        framesStream = firstOf(streams, "FRME");
        imuStream = firstOf(streams, "IMUS");
        triggersStream = firstOf(streams, "TRIG");
        SensorGeometry g = header.geometry();
        decoder = new PacketDecoder(g.width(), g.height(), dropped);
        window.seek(header.firstPacket());
    }

    private static int firstOf(Map<Integer, StreamInfo> streams, String type) {
        for (StreamInfo s : streams.values()) if (s.type().equals(type)) return s.id();
        return Integer.MIN_VALUE;
    }

    @Override public String format() { return Aedat4FormatProvider.NAME; }
    @Override public SensorGeometry geometry() { return header.geometry(); }
    /** The file's packet compression. */
    public Compression compression() { return header.compression(); }
    /** The declared streams by id. */
    public Map<Integer, StreamInfo> streams() { return header.streams(); }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        long end = header.packetsEnd();
        while (true) {
            long at = window.position();
            if (at >= end) {
                header.failIfTableBroken(path);
                return false;
            }
            if (end - at < 8) {
                throw new RecordingFormatException(path, at, "file ends inside a packet header (" + (end - at) + " of 8 bytes)");
            }
            window.require(8);
            ByteBuffer w = window.buffer();
            int streamId = w.getInt(w.position());
            int size = w.getInt(w.position() + 4);
            if (size < 0 || size > Codec.MAX_PACKET_BYTES) {
                throw new RecordingFormatException(path, at + 4, "impossible packet size " + Integer.toUnsignedString(size) + " (stream " + streamId + ")");
            }
            if (size > end - at - 8) {
                throw new RecordingFormatException(path, at, "packet of stream " + streamId + " declares " + size
                        + " bytes but only " + (end - at - 8) + " remain" + (header.hasTable() ? " before the data table" : " in the file")
                        + " (truncated file?)");
            }
            int kind = streamId == eventsStream ? 0 : streamId == framesStream ? 1 : streamId == imuStream ? 2
                    : streamId == triggersStream ? 3 : -1;
            if (kind < 0) {
                StreamInfo s = header.streams().get(streamId);
                dropped.increment(s == null ? "stream_undeclared_packets" : "stream_" + s.type() + "_packets");
                window.skip(8L + size);
                continue;
            }
            decodePacket(chunk, kind, at, size);
            return true;
        }
    }

    private void decodePacket(Batch chunk, int kind, long at, int size) throws IOException {
        ByteBuffer bb;
        int start;
        int len;
        boolean inWindow = size + 8 <= WINDOW_BYTES;
        ByteBuffer big = null;
        if (inWindow) {
            window.require(8 + size);
            bb = window.buffer();
            start = bb.position() + 8;
        } else {
            big = window.readAt(at + 8, size);
            bb = big;
            start = 0;
        }
        len = size;
        if (header.compression() != Compression.NONE) {
            try {
                len = codec.decompress(bb.array(), bb.arrayOffset() + start, size);
            } catch (Codec.DecodeException e) {
                throw new RecordingFormatException(path, at + 8 + e.at, "undecodable " + header.compression() + " packet of "
                        + size + " bytes at byte " + at + ": " + e.getMessage());
            }
            bb = codec.output().buffer();
            start = 0;
        }
        try {
            switch (kind) {
                case 0 -> decoder.events(bb, start, len, chunk.events());
                case 1 -> decoder.frame(bb, start, len, chunk.frames());
                case 2 -> decoder.imu(bb, start, len, chunk.imu());
                default -> decoder.triggers(bb, start, len, chunk.triggers());
            }
        } catch (FbException e) {
            throw corrupt(at, e.at, e.getMessage());
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            throw corrupt(at, 0, "offset outside the packet (" + e.getMessage() + ")");
        }
        window.skip(8L + size);
    }

    private RecordingFormatException corrupt(long at, int inner, String msg) {
        String where = header.compression() == Compression.NONE ? "" : " (offset " + inner + " after decompression)";
        long off = header.compression() == Compression.NONE ? at + 8 + inner : at;
        return new RecordingFormatException(path, off, "corrupt packet FlatBuffer at byte " + at + where + ": " + msg);
    }

    @Override public boolean canSeek() { return true; }

    @Override
    public void seek(long timeUs) throws IOException {
        discardPending();
        decoder.restart(timeUs);
        window.seek(header.seekOffset(timeUs, window, eventsStream, framesStream, imuStream, triggersStream));
    }

    @Override
    public void close() throws IOException {
        codec.close();
        window.close();
    }
}
