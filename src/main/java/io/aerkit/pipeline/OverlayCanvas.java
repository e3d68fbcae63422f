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

    /**
     * A stable, well-separated colour for an id: hues walk by the golden ratio, saturation 0.85,
     * full value (HSV to RGB here rather than java.awt.Color, so results need no AWT).
     */
    static int colorForId(long id) {
        double h = (id * 0.618033988749895) % 1.0;
        if (h < 0) h += 1;
        double s = 0.85;
        double hh = h * 6;
        int sector = (int) hh % 6;
        double f = hh - Math.floor(hh);
        int v = 255;
        int p = (int) Math.round(255 * (1 - s));
        int q = (int) Math.round(255 * (1 - s * f));
        int t = (int) Math.round(255 * (1 - s * (1 - f)));
        int r;
        int g;
        int b;
        switch (sector) {
            case 0 -> { r = v; g = t; b = p; }
            case 1 -> { r = q; g = v; b = p; }
            case 2 -> { r = p; g = v; b = t; }
            case 3 -> { r = p; g = q; b = v; }
            case 4 -> { r = t; g = p; b = v; }
            default -> { r = v; g = p; b = q; }
        }
        return (r << 16) | (g << 8) | b;
    }
}
