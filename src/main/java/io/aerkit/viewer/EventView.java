package io.aerkit.viewer;

import javax.swing.JComponent;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;

/**
 * Paints the latest snapshot: the sensor image scaled to fit (keeping the aspect ratio, pixels kept
 * sharp) and the results' drawings on top through a {@link Graphics2DCanvas}. Runs on the EDT and
 * only reads immutable snapshots.
 */
final class EventView extends JComponent {
    private Snapshot snapshot = Snapshot.empty();

    EventView() {
        setPreferredSize(new Dimension(692, 520));
        setOpaque(true);
    }

    void show(Snapshot s) {
        snapshot = s;
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.setColor(new Color(0x151515));
            g.fillRect(0, 0, getWidth(), getHeight());
            BufferedImage img = snapshot.image();
            if (img == null) {
                g.setColor(Color.LIGHT_GRAY);
                String hint = snapshot.message() != null ? snapshot.message() : "Open a recording (File > Open, or drop a file here)";
                g.drawString(hint, 20, getHeight() / 2);
                return;
            }
            double scale = Math.min(getWidth() / (double) img.getWidth(), getHeight() / (double) img.getHeight());
            int w = (int) Math.round(img.getWidth() * scale);
            int h = (int) Math.round(img.getHeight() * scale);
            int ox = (getWidth() - w) / 2;
            int oy = (getHeight() - h) / 2;
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
            g.drawImage(img, ox, oy, w, h, null);
            Graphics2D og = (Graphics2D) g.create();
            og.clipRect(ox, oy, w, h);
            Graphics2DCanvas canvas = new Graphics2DCanvas(og, scale, ox, oy);
            for (ResultStore.Overlay o : snapshot.overlays()) o.drawing().replay(canvas, o.alpha());
            og.dispose();
            if (snapshot.message() != null) {
                g.setColor(new Color(0xFF8080));
                g.drawString(snapshot.message(), 10, getHeight() - 10);
            }
        } finally {
            g.dispose();
        }
    }
}
