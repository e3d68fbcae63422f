package io.aerkit.io.aedat4;

import io.aerkit.event.SensorGeometry;
import io.aerkit.io.FileWindow;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.aedat4.Aedat4Schema.FbException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.Map;

import static io.aerkit.io.aedat4.Aedat4Schema.*;

/**
 * What an AEDAT 4.0 file declares before its packets: compression, streams (infoNode), sensor,
 * and the data table (read eagerly; a broken or missing table is reported after the packets, so
 * the data before it is still returned).
 */
final class Aedat4Header {
    /** Largest IOHeader accepted (real ones are a few KiB). */
    private static final int MAX_HEADER_BYTES = 16 << 20;

    private Compression compression;
    private Map<Integer, StreamInfo> streams;
    private SensorGeometry geometry;
    private long firstPacket;
    private long packetsEnd;
    private long tablePosition;
    private DataTable table;
    private String tableProblem;
    private long tableProblemAt;
    private RecordingFormatException.Kind tableProblemKind;
    /** The exception behind {@link #tableProblem}, kept as the error's cause; may be null. */
    private Throwable tableProblemCause;

    Compression compression() { return compression; }
    Map<Integer, StreamInfo> streams() { return streams; }
    SensorGeometry geometry() { return geometry; }
    long firstPacket() { return firstPacket; }

    /**
     * The packet headers the data table lists, as header offsets (ascending) and the header
     * {@code streamId << 32 | size} at each; empty without a usable table. The table's offsets
     * are taken to point at headers or at payloads (DV), whichever its first entry's points at the
     * first packet's real header; the lanes still check every header they take from here against
     * the file ({@link PacketLanes}).
     */
    long[][] tableHeaders(FileWindow w) throws IOException {
        long[][] none = {new long[0], new long[0]};
        if (table == null || table.size() == 0 || firstPacket + 8 > packetsEnd) return none;
        ByteBuffer first = w.readAt(firstPacket, 8);
        long shift;
        if (table.byteOffset(0) == firstPacket) shift = 0;
        else if (table.byteOffset(0) == firstPacket + 8) shift = 8;
        else return none;
        if (table.stream(0) != first.getInt(0) || table.packetSize(0) != first.getInt(4)) return none;
        int n = table.size();
        long[] at = new long[n];
        long[] hdr = new long[n];
        for (int i = 0; i < n; i++) {
            at[i] = table.byteOffset(i) - shift;
            if (i > 0 && at[i] <= at[i - 1]) return none; // not in file order: not an index of the packets
            hdr[i] = ((long) table.stream(i) << 32) | (table.packetSize(i) & 0xFFFFFFFFL);
        }
        return new long[][] {at, hdr};
    }
    long packetsEnd() { return packetsEnd; }
    boolean hasTable() { return table != null; }
    DataTable table() { return table; }

    static Aedat4Header read(Path path, FileWindow w) throws IOException {
        Aedat4Header h = new Aedat4Header();
        long fileSize = w.size();
        ByteBuffer magic = w.readAt(0, MAGIC.length);
        for (int i = 0; i < MAGIC.length; i++) {
            if (magic.limit() <= i || magic.get(i) != MAGIC[i]) {
                throw new RecordingFormatException(path, i, "not an AEDAT 4.0 file: it does not start with '#!AER-DAT4.0\\r\\n'");
            }
        }
        if (fileSize < MAGIC.length + 4) throw new RecordingFormatException(path, MAGIC.length, "file ends before the IOHeader length");
        long len = w.readAt(MAGIC.length, 4).getInt(0) & 0xFFFFFFFFL;
        long hdrStart = MAGIC.length + 4;
        if (len > fileSize - hdrStart) {
            throw new RecordingFormatException(path, MAGIC.length, "IOHeader length " + len + " exceeds the " + (fileSize - hdrStart) + " bytes left in the file");
        }
        if (len > MAX_HEADER_BYTES) throw new RecordingFormatException(path, MAGIC.length, "impossible IOHeader length " + len);
        ByteBuffer hb = w.readAt(hdrStart, (int) len);
        long dtp;
        try {
            dtp = h.parseIoHeader(hb, (int) len);
        } catch (FbException e) {
            throw new RecordingFormatException(path, hdrStart + e.at, "corrupt IOHeader: " + e.getMessage());
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            throw new RecordingFormatException(path, hdrStart, "corrupt IOHeader: an offset points outside its " + len + " bytes", e);
        }
        h.firstPacket = hdrStart + len;
        h.tablePosition = dtp;
        h.packetsEnd = fileSize;
        if (dtp >= 0) h.readTable(path, w, fileSize);
        return h;
    }

    /**
     * Parses the IOHeader FlatBuffer in {@code hb[0, len)} (as files and DV network streams carry it
     * after its length): compression, streams and sensor; returns the data table position (-1 when
     * none). Throws FbException for a broken FlatBuffer or an unusable infoNode (at 0), and
     * IndexOutOfBoundsException or IllegalArgumentException for an offset outside it.
     */
    long parseIoHeader(ByteBuffer hb, int len) throws FbException {
        FbTable t = new FbTable().at(root(hb, 0, len, "IOHE"), hb);
        int code = t.getInt(IOH_COMPRESSION, 0);
        compression = Compression.ofCode(code);
        if (compression == null) throw new FbException(0, "unknown compression code " + code + " (0..4 are defined)");
        long dtp = t.getLong(IOH_DATA_TABLE_POSITION, -1);
        String xml = t.string(IOH_INFO_NODE, len);
        if (xml == null) throw new FbException(0, "IOHeader has no infoNode (stream declarations)");
        try {
            streams = StreamInfo.parse(xml);
        } catch (IllegalArgumentException e) {
            throw new FbException(0, e.getMessage());
        }
        geometry = geometryOf(streams);
        return dtp;
    }

