package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;

import static io.aerkit.io.aedat4.Aedat4Schema.*;

/**
 * Writes AEDAT 4.0 as DV does: four streams (0 events EVTS, 1 frames FRME, 2 imu IMUS, 3 triggers
 * TRIG), each {@link #write} adding one packet per non-empty stream (events cut into packets of
 * at most {@value #EVENTS_PER_PACKET}), every packet one frame of the chosen compression, then on
 * {@link #close} the data table (ByteOffset = payload start, compressed as one frame with the
 * file's codec) and its position patched into the IOHeader.
 */
public final class Aedat4Writer implements RecordingWriter {
    static final int EVENTS_PER_PACKET = 1 << 15;
    private static final int STAGE_BYTES = 1 << 20;

    private final FileChannel ch;
    private final Compression compression;
    private final PacketEncoder encoder;
    private final String infoNode;
    private final ByteBuffer stage = ByteBuffer.allocate(STAGE_BYTES).order(ByteOrder.LITTLE_ENDIAN);
    private final DataTable table = new DataTable();
    private final int headerLength;
    private long pos;
    private boolean closed;

    public Aedat4Writer(Path path, WriteOptions options) throws IOException {
        compression = Compression.parse(options.compression());
        encoder = new PacketEncoder(compression);
        SensorGeometry g = options.geometry();
        String src = g.camera().isEmpty() ? "aerkit" : g.camera();
        infoNode = StreamInfo.write(List.of(
                new StreamInfo(0, "EVTS", "events", g.width(), g.height(), src),
                new StreamInfo(1, "FRME", "frames", g.width(), g.height(), src),
                new StreamInfo(2, "IMUS", "imu", 0, 0, src),
                new StreamInfo(3, "TRIG", "triggers", 0, 0, src)), compression.name());
        ch = FileChannel.open(path, StandardOpenOption.CREATE, StandardOpenOption.TRUNCATE_EXISTING, StandardOpenOption.WRITE);
        ByteBuffer h = PacketEncoder.ioHeader(compression, infoNode, -1);
        headerLength = h.remaining();
        put(ByteBuffer.wrap(MAGIC));
        putInts(headerLength);
        put(h);
    }

    @Override
    public void write(Batch batch) throws IOException {
        if (closed) throw new IllegalStateException("writer is closed");
        EventPacket ev = batch.events();
        for (int i = 0; i < ev.size(); i += EVENTS_PER_PACKET) {
            int to = Math.min(ev.size(), i + EVENTS_PER_PACKET);
            packet(0, encoder.events(ev, i, to), to - i, ev.t(i), ev.t(to - 1));
        }
        for (Frame f : batch.frames()) packet(1, encoder.frame(f), 1, f.timestampUs(), f.timestampUs());
        ImuPacket imu = batch.imu();
        if (!imu.isEmpty()) packet(2, encoder.imu(imu), imu.size(), imu.t(0), imu.t(imu.size() - 1));
        TriggerPacket tr = batch.triggers();
        if (!tr.isEmpty()) packet(3, encoder.triggers(tr), tr.size(), tr.t(0), tr.t(tr.size() - 1));
    }

    /** Writes {@code payload} as one packet of {@code streamId}, listed in the data table. */
    private void packet(int streamId, ByteBuffer payload, long elements, long tStart, long tEnd) throws IOException {
        int size = payload.remaining();
        putInts(streamId, size);
        table.add(pos, streamId, size, elements, tStart, tEnd);
        put(payload);
    }

    private void put(ByteBuffer b) throws IOException {
        pos += b.remaining();
        while (b.hasRemaining()) {
            if (!stage.hasRemaining()) flush();
            int n = Math.min(stage.remaining(), b.remaining());
            stage.put(stage.position(), b, b.position(), n);
            stage.position(stage.position() + n);
            b.position(b.position() + n);
        }
    }

    private void putInts(int... v) throws IOException {
        if (stage.remaining() < 4 * v.length) flush();
        for (int i : v) stage.putInt(i);
        pos += 4L * v.length;
    }

    private void flush() throws IOException {
        stage.flip();
        while (stage.hasRemaining()) ch.write(stage);
        stage.clear();
    }

    @Override
    public void close() throws IOException {
        if (closed) return;
        closed = true;
        try {
            long tablePos = pos;
            ByteBuffer t = table.write(encoder.builder());
            put(encoder.compress(t.array(), t.arrayOffset() + t.position(), t.capacity() - t.position()));
            flush();
            ByteBuffer h = PacketEncoder.ioHeader(compression, infoNode, tablePos);
            if (h.remaining() != headerLength) throw new IllegalStateException("IOHeader changed size");
            int at = MAGIC.length + 4;
            while (h.hasRemaining()) at += ch.write(h, at);
        } finally {
            encoder.close();
            ch.close();
        }
    }
}
