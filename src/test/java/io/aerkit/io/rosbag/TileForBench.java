package io.aerkit.io.rosbag;

import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.jhdf.HdfFile;
import io.jhdf.WritableHdfFile;
import io.jhdf.api.DatasetCreationOptions;
import io.jhdf.api.WritableGroup;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Benchmark inputs (test scope, not part of aerkit): the 117,667 events of real/aestream_davis.aedat4
 * tiled N times (each copy shifted by 130,001 µs), written as a ROS 1 bag with uncompressed chunks
 * of about 768 KiB holding dvs_msgs/EventArray messages of 10 ms (as rpg_dvs_ros records them; no
 * index, which the reader does not use), and as an HDF5 file in the DSEC layout with gzip level 4
 * and 65,536-element chunks (written by jhdf). Usage: {@code TileForBench OUT_DIR [N=85]}.
 */
public final class TileForBench {
    private TileForBench() { }

    public static void main(String[] args) throws IOException {
        Path dir = Path.of(args[0]);
        int n = args.length > 1 ? Integer.parseInt(args[1]) : 85;
        Files.createDirectories(dir);
        EventPacket src;
        try (RecordingReader r = Formats.open(TestData.ROOT.resolve("real/aestream_davis.aedat4"))) {
            src = TestData.readAll(r);
        }
        EventPacket all = new EventPacket(src.size() * n);
        long span = 130_001;
        for (int k = 0; k < n; k++) {
            for (int i = 0; i < src.size(); i++) all.add(src.t(i) + k * span, src.x(i), src.y(i), src.on(i));
        }
        writeBag(dir.resolve("tiled_" + n + ".bag"), all);
        writeDsec(dir.resolve("tiled_" + n + "_gzip.h5"), all);
        System.out.println(all.size() + " events written to " + dir);
    }

    private static void record(OutputStream out, byte[] header, byte[] data) throws IOException {
        ByteBuffer b = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
        out.write(b.putInt(0, header.length).array(), 0, 4);
        out.write(header);
        out.write(b.putInt(0, data.length).array(), 0, 4);
        out.write(data);
    }

    private static byte[] fields(Object... kv) {
        ByteBuffer b = ByteBuffer.allocate(4096).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < kv.length; i += 2) {
            byte[] name = ((String) kv[i]).getBytes(StandardCharsets.US_ASCII);
            byte[] v = kv[i + 1] instanceof byte[] bb ? bb : ((String) kv[i + 1]).getBytes(StandardCharsets.UTF_8);
            b.putInt(name.length + 1 + v.length).put(name).put((byte) '=').put(v);
        }
        byte[] o = new byte[b.position()];
        b.flip().get(o);
        return o;
    }

    private static byte[] le(int bytes, long v) {
        ByteBuffer b = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN).putLong(v);
        byte[] o = new byte[bytes];
        System.arraycopy(b.array(), 0, o, 0, bytes);
        return o;
    }

    static void writeBag(Path p, EventPacket e) throws IOException {
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(p), 1 << 20)) {
            out.write("#ROSBAG V2.0\n".getBytes(StandardCharsets.US_ASCII));
            byte[] bh = fields("op", new byte[] {3}, "index_pos", le(8, 0), "conn_count", le(4, 1), "chunk_count", le(4, 0));
            byte[] pad = new byte[4096 - 13 - 8 - bh.length];
            java.util.Arrays.fill(pad, (byte) ' ');
            record(out, bh, pad);
            byte[] connData = fields("topic", "/dvs/events", "type", "dvs_msgs/EventArray", "md5sum", "5e8beee5a6c107e504c2e78903c224b8",
                    "message_definition", "std_msgs/Header header\nuint32 height\nuint32 width\nEvent[] events\n");
            byte[] connHeader = fields("op", new byte[] {7}, "conn", le(4, 0), "topic", "/dvs/events");
            java.io.ByteArrayOutputStream chunk = new java.io.ByteArrayOutputStream(1 << 20);
            record(chunk, connHeader, connData);
            int i = 0;
            int seq = 0;
            while (i < e.size()) {
                long start = e.t(i);
                int j = i;
                while (j < e.size() && e.t(j) < start + 10_000) j++;
                ByteBuffer m = ByteBuffer.allocate(4 + 8 + 4 + 4 + 4 + 4 + 13 * (j - i)).order(ByteOrder.LITTLE_ENDIAN);
                m.putInt(seq++).putInt((int) (start / 1_000_000)).putInt((int) (start % 1_000_000 * 1000)).putInt(0);
                m.putInt(260).putInt(346).putInt(j - i);
                for (int k = i; k < j; k++) {
                    long t = e.t(k);
                    m.putShort((short) e.x(k)).putShort((short) e.y(k)).putInt((int) (t / 1_000_000)).putInt((int) (t % 1_000_000 * 1000))
                            .put((byte) (e.on(k) ? 1 : 0));
                }
                long tl = e.t(j - 1);
                byte[] mh = fields("op", new byte[] {2}, "conn", le(4, 0), "time", le(8, (tl / 1_000_000) | (tl % 1_000_000 * 1000) << 32));
                record(chunk, mh, m.array());
                i = j;
                if (chunk.size() >= 768 * 1024 || i == e.size()) {
                    byte[] data = chunk.toByteArray();
                    record(out, fields("op", new byte[] {5}, "compression", "none", "size", le(4, data.length)), data);
                    chunk.reset();
                    if (i < e.size()) record(chunk, connHeader, connData);
                }
            }
        }
    }

    static void writeDsec(Path p, EventPacket e) {
        int n = e.size();
        short[] x = new short[n], y = new short[n];
        int[] t = new int[n];
        byte[] pol = new byte[n];
        long t0 = e.t(0);
        int ms = (int) ((e.t(n - 1) - t0) / 1000) + 1;
        long[] msToIdx = new long[ms];
        int k = 0;
        for (int i = 0; i < n; i++) {
            x[i] = (short) e.x(i);
            y[i] = (short) e.y(i);
            t[i] = (int) (e.t(i) - t0);
            pol[i] = (byte) (e.on(i) ? 1 : 0);
            while (k < ms && (long) k * 1000 <= t[i]) msToIdx[k++] = i;
        }
        while (k < ms) msToIdx[k++] = n;
        DatasetCreationOptions gz = DatasetCreationOptions.builder().unsigned().chunkDimensions(65536).deflate(4).build();
        try (WritableHdfFile f = HdfFile.write(p)) {
            WritableGroup ev = f.putGroup("events");
            ev.putDataset("x", x, gz);
            ev.putDataset("y", y, gz);
            ev.putDataset("t", t, gz);
            ev.putDataset("p", pol, gz);
            f.putDataset("ms_to_idx", msToIdx, DatasetCreationOptions.builder().unsigned().chunkDimensions(4096).deflate(4).build());
            f.putDataset("t_offset", t0);
        }
    }
}
