package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.FileWindow;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.StandardOpenOption;
import java.nio.file.Path;
import java.util.Map;

/**
 * Reads AEDAT 4.0 (DV, dv-processing, faery, aestream): the IOHeader, then packets
 * {@code int32 streamId, int32 size, payload} until the data table. EVTS, FRME, IMUS and TRIG
 * streams are decoded (the first stream of each type); packets of other streams are skipped and
 * counted as {@code stream_<TYPE>_packets}. Packets are read, decompressed and decoded ahead on
 * worker threads ({@link PacketLanes}); memory is bounded by a few parts of about a batch each,
 * whatever the file size.
 * Seeks by time through the file data table (or, without one, by decoding from the start).
 */
public final class Aedat4Reader extends AbstractRecordingReader {
    /** The FileWindow only serves the header and the data table. */
    private static final int WINDOW_BYTES = 1 << 16;

    private final FileWindow window;
    private final FileChannel channel;
    private final PacketLanes lanes;
    /** File offset of the packet header where decoding (re)starts. */
    private long position;
    /** Elements before this time are skipped (after a seek). */
    private long skipBeforeUs = Long.MIN_VALUE;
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
        final long[][] known;
        try {
            header = Aedat4Header.read(path, window);
            known = header.tableHeaders(window);
            channel = FileChannel.open(path, StandardOpenOption.READ);
        } catch (IOException | RuntimeException e) {
            window.close();
            throw e;
        }
        Map<Integer, StreamInfo> streams = header.streams();
        eventsStream = firstOf(streams, "EVTS");
        framesStream = firstOf(streams, "FRME");
        imuStream = firstOf(streams, "IMUS");
        triggersStream = firstOf(streams, "TRIG");
        SensorGeometry g = header.geometry();
        decoder = new PacketDecoder(g.width(), g.height(), dropped);
        position = header.firstPacket();
        try {
            lanes = openLanes(options, g, known);
        } catch (RuntimeException e) {
            // a refused format option: nothing stays open
            channel.close();
            window.close();
            throw e;
        }
    }

    private PacketLanes openLanes(ReadOptions options, SensorGeometry g, long[][] known) {
        int laneCount;
        String lanesText = options.formatOption(PacketLanes.LANES_OPTION, Integer.toString(PacketLanes.defaultLanes())).trim();
        try {
            laneCount = Integer.parseInt(lanesText);
        } catch (NumberFormatException e) {
            laneCount = 0;
        }
        if (laneCount < 1 || laneCount > 8) throw new io.aerkit.io.FormatOptionException(PacketLanes.LANES_OPTION + " must be a whole number 1..8, not '" + lanesText + "'");
        String mapText = options.formatOption(PacketLanes.MAP_OPTION, "true").trim();
        if (!mapText.equals("true") && !mapText.equals("false")) throw new io.aerkit.io.FormatOptionException(PacketLanes.MAP_OPTION + " must be true or false, not '" + mapText + "'");
        return new PacketLanes(path, channel, header.compression(), laneCount, mapText.equals("true"), options.maxEvents(), new PacketLayout() {
            @Override public long packetsEnd() { return header.packetsEnd(); }
            @Override public boolean hasTable() { return header.hasTable(); }
            @Override public int kind(int streamId) { return kindOf(streamId); }
            @Override public String skippedReason(int streamId) {
                StreamInfo s = header.streams().get(streamId);
                return s == null ? "stream_undeclared_packets" : "stream_" + s.type() + "_packets";
            }
            @Override public PacketDecoder newDecoder(DropCounts drops) { return new PacketDecoder(g.width(), g.height(), drops); }
            @Override public long[][] knownHeaders() { return known; }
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
        if (!lanes.running()) lanes.start(position, skipBeforeUs);
        while (true) {
            Part p = lanes.next();
            if (p.packets > 0) {
                if (decoder.follows(p.decoder)) {
                    // the part decoded in parallel is what a sequential decoder gives: take it whole
                    chunk.events().swapContents(p.batch.events());
                    chunk.frames().addAll(p.batch.frames());
                    chunk.imu().addAll(p.batch.imu());
                    chunk.triggers().addAll(p.batch.triggers());
                    dropped.addAll(p.drops);
                    decoder.continueAfter(p.decoder);
                } else {
                    // elements older than ones before the part (a file out of order): decode the
                    // part again here, in sequence, so the drops are exactly a sequential reader's
                    lanes.redecode(p, decoder, chunk, dropped);
                }
            }
            if (p.error != null) {
                reachedEnd = true; // nothing is read after damage
                if (p.error instanceof RuntimeException r) throw r;
                if (p.error instanceof Error r) throw r;
                IOException e = p.error instanceof IOException io ? io : new IOException(p.error.getMessage(), p.error);
                if (e instanceof RecordingFormatException f && endsInsidePacketAt(f.offset())) e = RecordingFormatException.truncated(f);
                if (chunk.isEmpty()) throw e;
                failAfterPending(e);
                return true;
            }
            if (p.end) {
                reachedEnd = true;
                if (!chunk.isEmpty()) return true;
                header.failIfTableBroken(path);
                return false;
            }
            if (!chunk.isEmpty()) return true;
        }
    }

    /**
     * True when the file ends inside the packet that starts at {@code at}: in its 8-byte header,
     * or before the end of the payload its header declares (a possible size). Without a data table
     * that is a recording cut short; with one the table follows the packets, so it is damage.
     */
    private boolean endsInsidePacketAt(long at) throws IOException {
        long fileSize = window.size();
        if (header.hasTable() || at < header.firstPacket() || at >= fileSize) return false;
        if (fileSize - at < 8) return true;
        int size = window.readAt(at + 4, 4).getInt();
        return size >= 0 && size <= Codec.MAX_PACKET_BYTES && size > fileSize - at - 8;
    }

    private int kindOf(int streamId) {
        return streamId == eventsStream ? 0 : streamId == framesStream ? 1 : streamId == imuStream ? 2
                : streamId == triggersStream ? 3 : -1;
    }

    @Override public boolean canSeek() { return true; }

    @Override
    public void seek(long timeUs) throws IOException {
        discardPending();
        decoder.restart(timeUs);
        skipBeforeUs = timeUs;
        position = header.seekOffset(timeUs, window, eventsStream, framesStream, imuStream, triggersStream);
        reachedEnd = false;
        lanes.start(position, skipBeforeUs);
    }

    @Override
    public void close() throws IOException {
        lanes.close();
        channel.close();
        window.close();
    }
}
