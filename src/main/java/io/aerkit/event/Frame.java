package io.aerkit.event;

import java.util.Objects;

/**
 * An APS (intensity) frame. {@code timestampUs} is the exposure midpoint. Pixels are row-major from
 * the top-left, {@code channels} interleaved (1 gray, 3 BGR, 4 BGRA), in 8 bits ({@link #data8()})
 * or 16 bits ({@link #data16()}, unsigned in a short); exactly one of the two is non-null.
 * {@code positionX/Y} place a region of interest on the sensor. Immutable by convention: the
 * arrays are not copied, do not modify them after construction.
 */
public final class Frame {
    private final long timestampUs;
    private final long exposureStartUs;
    private final long exposureEndUs;
    private final int width;
    private final int height;
    private final int channels;
    private final int positionX;
    private final int positionY;
    private final byte[] data8;
    private final short[] data16;

    private Frame(long t, long es, long ee, int w, int h, int ch, int px, int py, byte[] d8, short[] d16) {
        if (w < 0 || h < 0) throw new IllegalArgumentException("frame size " + w + "x" + h);
        if (ch != 1 && ch != 3 && ch != 4) throw new IllegalArgumentException("channels must be 1, 3 or 4, got " + ch);
        int n = w * h * ch;
        int len = d8 != null ? d8.length : d16.length;
        if (len != n) throw new IllegalArgumentException("frame " + w + "x" + h + "x" + ch + " needs " + n + " pixels, got " + len);
        timestampUs = t; exposureStartUs = es; exposureEndUs = ee;
        width = w; height = h; channels = ch; positionX = px; positionY = py;
        data8 = d8; data16 = d16;
    }

    /** An 8-bit frame; the timestamp is the midpoint of the exposure. */
    public static Frame of8Bit(long expStartUs, long expEndUs, int w, int h, int channels, int posX, int posY, byte[] pixels) {
        return new Frame(expStartUs + (expEndUs - expStartUs) / 2, expStartUs, expEndUs, w, h, channels, posX, posY,
                Objects.requireNonNull(pixels), null);
    }

    /** An 8-bit frame with an explicit timestamp (as stored by AEDAT4, which keeps it apart). */
    public static Frame of8Bit(long timestampUs, long expStartUs, long expEndUs, int w, int h, int channels, int posX, int posY, byte[] pixels) {
        return new Frame(timestampUs, expStartUs, expEndUs, w, h, channels, posX, posY, Objects.requireNonNull(pixels), null);
    }

    /** A 16-bit frame (values unsigned 0..65535 stored in shorts); timestamp = exposure midpoint. */
    public static Frame of16Bit(long expStartUs, long expEndUs, int w, int h, int channels, int posX, int posY, short[] pixels) {
        return new Frame(expStartUs + (expEndUs - expStartUs) / 2, expStartUs, expEndUs, w, h, channels, posX, posY,
                null, Objects.requireNonNull(pixels));
    }

    /** A 16-bit frame with an explicit timestamp (as stored by AEDAT4, which keeps it apart). */
    public static Frame of16Bit(long timestampUs, long expStartUs, long expEndUs, int w, int h, int channels, int posX, int posY, short[] pixels) {
        return new Frame(timestampUs, expStartUs, expEndUs, w, h, channels, posX, posY, null, Objects.requireNonNull(pixels));
    }

    public long timestampUs() { return timestampUs; }
    public long exposureStartUs() { return exposureStartUs; }
    public long exposureEndUs() { return exposureEndUs; }
    public int width() { return width; }
    public int height() { return height; }
    public int channels() { return channels; }
    public int positionX() { return positionX; }
    public int positionY() { return positionY; }
    /** 8 or 16. */
    public int bitsPerSample() { return data8 != null ? 8 : 16; }
    public byte[] data8() { return data8; }
    public short[] data16() { return data16; }

    /** Sample at (x, y, channel) as an unsigned integer (0..255 or 0..65535). */
    public int sample(int x, int y, int c) {
        int i = (y * width + x) * channels + c;
        return data8 != null ? data8[i] & 0xFF : data16[i] & 0xFFFF;
    }

    /** Gray value in [0, 1] at (x, y); colour frames are averaged over their first three channels. */
    public double gray(int x, int y) {
        double max = data8 != null ? 255.0 : 65535.0;
        if (channels == 1) return sample(x, y, 0) / max;
        return (sample(x, y, 0) + sample(x, y, 1) + sample(x, y, 2)) / (3 * max);
    }

    @Override
    public String toString() {
        return "Frame[t=" + timestampUs + ", " + width + "x" + height + "x" + channels + ", " + bitsPerSample() + " bit]";
    }
}
