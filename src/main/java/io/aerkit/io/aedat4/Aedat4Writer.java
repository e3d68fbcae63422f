package io.aerkit.io.aedat4;

import com.google.flatbuffers.FlatBufferBuilder;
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
    private final Codec codec;
    private final String infoNode;
    private final FlatBufferBuilder fb = new FlatBufferBuilder(1 << 16);
    private final ByteBuffer stage = ByteBuffer.allocate(STAGE_BYTES).order(ByteOrder.LITTLE_ENDIAN);
    private final DataTable table = new DataTable();
    private final int headerLength;
    private long pos;
    private boolean closed;

    public Aedat4Writer(Path path, WriteOptions options) throws IOException {
        compression = Compression.parse(options.compression());
        codec = new Codec(compression);
        SensorGeometry g = options.geometry();
        String src = g.camera().isEmpty() ? "aerkit" : g.camera();
        infoNode = StreamInfo.write(List.of(
                new StreamInfo(0, "EVTS", "events", g.width(), g.height(), src),
                new StreamInfo(1, "FRME", "frames", g.width(), g.height(), src),
                new StreamInfo(2, "IMUS", "imu", 0, 0, src),
                new StreamInfo(3, "TRIG", "triggers", 0, 0, src)), compression.name());
        ch = FileChannel.open(path, StandardOpenOption.CREATE, StandardOpenOption.TRUNCATE_EXISTING, StandardOpenOption.WRITE);
        ByteBuffer h = header(-1);
        headerLength = h.remaining();
        put(ByteBuffer.wrap(MAGIC));
        putInts(headerLength);
        put(h);
    }

    /** The IOHeader; built with forced defaults so that its size does not depend on the table position. */
    private ByteBuffer header(long tablePosition) {
        FlatBufferBuilder b = new FlatBufferBuilder(8192).forceDefaults(true);
        int info = b.createString(infoNode);
        b.startTable(3);
        b.addLong(IOH_DATA_TABLE_POSITION, tablePosition, -1);
        b.addOffset(IOH_INFO_NODE, info, 0);
        b.addInt(IOH_COMPRESSION, compression.code(), 0);
        b.finish(b.endTable(), "IOHE");
        return b.dataBuffer();
    }

    @Override
    public void write(Batch batch) throws IOException {
        if (closed) throw new IllegalStateException("writer is closed");
        EventPacket ev = batch.events();
        for (int i = 0; i < ev.size(); i += EVENTS_PER_PACKET) writeEvents(ev, i, Math.min(ev.size(), i + EVENTS_PER_PACKET));
        for (Frame f : batch.frames()) writeFrame(f);
        if (!batch.imu().isEmpty()) writeImu(batch.imu());
        if (!batch.triggers().isEmpty()) writeTriggers(batch.triggers());
    }

    private void writeEvents(EventPacket ev, int from, int to) throws IOException {
        int n = to - from;
        fb.clear();
        ByteBuffer v = fb.createUnintializedVector(EVENT_BYTES, n, 8);
        long[] t = ev.timestamps();
        short[] x = ev.xs();
        short[] y = ev.ys();
        byte[] p = ev.polarities();
        for (int i = 0, j = ev.offset() + from; i < n; i++, j++) {
            int o = i * EVENT_BYTES;
            v.putLong(o, t[j]);
            v.putShort(o + 8, x[j]);
            v.putShort(o + 10, y[j]);
            v.putInt(o + 12, p[j] != 0 ? 1 : 0);
        }
        finishElements(fb.endVector(), "EVTS");
        packet(0, n, ev.t(from), ev.t(to - 1));
    }

    private void writeImu(ImuPacket imu) throws IOException {
        int n = imu.size();
        fb.clear();
        int[] elems = new int[n];
        for (int i = 0; i < n; i++) {
            fb.startTable(IMU_FIELDS);
            fb.addLong(IMU_T, imu.t(i), 0);
            fb.addFloat(IMU_TEMP, imu.temperature(i), 0);
            fb.addFloat(IMU_AX, imu.ax(i), 0);
            fb.addFloat(IMU_AX + 1, imu.ay(i), 0);
            fb.addFloat(IMU_AX + 2, imu.az(i), 0);
            fb.addFloat(IMU_GX, imu.gx(i), 0);
            fb.addFloat(IMU_GX + 1, imu.gy(i), 0);
            fb.addFloat(IMU_GX + 2, imu.gz(i), 0);
            fb.addFloat(IMU_MX, imu.mx(i), 0);
            fb.addFloat(IMU_MX + 1, imu.my(i), 0);
            fb.addFloat(IMU_MX + 2, imu.mz(i), 0);
            elems[i] = fb.endTable();
        }
        finishElements(tableVector(elems), "IMUS");
        packet(2, n, imu.t(0), imu.t(n - 1));
    }

    private void writeTriggers(TriggerPacket tr) throws IOException {
        int n = tr.size();
        fb.clear();
        int[] elems = new int[n];
        for (int i = 0; i < n; i++) {
            fb.startTable(2);
            fb.addLong(TRIG_T, tr.t(i), 0);
            fb.addByte(TRIG_TYPE, (byte) tr.type(i), 0);
            elems[i] = fb.endTable();
        }
        finishElements(tableVector(elems), "TRIG");
        packet(3, n, tr.t(0), tr.t(n - 1));
    }

    private int tableVector(int[] elems) {
        fb.startVector(4, elems.length, 4);
        for (int i = elems.length - 1; i >= 0; i--) fb.addOffset(elems[i]);
        return fb.endVector();
    }

    private void finishElements(int vector, String id) {
        fb.startTable(1);
        fb.addOffset(ELEMENTS, vector, 0);
        fb.finishSizePrefixed(fb.endTable(), id);
    }

    private void writeFrame(Frame f) throws IOException {
        fb.clear();
        int pix;
        int depth;
        if (f.bitsPerSample() == 8) {
            pix = fb.createByteVector(f.data8());
            depth = 0;
        } else {
            short[] s = f.data16();
            ByteBuffer v = fb.createUnintializedVector(1, s.length * 2, 8);
            for (int i = 0; i < s.length; i++) v.putShort(2 * i, s[i]);
            pix = fb.endVector();
            depth = 2;
        }
        fb.startTable(FR_FIELDS);
        fb.addLong(FR_T, f.timestampUs(), 0);
        // aerkit's Frame keeps the exposure only: the frame readout span is written as the exposure's
        fb.addLong(FR_T_START_FRAME, f.exposureStartUs(), 0);
        fb.addLong(FR_T_END_FRAME, f.exposureEndUs(), 0);
        fb.addLong(FR_T_START_EXP, f.exposureStartUs(), 0);
        fb.addLong(FR_T_END_EXP, f.exposureEndUs(), 0);
        fb.addLong(FR_EXPOSURE, f.exposureEndUs() - f.exposureStartUs(), 0);
        fb.addOffset(FR_PIXELS, pix, 0);
        fb.addShort(FR_SIZE_X, (short) f.width(), 0);
        fb.addShort(FR_SIZE_Y, (short) f.height(), 0);
        fb.addShort(FR_POS_X, (short) f.positionX(), 0);
        fb.addShort(FR_POS_Y, (short) f.positionY(), 0);
        fb.addByte(FR_FORMAT, (byte) (((f.channels() - 1) << 3) | depth), 0);
        fb.finishSizePrefixed(fb.endTable(), "FRME");
        packet(1, 1, f.timestampUs(), f.timestampUs());
    }

    /** Writes the FlatBuffer just finished in {@link #fb} as one packet of {@code streamId}. */
    private void packet(int streamId, long elements, long tStart, long tEnd) throws IOException {
        ByteBuffer data = fb.dataBuffer();
        byte[] a = data.array();
        int off = data.arrayOffset() + data.position();
        int len = data.capacity() - data.position();
        ByteBuffer payload;
        if (compression == Compression.NONE) {
            payload = ByteBuffer.wrap(a, off, len);
        } else {
            int n = codec.compress(a, off, len);
            payload = ByteBuffer.wrap(codec.output().array(), 0, n);
        }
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
            ByteBuffer t = table.write(fb);
            if (compression == Compression.NONE) {
                put(t);
            } else {
                byte[] a = t.array();
                int off = t.arrayOffset() + t.position();
                int n = codec.compress(a, off, t.capacity() - t.position());
                put(ByteBuffer.wrap(codec.output().array(), 0, n));
            }
            flush();
            ByteBuffer h = header(tablePos);
            if (h.remaining() != headerLength) throw new IllegalStateException("IOHeader changed size");
            int at = MAGIC.length + 4;
            while (h.hasRemaining()) at += ch.write(h, at);
        } finally {
            codec.close();
            ch.close();
        }
    }
}
