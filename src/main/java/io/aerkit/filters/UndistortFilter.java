package io.aerkit.filters;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * Moves every event to its undistorted (rectified) pixel: the camera's calibration inverted at
 * each raw pixel centre, mapped back through the same camera matrix K and rounded to the nearest
 * pixel. The map is computed once per sensor at initialisation, so the per-event cost is one table
 * look-up. Events whose undistorted pixel falls outside the sensor are dropped and counted as
 * "undistorted_outside" (also raw pixels where the inversion does not converge, far outside any
 * lens's field of view); events outside the sensor as "outside_sensor". Time and polarity are kept;
 * the output stays in time order. Needs a calibration ({@code --calib} or the recording's).
 */
public final class UndistortFilter extends AbstractEventFilter {
    /** Per raw pixel {@code y*w + x}: the undistorted pixel as {@code uy << 16 | ux}, or -1 outside the sensor. */
    private int[] table = new int[0];
    private int width;
    private int height;
    private int tableOutside;

    public UndistortFilter() {
        super("undistort", "Moves events to undistorted (rectified) pixel coordinates through the camera's calibration");
    }

    @Override
    public boolean changesEvents() { return true; }

    /** A scene with events over the whole sensor, so the conformance runs include the corners that map outside. */
    @Override
    public String exampleScene() { return "camera-rotation"; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        CameraCalibration c = requireCalibration();
        width = g.width();
        height = g.height();
        table = new int[g.pixels()];
        double[] u = new double[2];
        int outside = 0;
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                boolean ok = c.undistort(x, y, u);
                long ux = Math.round(u[0]);
                long uy = Math.round(u[1]);
                boolean inside = ok && ux >= 0 && uy >= 0 && ux < width && uy < height;
                table[y * width + x] = inside ? (int) (uy << 16 | ux) : -1;
                if (!inside) outside++;
            }
        }
        tableOutside = outside;
    }

    /** The undistorted pixel of raw pixel (x, y) as {@code y*width + x}, or -1 when it lies outside the sensor. */
    public int target(int x, int y) {
        int v = table[y * width + x];
        return v < 0 ? -1 : (v >>> 16) * width + (v & 0xFFFF);
    }

    /** Raw pixels whose events are dropped because their undistorted pixel is outside the sensor. */
    public int pixelsMappedOutside() { return tableOutside; }

    @Override
    public void reset() { }

    /** No state beyond the table, which the calibration determines: the header and the calibration it was built from. */
    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.doubles(requireCalibration().signature());
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        double[] saved = in.doubleArray();
        if (!java.util.Arrays.equals(saved, requireCalibration().signature())) {
            throw new IllegalStateException("state of undistort: saved with another camera calibration than " + requireCalibration());
        }
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        int n = in.size();
        EventPacket o = output(n + 1);
        long[] ti = in.timestamps();
        short[] xi = in.xs();
        short[] yi = in.ys();
        byte[] pi = in.polarities();
        long[] to = o.timestamps();
        short[] xo = o.xs();
        short[] yo = o.ys();
        byte[] po = o.polarities();
        int[] map = table;
        int w = width;
        int h = height;
        int m = 0;
        int offSensor = 0;
        // one pass writing straight into the output arrays; the drops of the lens (its corners, at random
        // places in the stream) without a branch: every event is written at m, and m advances only for
        // the kept ones. Events off the sensor are rare: a branch that is always predicted.
        int end = in.offset() + n;
        for (int j = in.offset(); j < end; j++) {
            int x = xi[j] & 0xFFFF;
            int y = yi[j] & 0xFFFF;
            if ((x >= w) | (y >= h)) {
                offSensor++;
                continue;
            }
            int v = map[y * w + x];
            to[m] = ti[j];
            xo[m] = (short) v;
            yo[m] = (short) (v >>> 16);
            po[m] = pi[j];
            m += ~v >>> 31;                                // 1 when v >= 0
        }
        int outside = n - offSensor - m;
        o.setSize(m);
        if (offSensor > 0) drops.add("outside_sensor", offSensor);
        if (outside > 0) drops.add("undistorted_outside", outside);
        return o;
    }
}
