package io.aerkit.render;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Result;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collection;

/**
 * Renders a time slice of events (ON white-ish green, OFF red on dark gray, latest polarity per
 * pixel) with results drawn over it, to a PNG. Events are added as they stream by; only the per
 * pixel latest time and polarity are kept, so memory is one sensor map.
 */
public final class SliceRenderer {
    public static final int BACKGROUND = 0x202020;
    public static final int ON_COLOR = 0x7CFC7C;
    public static final int OFF_COLOR = 0xFF5050;

    private final SensorGeometry g;
    private final long[] lastUs;
    private final byte[] lastPol;

    public SliceRenderer(SensorGeometry g) {
        this.g = g;
        lastUs = new long[g.pixels()];
        lastPol = new byte[g.pixels()];
        java.util.Arrays.fill(lastUs, Long.MIN_VALUE);
    }

    /** Remembers the events of a packet (coordinates outside the sensor are ignored). */
    public void add(EventPacket p) {
        long[] t = p.timestamps();
        short[] xs = p.xs();
        short[] ys = p.ys();
        byte[] ps = p.polarities();
        int w = g.width();
        int h = g.height();
        for (int i = p.offset(), e = i + p.size(); i < e; i++) {
            int x = xs[i] & 0xFFFF;
            int y = ys[i] & 0xFFFF;
            if (x >= w || y >= h) continue;
            int k = y * w + x;
            lastUs[k] = t[i];
            lastPol[k] = ps[i];
        }
    }

    /** An image of the pixels that fired in [t - windowUs, t], scaled, with the results drawn on top. */
    public BufferedImage render(long tUs, long windowUs, int scale, Collection<? extends Result> results) {
        int w = g.width();
        int h = g.height();
        BufferedImage img = new BufferedImage(w * scale, h * scale, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int k = y * w + x;
                long dt = tUs - lastUs[k];
                int c = dt >= 0 && dt <= windowUs ? (lastPol[k] != 0 ? ON_COLOR : OFF_COLOR) : BACKGROUND;
                for (int sy = 0; sy < scale; sy++) {
                    for (int sx = 0; sx < scale; sx++) img.setRGB(x * scale + sx, y * scale + sy, c);
                }
            }
        }
        ImageCanvas canvas = new ImageCanvas(img, scale);
        for (Result r : results) r.draw(canvas);
        canvas.dispose();
        return img;
    }

    public static void writePng(BufferedImage img, Path file) throws IOException {
        Files.createDirectories(file.toAbsolutePath().getParent());
        if (!ImageIO.write(img, "png", file.toFile())) throw new IOException("no PNG writer for " + file);
    }
}
