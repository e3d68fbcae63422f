package io.aerkit.viewer;

import io.aerkit.event.SensorGeometry;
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
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

/**
 * Starts the viewer in a real window (needs a display: run under Xvfb with
 * {@code xvfb-run -a mvn -B test -Daerkit.headless=false}), plays a rotating bar to 0.5 s with a
 * line-publishing filter in the chain, saves a screenshot through the screenshot mode and checks
 * its pixels: ON and OFF event colours, and the overlay colour along the bar.
 */
class ViewerWindowTest {
    @Test
    void screenshotShowsEventsAndOverlays(@TempDir Path dir) throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(),
                "skipped: no display (java.awt.headless=true); run under xvfb-run with -Daerkit.headless=false");
        FilterRegistry registry = new FilterRegistry();
        registry.register(new FilterRegistry.Entry("lineprobe", "test", LineProbeFilter.class, LineProbeFilter::new));
        registry.register(new FilterRegistry.Entry("refractory", "refractory", io.aerkit.filters.RefractoryFilter.class,
                io.aerkit.filters.RefractoryFilter::new));
        SensorGeometry g = SensorGeometry.DAVIS346;
        Path fake = dir.resolve("bar.synthetic");
        Files.writeString(fake, "synthetic rotating bar");
        Path png = dir.resolve("shot.png");
        Path settings = dir.resolve("viewer.properties");
        Viewer.Options o = new Viewer.Options(fake, "refractory,lineprobe", null, List.of("refractory.periodUs=100"), png, 0.5,
                new Dimension(1000, 600), 1.0, false, settings);
        StringWriter out = new StringWriter();
        int code = Viewer.run(o, new PrintWriter(out, true), registry,
                (p, ro) -> new SyntheticBarReader(p, ro, g, 2e6, 0.5, 2_000_000));
        assertEquals(0, code, out.toString());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(1000, img.getWidth());
        int on = count(img, EventImage.ON_COLOR, 0);
        int off = count(img, EventImage.OFF_COLOR, 0);
        int overlay = count(img, LineProbeFilter.COLOR, 40);
        Files.copy(png, Path.of(System.getProperty("java.io.tmpdir"), "aerkit-viewer-test.png"),
                java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        assertTrue(on > 200, "ON event pixels in the screenshot: " + on);
        assertTrue(off > 200, "OFF event pixels in the screenshot: " + off);
        assertTrue(overlay > 100, "overlay pixels in the screenshot: " + overlay);
        assertTrue(out.toString().contains("t = 0.5"), out.toString());
        assertTrue(!Files.exists(settings), "screenshot mode must not write the user's settings");
    }

    /** Pixels within {@code tol} (per channel) of {@code rgb}. */
    static int count(BufferedImage img, int rgb, int tol) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = img.getRGB(x, y);
                if (Math.abs(((c >> 16) & 255) - ((rgb >> 16) & 255)) <= tol
                        && Math.abs(((c >> 8) & 255) - ((rgb >> 8) & 255)) <= tol
                        && Math.abs((c & 255) - (rgb & 255)) <= tol) n++;
            }
        }
        return n;
    }
}
