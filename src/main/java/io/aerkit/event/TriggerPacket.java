package io.aerkit.event;

import java.util.Arrays;

/**
 * Trigger (special) events: timestamp (µs) and type. Types follow AEDAT 4.0's numbering (see
 * {@link #typeName(int)}); readers of other formats map theirs onto it.
 */
public final class TriggerPacket {
    public static final int TIMESTAMP_RESET = 0;
    public static final int EXTERNAL_SIGNAL_RISING_EDGE = 1;
    public static final int EXTERNAL_SIGNAL_FALLING_EDGE = 2;
    public static final int EXTERNAL_SIGNAL_PULSE = 3;
    public static final int EXTERNAL_GENERATOR_RISING_EDGE = 4;
    public static final int EXTERNAL_GENERATOR_FALLING_EDGE = 5;
    public static final int APS_FRAME_START = 6;
    public static final int APS_FRAME_END = 7;
    public static final int APS_EXPOSURE_START = 8;
    public static final int APS_EXPOSURE_END = 9;

    private static final String[] NAMES = {"TIMESTAMP_RESET", "EXTERNAL_SIGNAL_RISING_EDGE",
            "EXTERNAL_SIGNAL_FALLING_EDGE", "EXTERNAL_SIGNAL_PULSE", "EXTERNAL_GENERATOR_RISING_EDGE",
            "EXTERNAL_GENERATOR_FALLING_EDGE", "APS_FRAME_START", "APS_FRAME_END", "APS_EXPOSURE_START",
            "APS_EXPOSURE_END"};

    private long[] t = new long[16];
    private byte[] type = new byte[16];
    private int size;

    public static String typeName(int type) {
        return type >= 0 && type < NAMES.length ? NAMES[type] : "TYPE_" + type;
    }

    public int size() { return size; }
    public boolean isEmpty() { return size == 0; }
    public void clear() { size = 0; }

    public void add(long tUs, int triggerType) {
        if (size == t.length) {
            t = Arrays.copyOf(t, size * 2);
            type = Arrays.copyOf(type, size * 2);
        }
        t[size] = tUs;
        type[size] = (byte) triggerType;
        size++;
    }

    public void addAll(TriggerPacket o) { for (int i = 0; i < o.size; i++) add(o.t[i], o.type[i]); }

    public long t(int i) { check(i); return t[i]; }
    public int type(int i) { check(i); return type[i]; }

    private void check(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException("trigger " + i + " of " + size);
    }

    public boolean contentEquals(TriggerPacket o) {
        if (o.size != size) return false;
        for (int i = 0; i < size; i++) if (t[i] != o.t[i] || type[i] != o.type[i]) return false;
        return true;
    }
}
