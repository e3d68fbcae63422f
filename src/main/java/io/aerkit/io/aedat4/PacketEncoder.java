package io.aerkit.io.aedat4;

import com.google.flatbuffers.FlatBufferBuilder;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.TriggerPacket;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;

import static io.aerkit.io.aedat4.Aedat4Schema.*;

/**
 * Builds AEDAT 4.0 packet bodies: the size-prefixed EVTS, FRME, IMUS and TRIG FlatBuffers,
 * compressed as one frame of the stream's codec. Files ({@link Aedat4Writer}) and DV network
 * streams ({@link Aedat4Stream.Encoder}) both write what this builds: their framing differs, their
 * packets do not. Each method returns a view of a reused buffer, valid until the next call. Not
 * thread-safe.
 */
final class PacketEncoder implements AutoCloseable {
    private static final VarHandle LONG_LE = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle INT_LE = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    private final Compression compression;
    private final Codec codec;
    private final FlatBufferBuilder fb = new FlatBufferBuilder(1 << 16);

    PacketEncoder(Compression compression) {
        this.compression = compression;
        codec = new Codec(compression);
    }

    /** The builder, for the file's data table (built after the packets). */
    FlatBufferBuilder builder() { return fb; }

    /** The IOHeader FlatBuffer (not size-prefixed), with forced defaults so that its size does not depend on the table position. */
    static ByteBuffer ioHeader(Compression compression, String infoNode, long tablePosition) {
        FlatBufferBuilder b = new FlatBufferBuilder(8192).forceDefaults(true);
        int info = b.createString(infoNode);
        b.startTable(3);
        b.addLong(IOH_DATA_TABLE_POSITION, tablePosition, -1);
        b.addOffset(IOH_INFO_NODE, info, 0);
        b.addInt(IOH_COMPRESSION, compression.code(), 0);
        b.finish(b.endTable(), "IOHE");
        return b.dataBuffer();
    }

    /** The body of an EVTS packet of events {@code [from, to)} of {@code ev}. */
    ByteBuffer events(EventPacket ev, int from, int to) {
        int n = to - from;
        fb.clear();
        ByteBuffer v = fb.createUnintializedVector(EVENT_BYTES, n, 8);
        long[] t = ev.timestamps();
        short[] x = ev.xs();
        short[] y = ev.ys();
        byte[] p = ev.polarities();
        // straight into the builder's array (a heap buffer, as finished() relies on): no bounds check per field
        byte[] a = v.array();
        int base = v.arrayOffset() + v.position();
        for (int i = 0, j = ev.offset() + from; i < n; i++, j++) {
            int o = base + i * EVENT_BYTES;
            LONG_LE.set(a, o, t[j]);
            // x and y as one little-endian int32, then the polarity word
            INT_LE.set(a, o + 8, (x[j] & 0xFFFF) | (y[j] << 16));
            INT_LE.set(a, o + 12, p[j] != 0 ? 1 : 0);
        }
        finishElements(fb.endVector(), "EVTS");
        return finished();
    }

    /** The body of an IMUS packet of every sample of {@code imu} (not empty). */
    ByteBuffer imu(ImuPacket imu) {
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
        return finished();
    }

    /** The body of a TRIG packet of every trigger of {@code tr} (not empty). */
    ByteBuffer triggers(TriggerPacket tr) {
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
        return finished();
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

    /** The body of a FRME packet of one frame. */
    ByteBuffer frame(Frame f) {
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
        return finished();
    }

    /** The FlatBuffer just finished in {@link #fb}, compressed as the stream says. */
    ByteBuffer finished() {
        ByteBuffer data = fb.dataBuffer();
        return compress(data.array(), data.arrayOffset() + data.position(), data.capacity() - data.position());
    }

    /** {@code a[off, off+len)} as one frame of the stream's codec (a view of {@code a} itself when NONE). */
    ByteBuffer compress(byte[] a, int off, int len) {
        if (compression == Compression.NONE) return ByteBuffer.wrap(a, off, len);
        int n = codec.compress(a, off, len);
        return ByteBuffer.wrap(codec.output().array(), 0, n);
    }

    @Override
    public void close() { codec.close(); }
}
