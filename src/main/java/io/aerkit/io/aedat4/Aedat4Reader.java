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
import java.nio.channels.FileChannel;
import java.nio.file.StandardOpenOption;
import java.nio.file.Path;
import java.util.Map;

/**
 * Reads AEDAT 4.0 (DV, dv-processing, faery, aestream): the IOHeader, then packets
 * {@code int32 streamId, int32 size, payload} until the data table. EVTS, FRME, IMUS and TRIG
 * streams are decoded (the first stream of each type); packets of other streams are skipped and
 * counted as {@code stream_<TYPE>_packets}. Packets are read and decompressed a few ahead on a worker
 * thread ({@link PacketPrefetcher}); memory is bounded by a few packets, whatever the file size.
 * Seeks by time through the file data table (or, without one, by decoding from the start).
 */
public final class Aedat4Reader extends AbstractRecordingReader {
    /** The FileWindow only serves the header and the data table. */
    private static final int WINDOW_BYTES = 1 << 16;

    private final FileWindow window;
    private final FileChannel channel;
    private final PacketPrefetcher prefetcher;
    /** File offset of the next packet header. */
    private long position;
    /** Most events seen in one packet so far (to stop gathering before a chunk outgrows a batch). */
    private int largestPacketEvents = 1;
    private boolean reachedEnd;
    private final Aedat4Header header;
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
        channel = FileChannel.open(path, StandardOpenOption.READ);
        Map<Integer, StreamInfo> streams = header.streams();
        eventsStream = firstOf(streams, "EVTS");
        framesStream = firstOf(streams, "FRME");
        imuStream = firstOf(streams, "IMUS");
        triggersStream = firstOf(streams, "TRIG");
        SensorGeometry g = header.geometry();
        decoder = new PacketDecoder(g.width(), g.height(), dropped);
        position = header.firstPacket();
        prefetcher = new PacketPrefetcher(path, channel, header.compression(), new PacketPrefetcher.Layout() {
            @Override public long packetsEnd() { return header.packetsEnd(); }
            @Override public boolean hasTable() { return header.hasTable(); }
            @Override public boolean decoded(int streamId) { return decodes(streamId); }
        });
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
        if (reachedEnd) {
            header.failIfTableBroken(path);
            return false;
        }
        if (!prefetcher.running()) prefetcher.start(position);
        boolean decoded = false;
        while (true) {
            PacketPrefetcher.Packet p = prefetcher.next();
            try {
                if (p.error != null) {
                    if (p.error instanceof IOException e) throw e;
                    if (p.error instanceof RuntimeException e) throw e;
                    throw (Error) p.error;
                }
                if (p.end) {
                    reachedEnd = true;
                    if (decoded) return true;
                    header.failIfTableBroken(path);
                    return false;
                }
                position = p.at + 8 + p.size;
                if (!p.decode) {
                    StreamInfo s = header.streams().get(p.streamId);
                    dropped.increment(s == null ? "stream_undeclared_packets" : "stream_" + s.type() + "_packets");
                    continue;
                }
                int before = chunk.events().size();
                decodePacket(chunk, kindOf(p.streamId), p.at, p.data, p.len);
                decoded = true;
                // gather packets up to the batch size, so the base class can hand the chunk over whole
                largestPacketEvents = Math.max(largestPacketEvents, chunk.events().size() - before);
                if (chunk.events().size() + largestPacketEvents > options.maxEvents()) return true;
            } finally {
                prefetcher.recycle(p);
            }
        }
    }

    private int kindOf(int streamId) {
        return streamId == eventsStream ? 0 : streamId == framesStream ? 1 : streamId == imuStream ? 2 : 3;
    }

    private boolean decodes(int streamId) {
        return streamId == eventsStream || streamId == framesStream || streamId == imuStream || streamId == triggersStream;
    }

    private void decodePacket(Batch chunk, int kind, long at, ByteBuffer bb, int len) throws IOException {
        try {
            switch (kind) {
                case 0 -> decoder.events(bb, 0, len, chunk.events());
                case 1 -> decoder.frame(bb, 0, len, chunk.frames());
                case 2 -> decoder.imu(bb, 0, len, chunk.imu());
                default -> decoder.triggers(bb, 0, len, chunk.triggers());
            }
        } catch (FbException e) {
            throw corrupt(at, e.at, e.getMessage());
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            throw corrupt(at, 0, "offset outside the packet (" + e.getMessage() + ")");
        }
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
        position = header.seekOffset(timeUs, window, eventsStream, framesStream, imuStream, triggersStream);
        reachedEnd = false;
        prefetcher.start(position);
    }

    @Override
    public void close() throws IOException {
        prefetcher.close();
        channel.close();
        window.close();
    }
}
