package io.aerkit.viewer;

import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.util.Arrays;

/**
 * What the viewer paints under the overlays, kept at sensor resolution: the time and polarity of
 * the last event at each pixel (two stores per event, so accumulation keeps up with any input
 * rate) and the latest APS frame as gray levels. {@link #render} turns that state into an image
 * for one display time, either as a time slice or as a decaying time surface. Used by the
 * playback thread only.
 */
final class EventImage {
    /** How events are shown. */
    enum Mode { SLICE, TIME_SURFACE }

    static final int BACKGROUND = 0x202020;
    static final int ON_COLOR = 0x50E050;
    static final int OFF_COLOR = 0xE05050;
    private static final long NEVER = Long.MIN_VALUE / 4;

    private final int width;
    private final int height;
    private final long[] lastUs;
    private final byte[] lastOn;
    /** Latest frame as 0..255 gray per sensor pixel, or null before the first frame. */
    private int[] frameGray;
    private long frameTimeUs = NEVER;
    private long outside;

    EventImage(SensorGeometry g) {
        width = g.width();
        height = g.height();
        lastUs = new long[g.pixels()];
        lastOn = new byte[g.pixels()];
        clear();
    }

    int width() { return width; }
    int height() { return height; }
    long frameTimeUs() { return frameTimeUs; }
    /** Events whose address lies outside the sensor (not drawn). */
    long outside() { return outside; }

    void clear() {
        Arrays.fill(lastUs, NEVER);
        frameGray = null;
        frameTimeUs = NEVER;
    }

    void accumulate(EventPacket p) {
        long[] t = p.timestamps();
        short[] xs = p.xs();
        short[] ys = p.ys();
        byte[] ps = p.polarities();
        long[] last = lastUs;
        byte[] on = lastOn;
        int w = width;
        int h = height;
        for (int i = p.offset(), end = i + p.size(); i < end; i++) {
            int x = xs[i];
            int y = ys[i];
            if (x < 0 || y < 0 || x >= w || y >= h) { outside++; continue; }
            int k = y * w + x;
            last[k] = t[i];
            on[k] = ps[i];
        }
    }

    /** Keeps the frame as gray levels; region-of-interest frames are placed at their position. */
    void acceptFrame(Frame f) {
        int[] g = frameGray != null ? frameGray : new int[width * height];
        if (frameGray == null) Arrays.fill(g, 0);
        int fw = f.width();
        int fh = f.height();
        for (int y = 0; y < fh; y++) {
            int sy = y + f.positionY();
            if (sy < 0 || sy >= height) continue;
            for (int x = 0; x < fw; x++) {
                int sx = x + f.positionX();
                if (sx < 0 || sx >= width) continue;
                g[sy * width + sx] = (int) Math.round(f.gray(x, y) * 255);
            }
        }
        frameGray = g;
        frameTimeUs = f.timestampUs();
    }

    /**
     * A new image for display time {@code nowUs}: SLICE shows the last polarity of pixels that fired
     * in (nowUs − windowUs, nowUs]; TIME_SURFACE fades each pixel's colour as exp(−age / windowUs).
     */
    BufferedImage render(long nowUs, long windowUs, Mode mode, boolean showFrame) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        int[] px = ((DataBufferInt) img.getRaster().getDataBuffer()).getData();
        int[] frame = showFrame ? frameGray : null;
        long window = Math.max(1, windowUs);
        // beyond 6 time constants exp(-age/tau) < 0.25 %: the pixel shows background
        long cutoff = mode == Mode.SLICE ? window : 6 * window;
        double invTau = 1.0 / window;
        for (int k = 0; k < px.length; k++) {
            int bg = frame != null ? frame[k] * 0x010101 : BACKGROUND;
            long age = nowUs - lastUs[k];
            if (age < 0 || age >= cutoff) {
                px[k] = bg;
                continue;
            }
            int c = lastOn[k] != 0 ? ON_COLOR : OFF_COLOR;
            if (mode == Mode.SLICE) {
                px[k] = c;
            } else {
                px[k] = blend(bg, c, Math.exp(-age * invTau));
            }
        }
        return img;
    }

    private static int blend(int bg, int fg, double a) {
        int r = (int) (((bg >> 16) & 0xFF) * (1 - a) + ((fg >> 16) & 0xFF) * a);
        int g = (int) (((bg >> 8) & 0xFF) * (1 - a) + ((fg >> 8) & 0xFF) * a);
        int b = (int) ((bg & 0xFF) * (1 - a) + (fg & 0xFF) * a);
        return (r << 16) | (g << 8) | b;
    }
}
