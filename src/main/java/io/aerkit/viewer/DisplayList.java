package io.aerkit.viewer;

import io.aerkit.pipeline.OverlayCanvas;

import java.util.ArrayList;
import java.util.List;

/**
 * An {@link OverlayCanvas} that records what a result draws, so the playback thread can turn
 * results into immutable drawing data and the event-dispatch thread can replay it later without
 * touching the filter's objects. Also tells point-like results (a few primitives) from big ones.
 */
final class DisplayList implements OverlayCanvas {
    private static final int LINE = 0, CIRCLE = 1, TEXT = 2, PIXEL = 3;

    private int[] ops = new int[8];
    private int[] colors = new int[8];
    private double[] coords = new double[32];
    private final List<String> texts = new ArrayList<>();
    private int n;

    private void push(int op, int rgb, double a, double b, double c, double d) {
        if (n == ops.length) {
            ops = java.util.Arrays.copyOf(ops, n * 2);
            colors = java.util.Arrays.copyOf(colors, n * 2);
            coords = java.util.Arrays.copyOf(coords, n * 8);
        }
        ops[n] = op;
        colors[n] = rgb & 0xFFFFFF;
        coords[4 * n] = a;
        coords[4 * n + 1] = b;
        coords[4 * n + 2] = c;
        coords[4 * n + 3] = d;
        n++;
    }

    @Override public void line(double x1, double y1, double x2, double y2, int rgb) { push(LINE, rgb, x1, y1, x2, y2); }
    @Override public void circle(double cx, double cy, double radius, int rgb) { push(CIRCLE, rgb, cx, cy, radius, 0); }
    @Override public void pixel(int x, int y, int rgb) { push(PIXEL, rgb, x, y, 0, 0); }

    @Override
    public void text(double x, double y, String text, int rgb) {
        push(TEXT, rgb, x, y, texts.size(), 0);
        texts.add(text == null ? "" : text);
    }

    /** Number of primitives recorded. */
    int size() { return n; }

    /**
     * True when the drawing is small (a feature point, a track head, a marker): such results are
     * shown with a trail of their predecessors. Pixel labels, segment sets and long lines are not.
     */
    boolean isPointLike(int sensorWidth, int sensorHeight) {
        if (n == 0 || n > 4) return false;
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int i = 0; i < n; i++) {
            double a = coords[4 * i], b = coords[4 * i + 1], c = coords[4 * i + 2], d = coords[4 * i + 3];
            switch (ops[i]) {
                case PIXEL -> { return false; }
                case LINE -> {
                    minX = Math.min(minX, Math.min(a, c)); maxX = Math.max(maxX, Math.max(a, c));
                    minY = Math.min(minY, Math.min(b, d)); maxY = Math.max(maxY, Math.max(b, d));
                }
                case CIRCLE -> {
                    minX = Math.min(minX, a - c); maxX = Math.max(maxX, a + c);
                    minY = Math.min(minY, b - c); maxY = Math.max(maxY, b + c);
                }
                default -> { }   // a label goes with whatever it names
            }
        }
        if (minX > maxX) return true;
        // small against the sensor: a feature, a track head, a marker; long lines are not points
        double limit = Math.max(12, 0.08 * Math.max(sensorWidth, sensorHeight));
        return maxX - minX <= limit && maxY - minY <= limit;
    }

    /**
     * Draws the recording on {@code c}; {@code alpha} in (0, 1] fades colours towards the
     * transparent (for trails) when the canvas supports it.
     */
    void replay(Graphics2DCanvas c, float alpha) {
        c.setAlpha(alpha);
        for (int i = 0; i < n; i++) {
            double a = coords[4 * i], b = coords[4 * i + 1], cc = coords[4 * i + 2], d = coords[4 * i + 3];
            switch (ops[i]) {
                case LINE -> c.line(a, b, cc, d, colors[i]);
                case CIRCLE -> c.circle(a, b, cc, colors[i]);
                case TEXT -> c.text(a, b, texts.get((int) cc), colors[i]);
                default -> c.pixel((int) a, (int) b, colors[i]);
            }
        }
        c.setAlpha(1f);
    }
}
