package io.aerkit.viewer;

import io.aerkit.pipeline.OverlayCanvas;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;

/**
 * {@link OverlayCanvas} on a Swing {@link Graphics2D}: sensor pixel coordinates are mapped to the
 * screen by a scale and an offset (the view keeps the sensor's aspect ratio). Lines and circles
 * keep a constant screen width whatever the zoom, so overlays stay readable.
 */
final class Graphics2DCanvas implements OverlayCanvas {
    private final Graphics2D g;
    private final double scale;
    private final double offsetX;
    private final double offsetY;
    private float alpha = 1f;
    private final Line2D.Double lineShape = new Line2D.Double();
    private final Ellipse2D.Double circleShape = new Ellipse2D.Double();

    Graphics2DCanvas(Graphics2D g, double scale, double offsetX, double offsetY) {
        this.g = g;
        this.scale = scale;
        this.offsetX = offsetX;
        this.offsetY = offsetY;
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setFont(g.getFont().deriveFont(Font.BOLD, 12f));
    }

    void setAlpha(float a) { alpha = Math.max(0f, Math.min(1f, a)); }

    private void color(int rgb) {
        int a = Math.round(alpha * 255);
        g.setColor(new Color((a << 24) | (rgb & 0xFFFFFF), true));
    }

    private double sx(double x) { return offsetX + x * scale; }
    private double sy(double y) { return offsetY + y * scale; }

    @Override
    public void line(double x1, double y1, double x2, double y2, int rgb) {
        color(rgb);
        lineShape.setLine(sx(x1), sy(y1), sx(x2), sy(y2));
        g.draw(lineShape);
    }

    @Override
    public void circle(double cx, double cy, double radius, int rgb) {
        color(rgb);
        double r = Math.max(3, radius * scale);
        circleShape.setFrame(sx(cx) - r, sy(cy) - r, 2 * r, 2 * r);
        g.draw(circleShape);
    }

    @Override
    public void text(double x, double y, String text, int rgb) {
        color(rgb);
        g.drawString(text, (float) sx(x), (float) sy(y));
    }

    @Override
    public void pixel(int x, int y, int rgb) {
        color(rgb);
        int s = Math.max(1, (int) Math.ceil(scale));
        g.fillRect((int) Math.floor(sx(x)), (int) Math.floor(sy(y)), s, s);
    }
}
