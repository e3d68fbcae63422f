package io.aerkit.io.aedat2;

import io.aerkit.event.DropCounts;
import io.aerkit.event.ImuPacket;

/**
 * Assembles the 7 DAVIS IMU words (code in bits 28–30: 0 ax, 1 ay, 2 az, 3 temperature, 4 gx, 5 gy,
 * 6 gz; int16 value in bits 12–27) into one sample with jAER's scales and signs: accelerometer
 * 1/8192 g per LSB with ax negated, gyroscope 1/65.5 °/s per LSB with gx and gz negated,
 * temperature 1/340 °C per LSB + 35 °C. The sample takes the first word's timestamp. A sample
 * whose words arrive out of sequence is counted as {@code imu_incomplete}.
 */
final class ImuAssembler {
    static final float ACCEL_LSB_PER_G = 8192f;
    static final float GYRO_LSB_PER_DPS = 65.5f;
    static final float TEMP_LSB_PER_C = 340f;
    static final float TEMP_OFFSET_C = 35f;

    private final short[] raw = new short[7];
    private int next;
    private long t;

    void clear() { next = 0; }

    void finish(DropCounts drops, boolean count) {
        if (next > 0 && count) drops.increment("imu_incomplete");
        next = 0;
    }

    /** One IMU word; returns true when it completed a sample, appended to {@code out}. */
    boolean word(int addr, long tUs, ImuPacket out, long lastT, DropCounts drops, boolean count) {
        int code = (addr >>> 28) & 7;
        short v = (short) (addr >>> 12);
        if (code > 6) {
            if (count) drops.increment("imu_incomplete");
            next = 0;
            return false;
        }
        if (code != next) {
            if (count) drops.increment("imu_incomplete");
            next = 0;
            if (code != 0) return false;
        }
        if (code == 0) t = tUs;
        raw[code] = v;
        next = code + 1;
        if (next < 7) return false;
        next = 0;
        if (t < lastT) {
            if (count) drops.increment("out_of_order_imu");
            return false;
        }
        out.add(t, -raw[0] / ACCEL_LSB_PER_G, raw[1] / ACCEL_LSB_PER_G, raw[2] / ACCEL_LSB_PER_G,
                -raw[4] / GYRO_LSB_PER_DPS, raw[5] / GYRO_LSB_PER_DPS, -raw[6] / GYRO_LSB_PER_DPS,
                raw[3] / TEMP_LSB_PER_C + TEMP_OFFSET_C);
        return true;
    }
}