    private void readTable(Path path, FileWindow w, long fileSize) throws IOException {
        if (tablePosition < firstPacket) {
            problem(tablePosition, "IOHeader's dataTablePosition " + tablePosition + " points inside the header");
            return;
        }
        if (tablePosition > fileSize) {
            // packets are missing: those between the end of the file and the table
            problem(fileSize, "file ends at byte " + fileSize + " before the data table at byte " + tablePosition + " (truncated file?)",
                    RecordingFormatException.Kind.TRUNCATED);
            return;
        }
        if (tablePosition == fileSize) {
            problem(fileSize, "the file ends where its data table should start: the table is missing (every packet before it is complete)",
                    RecordingFormatException.Kind.INDEX_UNREADABLE);
            return;
        }
        packetsEnd = tablePosition;
        long n = fileSize - tablePosition;
        if (n > Codec.MAX_PACKET_BYTES) {
            problem(tablePosition, "impossible data table size " + n);
            return;
        }
        ByteBuffer raw = w.readAt(tablePosition, (int) n);
        ByteBuffer bb = raw;
        int len = (int) n;
        try {
            if (compression != Compression.NONE) {
                try (Codec c = new Codec(compression)) {
                    len = c.decompress(raw.array(), raw.arrayOffset(), (int) n);
                    bb = ByteBuffer.wrap(c.output().array().clone()).order(raw.order());
                }
            }
            table = DataTable.parse(bb, 0, len);
        } catch (Codec.DecodeException | FbException | IndexOutOfBoundsException | IllegalArgumentException e) {
            if (looksLikePacket(raw, n)) {
                // not a table cut short: the IOHeader points into the packets, and those after it would be lost
                problem(tablePosition, "the IOHeader's data table position points at what looks like a packet header (stream "
                        + raw.getInt(raw.position()) + ", " + raw.getInt(raw.position() + 4) + " bytes), not at a data table: damaged header");
                tableProblemCause = e;
                return;
            }
            boolean own = e instanceof Codec.DecodeException || e instanceof FbException;
            problem(tablePosition, e instanceof Codec.DecodeException ? "undecodable " + compression + " data table: " + e.getMessage()
                    : e instanceof FbException ? "corrupt data table: " + e.getMessage()
                    : "corrupt data table: an offset points outside it", RecordingFormatException.Kind.INDEX_UNREADABLE);
            if (!own) tableProblemCause = e;
        }
    }

    /**
     * True when the bytes where the table should start read as a packet header of a declared
     * stream whose payload fits in the file: a damaged table position, not a table cut short.
     */
    private boolean looksLikePacket(ByteBuffer raw, long n) {
        if (n < 8) return false;
        int stream = raw.getInt(raw.position());
        int size = raw.getInt(raw.position() + 4);
        return streams.containsKey(stream) && size > 0 && size <= n - 8;
    }

    private void problem(long at, String msg) {
        problem(at, msg, RecordingFormatException.Kind.DAMAGED);
    }

    /**
     * A table that does not decode where the IOHeader says it starts is INDEX_UNREADABLE: the
     * packets before it were all read (a file cut inside its table lost no events).
     */
    private void problem(long at, String msg, RecordingFormatException.Kind kind) {
        tableProblem = msg;
        tableProblemAt = at;
        tableProblemKind = kind;
    }

    /** Called when the packets are exhausted: a missing or broken table is an error then. */
    void failIfTableBroken(Path path) throws RecordingFormatException {
        if (tableProblem != null) {
            throw RecordingFormatException.of(path, tableProblemAt, tableProblemKind, tableProblem, tableProblemCause);
        }
    }

    /**
     * File offset of the packet header to resume from for data at or after {@code timeUs}: the
     * earliest packet of a decoded stream whose time range ends at or after it. Entries are
     * checked against the packet headers; DV stores the payload offset, jAER the header offset.
     */
    long seekOffset(long timeUs, FileWindow w, int... decodedStreams) throws IOException {
        if (table == null) return firstPacket;
        long best = Long.MAX_VALUE;
        for (int i = 0; i < table.size(); i++) {
            if (table.timestampEnd(i) < timeUs || !contains(decodedStreams, table.stream(i))) continue;
            best = Math.min(best, table.byteOffset(i));
        }
        if (best == Long.MAX_VALUE) return packetsEnd;
        for (long cand : new long[]{best - 8, best}) {
            if (cand < firstPacket || cand + 8 > packetsEnd) continue;
            ByteBuffer hdr = w.readAt(cand, 8);
            int sid = hdr.getInt(0);
            for (int i = 0; i < table.size(); i++) {
                if (table.byteOffset(i) == best && table.stream(i) == sid && table.packetSize(i) == hdr.getInt(4)) return cand;
            }
        }
        return firstPacket;
    }

    private static boolean contains(int[] a, int v) {
        for (int x : a) if (x == v) return true;
        return false;
    }

    private static SensorGeometry geometryOf(Map<Integer, StreamInfo> streams) {
        StreamInfo best = null;
        for (StreamInfo s : streams.values()) {
            if (s.sizeX() <= 0 || s.sizeY() <= 0) continue;
            if (best == null || (s.type().equals("EVTS") && !best.type().equals("EVTS"))) best = s;
        }
        String camera = "";
        for (StreamInfo s : streams.values()) if (!s.source().isEmpty()) { camera = s.source(); break; }
        if (best != null && !best.source().isEmpty()) camera = best.source();
        // no stream declares a size: DV's default camera (DAVIS346); documented in docs/formats.md
        return best == null ? new SensorGeometry(346, 260, camera) : new SensorGeometry(best.sizeX(), best.sizeY(), camera);
    }
}
