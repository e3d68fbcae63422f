package io.aerkit.pipeline;

/**
 * A minimal drawing surface in sensor pixel coordinates (origin top-left, x right, y down; the
 * centre of pixel (i, j) is (i + 0.5, j + 0.5)). Results draw themselves on it, so the viewer and
 * the PNG renderer show any filter's output without knowing the filter. Colours are 0xRRGGBB.
 */
public interface OverlayCanvas {
    void line(double x1, double y1, double x2, double y2, int rgb);

    void circle(double cx, double cy, double radius, int rgb);

    void text(double x, double y, String text, int rgb);

    /** Fills one sensor pixel (for per-event labels). */
    void pixel(int x, int y, int rgb);

    /** A closed polygon through the given points (xs.length == ys.length). */
    default void polygon(double[] xs, double[] ys, int rgb) {
        for (int i = 0; i < xs.length; i++) {
            int j = (i + 1) % xs.length;
            line(xs[i], ys[i], xs[j], ys[j], rgb);
        }
    }

    /** A stable, well-separated colour for an id (golden-angle hue walk). */
    static int colorForId(long id) {
        double h = (id * 0.618033988749895) % 1.0;
        if (h < 0) h += 1;
        return java.awt.Color.HSBtoRGB((float) h, 0.85f, 1.0f) & 0xFFFFFF;
    }
}
