package io.aerkit.viewer;

import io.aerkit.pipeline.FilterRegistry;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.imageio.ImageIO;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

/**
 * Starts the viewer in a real window (needs a display: run under Xvfb with
 * {@code xvfb-run -a mvn -B test -Daerkit.headless=false}), plays the generator's rotating bar
 * to 1 s with {@code elised} in the chain, saves a screenshot through the screenshot mode and
 * checks its pixels: ON and OFF event colours, and segment overlay colours (saturated colours
 * that are neither event colour) in the event view.
 */
class ViewerWindowTest {
    @Test
    void screenshotShowsEventsAndSegmentOverlays(@TempDir Path dir) throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(),
                "skipped: no display (java.awt.headless=true); run under xvfb-run -a with -Daerkit.headless=false");
        FilterRegistry registry = FilterRegistry.discover();
        assumeTrue(registry.names().contains("elised"), "skipped: the elised filter is not on the class path");
        Path png = dir.resolve("shot.png");
        Path settings = dir.resolve("viewer.properties");
        Viewer.Options o = new Viewer.Options(Path.of("sim:rotating-bar"), "elised", null, List.of(), png, 1.0,
                new Dimension(1000, 600), 1.0, false, settings, new Viewer.Display(20.0, false, false));
        StringWriter out = new StringWriter();
        int code = Viewer.run(o, new PrintWriter(out, true), registry, new Sources());
        assertEquals(0, code, out.toString());
        assertTrue(out.toString().contains("t = 1.0"), out.toString());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(1000, img.getWidth());
        assertEquals(600, img.getHeight());
        // the event view: left of the chain panel, between the display controls and the transport bar
        int x1 = (int) (img.getWidth() * 0.6), y0 = 70, y1 = img.getHeight() - 70;
        int on = 0, off = 0, overlay = 0;
        for (int y = y0; y < y1; y++) {
            for (int x = 0; x < x1; x++) {
                int c = img.getRGB(x, y) & 0xFFFFFF;
                if (c == EventImage.ON_COLOR) on++;
                else if (c == EventImage.OFF_COLOR) off++;
                else if (saturation(c) > 120) overlay++;
            }
        }
        assertTrue(on > 200, "ON event pixels in the view: " + on);
        assertTrue(off > 200, "OFF event pixels in the view: " + off);
        assertTrue(overlay > 150, "segment overlay pixels in the view: " + overlay);
        assertFalse(Files.exists(settings), "screenshot mode must not write the user's settings");
    }

    private static int saturation(int c) {
        int r = (c >> 16) & 255, g = (c >> 8) & 255, b = c & 255;
        return Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b));
    }

    private static void assumeTrue(boolean b, String message) { org.junit.jupiter.api.Assumptions.assumeTrue(b, message); }
}
