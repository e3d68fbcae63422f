package io.aerkit.render;

import io.aerkit.pipeline.OverlayCanvas;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;

/**
 * An {@link OverlayCanvas} on a BufferedImage scaled by a whole factor from sensor pixels, so
 * results draw on PNG renders (batch replay, docs) the way they draw in the viewer.
 */
public final class ImageCanvas implements OverlayCanvas {
    private final Graphics2D g;
    private final double scale;

    public ImageCanvas(BufferedImage image, double scale) {
        this.g = image.createGraphics();
        this.scale = scale;
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setStroke(new BasicStroke((float) Math.max(1.5, scale * 0.6)));
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, (int) Math.max(10, 4 * scale)));
    }

    @Override
    public void line(double x1, double y1, double x2, double y2, int rgb) {
        g.setColor(new Color(rgb));
        g.draw(new Line2D.Double(x1 * scale, y1 * scale, x2 * scale, y2 * scale));
    }

    @Override
    public void circle(double cx, double cy, double r, int rgb) {
        g.setColor(new Color(rgb));
        g.draw(new Ellipse2D.Double((cx - r) * scale, (cy - r) * scale, 2 * r * scale, 2 * r * scale));
    }

    @Override
    public void text(double x, double y, String text, int rgb) {
        g.setColor(new Color(rgb));
        g.drawString(text, (float) (x * scale), (float) (y * scale));
    }

    @Override
    public void pixel(int x, int y, int rgb) {
        g.setColor(new Color(rgb));
        g.fillRect((int) Math.floor(x * scale), (int) Math.floor(y * scale), (int) Math.ceil(scale), (int) Math.ceil(scale));
    }

    public void dispose() { g.dispose(); }
}
