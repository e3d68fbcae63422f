package io.aerkit.flink;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * Batches, sensors and calibrations as bytes, for the records that travel between the source and
 * the chain operator (and for the operator's keyed state). Written with aerkit's own
 * {@link StateWriter} (length-checked little-endian arrays): events as their four columns, frames
 * with their pixels, IMU samples with every column, triggers.
 */
final class BatchCodec {
    private BatchCodec() { }

    static byte[] encode(Batch b) {
        EventPacket e = b.events();
        int n = e.size();
        int o = e.offset();
        // the buffer sized for what is written (growing it from a small one would copy it again and again)
        long size = 64 + 29L * n + 4L * (ImuPacket.MZ + 2) * b.imu().size() + 12L * b.triggers().size();
        for (Frame f : b.frames()) size += 64 + (f.data8() != null ? f.data8().length : 2L * f.data16().length);
        StateWriter w = new StateWriter((int) Math.min(size, Integer.MAX_VALUE - 64));
        w.tag("batch/2").i32(n);
        w.longs(e.timestamps(), o, n).shorts(e.xs(), o, n).shorts(e.ys(), o, n).bytes(e.polarities(), o, n);
        w.i32(b.frames().size());
        for (Frame f : b.frames()) {
            w.i64(f.timestampUs()).i64(f.exposureStartUs()).i64(f.exposureEndUs());
            w.i32(f.width()).i32(f.height()).i32(f.channels()).i32(f.positionX()).i32(f.positionY());
            w.bool(f.data8() != null);
            if (f.data8() != null) w.bytes(f.data8());
            else w.shorts(f.data16());
        }
        ImuPacket imu = b.imu();
        w.longs(imu.timestamps(), 0, imu.size());
        for (int c = 0; c <= ImuPacket.MZ; c++) w.floats(imu.values(c), 0, imu.size());
        TriggerPacket tr = b.triggers();
        w.i32(tr.size());
        for (int i = 0; i < tr.size(); i++) w.i64(tr.t(i)).i32(tr.type(i));
        return w.toByteArray();
    }

    /** Decodes into {@code into} (cleared first). */
    static void decode(byte[] data, Batch into, String what) {
        into.clear();
        StateReader r = new StateReader(data, what);
        r.expectTag("batch/2");
        int n = r.i32();
        if (n < 0 || 13L * n > data.length) throw new IllegalStateException(what + ": " + n + " events in " + data.length + " bytes");
        EventPacket e = into.events();
        e.ensureCapacity(n);
        // the columns straight into the packet's arrays (cleared above, so they start at 0); each
        // column's own length is checked against n
        r.longs(e.timestamps(), 0, n);
        r.shorts(e.xs(), 0, n);
        r.shorts(e.ys(), 0, n);
        r.bytes(e.polarities(), 0, n);
        e.setSize(n);
        int frames = r.i32();
        for (int i = 0; i < frames; i++) {
            long ts = r.i64(), es = r.i64(), ee = r.i64();
            int w = r.i32(), h = r.i32(), ch = r.i32(), px = r.i32(), py = r.i32();
            into.frames().add(r.bool() ? Frame.of8Bit(ts, es, ee, w, h, ch, px, py, r.byteArray())
                    : Frame.of16Bit(ts, es, ee, w, h, ch, px, py, r.shortArray()));
        }
        long[] it = r.longArray();
        float[][] v = new float[ImuPacket.MZ + 1][];
        for (int c = 0; c <= ImuPacket.MZ; c++) v[c] = r.floatArray();
        ImuPacket imu = into.imu();
        for (int i = 0; i < it.length; i++) {
            imu.add(it[i], v[ImuPacket.AX][i], v[ImuPacket.AY][i], v[ImuPacket.AZ][i], v[ImuPacket.GX][i], v[ImuPacket.GY][i],
                    v[ImuPacket.GZ][i], v[ImuPacket.TEMP][i], v[ImuPacket.MX][i], v[ImuPacket.MY][i], v[ImuPacket.MZ][i]);
        }
        int triggers = r.i32();
        for (int i = 0; i < triggers; i++) into.triggers().add(r.i64(), r.i32());
        r.end();
    }

    static void writeGeometry(StateWriter w, SensorGeometry g) {
        w.i32(g.width()).i32(g.height()).string(g.camera());
    }

    static SensorGeometry readGeometry(StateReader r) {
        return new SensorGeometry(r.i32(), r.i32(), r.string());
    }

    /** A calibration, or its absence, with every member that {@link CameraCalibration} keeps. */
    static void writeCalibration(StateWriter w, CameraCalibration c) {
        w.bool(c != null);
        if (c == null) return;
        w.f64(c.fx()).f64(c.fy()).f64(c.cx()).f64(c.cy()).string(c.distortion().name()).doubles(c.coefficients());
        w.i32(c.width()).i32(c.height()).string(c.source());
        w.bool(c.imuToCamera().isPresent());
        if (c.imuToCamera().isPresent()) w.doubles(c.imuToCamera().get()).f64(c.timeshiftCamImuUs());
    }

    static CameraCalibration readCalibration(StateReader r) {
        if (!r.bool()) return null;
        double fx = r.f64(), fy = r.f64(), cx = r.f64(), cy = r.f64();
        CameraCalibration.Distortion d = CameraCalibration.Distortion.valueOf(r.string());
        double[] k = r.doubleArray();
        int w = r.i32(), h = r.i32();
        CameraCalibration c = CameraCalibration.of(fx, fy, cx, cy, d, k, w, h, r.string());
        if (r.bool()) c = c.withImu(r.doubleArray(), r.f64());
        return c;
    }
}
