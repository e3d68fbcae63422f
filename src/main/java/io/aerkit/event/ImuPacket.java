package io.aerkit.event;

import java.util.Arrays;

/**
 * IMU samples as a struct of arrays: timestamp (µs), accelerometer (g), gyroscope (°/s),
 * temperature (°C) and magnetometer (µT; NaN when the sensor has none). Axes as the camera
 * reports them (DAVIS: x right, y down, z forward after the readers' sign conventions).
 * Growable and reusable like {@link EventPacket}.
 */
public final class ImuPacket {
    private long[] t = new long[16];
    private float[][] v = new float[10][16];
    private int size;

    /** Column indices into {@link #values(int)}. */
    public static final int AX = 0, AY = 1, AZ = 2, GX = 3, GY = 4, GZ = 5, TEMP = 6, MX = 7, MY = 8, MZ = 9;

    public int size() { return size; }
    public boolean isEmpty() { return size == 0; }
    public void clear() { size = 0; }

    public void add(long tUs, float ax, float ay, float az, float gx, float gy, float gz, float tempC) {
        add(tUs, ax, ay, az, gx, gy, gz, tempC, Float.NaN, Float.NaN, Float.NaN);
    }

    public void add(long tUs, float ax, float ay, float az, float gx, float gy, float gz, float tempC,
                    float mx, float my, float mz) {
        if (size == t.length) {
            int cap = size * 2;
            t = Arrays.copyOf(t, cap);
            for (int c = 0; c < v.length; c++) v[c] = Arrays.copyOf(v[c], cap);
        }
        t[size] = tUs;
        v[AX][size] = ax; v[AY][size] = ay; v[AZ][size] = az;
        v[GX][size] = gx; v[GY][size] = gy; v[GZ][size] = gz;
        v[TEMP][size] = tempC;
        v[MX][size] = mx; v[MY][size] = my; v[MZ][size] = mz;
        size++;
    }

    public void addFrom(ImuPacket o, int i) {
        add(o.t[i], o.v[AX][i], o.v[AY][i], o.v[AZ][i], o.v[GX][i], o.v[GY][i], o.v[GZ][i], o.v[TEMP][i],
                o.v[MX][i], o.v[MY][i], o.v[MZ][i]);
    }

    public void addAll(ImuPacket o) { for (int i = 0; i < o.size; i++) addFrom(o, i); }

    public long t(int i) { check(i); return t[i]; }
    public float get(int column, int i) { check(i); return v[column][i]; }
    public float ax(int i) { return get(AX, i); }
    public float ay(int i) { return get(AY, i); }
    public float az(int i) { return get(AZ, i); }
    public float gx(int i) { return get(GX, i); }
    public float gy(int i) { return get(GY, i); }
    public float gz(int i) { return get(GZ, i); }
    public float temperature(int i) { return get(TEMP, i); }
    public float mx(int i) { return get(MX, i); }
    public float my(int i) { return get(MY, i); }
    public float mz(int i) { return get(MZ, i); }
    /** Raw column array (valid up to size()). */
    public float[] values(int column) { return v[column]; }
    public long[] timestamps() { return t; }

    private void check(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException("IMU sample " + i + " of " + size);
    }

    public boolean contentEquals(ImuPacket o) {
        if (o.size != size) return false;
        for (int i = 0; i < size; i++) {
            if (t[i] != o.t[i]) return false;
            for (int c = 0; c < v.length; c++) {
                if (Float.floatToIntBits(v[c][i]) != Float.floatToIntBits(o.v[c][i])) return false;
            }
        }
        return true;
    }
}
