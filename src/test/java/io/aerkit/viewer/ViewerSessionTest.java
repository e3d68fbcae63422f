package io.aerkit.viewer;

import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.swing.JButton;
import javax.swing.JSpinner;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import java.awt.Frame;
import java.awt.GraphicsEnvironment;
import java.awt.event.WindowEvent;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

/**
 * An interactive session in a real window (needs a display, see {@link ViewerWindowTest}): plays
 * in real time, closes, and a second session restores the chain, its parameters and flags, the
 * display settings and the recent file list from the settings file.
 */
class ViewerSessionTest {
    @Test
    void playsInRealTimeAndRestoresTheSession(@TempDir Path dir) throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(),
                "skipped: no display (java.awt.headless=true); run under xvfb-run -a with -Daerkit.headless=false");
        FilterRegistry registry = new FilterRegistry();
        registry.register(new FilterRegistry.Entry("refractory", "", io.aerkit.filters.RefractoryFilter.class, io.aerkit.filters.RefractoryFilter::new));
        registry.register(new FilterRegistry.Entry("lineprobe", "", LineProbeFilter.class, LineProbeFilter::new));
        Opener bars = (p, o) -> new SyntheticBarReader(p, o, io.aerkit.event.SensorGeometry.DVS128, 2e5, 0.5, 20_000_000);
        Path settings = dir.resolve("viewer.properties");
        Path file = dir.resolve("bars.synthetic");
        Files.writeString(file, "synthetic");

        CompletableFuture<Integer> first = start(new Viewer.Options(file, "refractory,lineprobe", null, List.of("refractory.periodUs=4321"),
                null, 0, new java.awt.Dimension(900, 600), 1.0, false, settings, new Viewer.Display(7.0, true, null)), registry, bars);
        ViewerFrame f = awaitFrame();
        Snapshot opened = f.player.runTo(0).get(10, TimeUnit.SECONDS);
        assertEquals("4321", f.player.chain().stages().get(0).filter().parameters().get("periodUs").valueAsString());
        // drive the chain panel as a user would: edit a parameter, move a stage up, untick it
        JTable table = find(f, JTable.class, c -> true);
        SwingUtilities.invokeAndWait(() -> table.setRowSelectionInterval(0, 0));
        SwingUtilities.invokeAndWait(() -> find(f, JSpinner.class, c -> c.getValue() instanceof Long).setValue(2222L));
        assertEquals("2222", f.player.chain().stages().get(0).filter().parameters().get("periodUs").valueAsString(), "applied live");
        SwingUtilities.invokeAndWait(() -> table.setRowSelectionInterval(1, 1));
        SwingUtilities.invokeAndWait(() -> find(f, JButton.class, b -> b.getText().equals("Up")).doClick());
        for (int i = 0; i < 100 && !f.player.chain().stages().get(0).label().equals("lineprobe"); i++) Thread.sleep(50);
        assertEquals("lineprobe", f.player.chain().stages().get(0).label());
        for (int i = 0; i < 100 && !table.getValueAt(0, 1).equals("lineprobe"); i++) Thread.sleep(50);
        SwingUtilities.invokeAndWait(() -> table.setValueAt(Boolean.FALSE, 0, 0));
        assertFalse(f.player.chain().stages().get(0).enabled());
        long t0 = System.nanoTime();
        f.player.play();
        Thread.sleep(1500);
        f.player.pause();
        long wallUs = (System.nanoTime() - t0) / 1000;
        long playedUs = f.player.runTo(0).get(10, TimeUnit.SECONDS).timeUs() - opened.timeUs();
        // paced at 1x: never ahead of the wall clock (one 1 ms batch of slack), and not far behind at 200 k events/s
        assertTrue(playedUs <= wallUs + 2_000 && playedUs > wallUs / 3, "played " + playedUs + " µs in " + wallUs + " µs");
        close(f);
        assertEquals(0, first.get(10, TimeUnit.SECONDS));
        assertTrue(Files.exists(settings), "the session wrote its settings");

        CompletableFuture<Integer> second = start(new Viewer.Options(null, null, null, List.of(), null, 0, null, 1.0, false, settings,
                Viewer.Display.SAVED), registry, bars);
        ViewerFrame g = awaitFrame();
        FilterChain restored = awaitChain(g, 2);
        assertEquals(List.of("lineprobe", "refractory"), restored.stages().stream().map(FilterChain.Stage::label).toList());
        assertEquals("2222", restored.stages().get(1).filter().parameters().get("periodUs").valueAsString());
        assertFalse(restored.stages().get(0).enabled());
        assertTrue(restored.stages().get(1).enabled());
        assertEquals(7000, g.player.windowUs());
        assertEquals(EventImage.Mode.TIME_SURFACE, g.player.mode());
        // the X server confirms a window's size asynchronously: allow it a moment to settle
        for (int i = 0; i < 40 && g.getWidth() != 900; i++) Thread.sleep(50);
        assertEquals(900, g.getWidth());
        assertTrue(ViewerSettings.load(settings).recent().get(0).endsWith("bars.synthetic"));
        close(g);
        assertEquals(0, second.get(10, TimeUnit.SECONDS));
    }

    /** The first component of a type in the window that matches, searched depth-first. */
    private static <T extends java.awt.Component> T find(java.awt.Container root, Class<T> type, java.util.function.Predicate<T> p) {
        for (java.awt.Component c : root.getComponents()) {
            if (type.isInstance(c) && p.test(type.cast(c))) return type.cast(c);
            if (c instanceof java.awt.Container k) {
                T t = find(k, type, p);
                if (t != null) return t;
            }
        }
        return null;
    }

    private static CompletableFuture<Integer> start(Viewer.Options o, FilterRegistry r, Opener opener) {
        return CompletableFuture.supplyAsync(() -> {
            try {
                return Viewer.run(o, new PrintWriter(new StringWriter()), r, opener);
            } catch (Exception e) {
                throw new RuntimeException(e);
            }
        });
    }

    private static ViewerFrame awaitFrame() throws InterruptedException {
        for (int i = 0; i < 200; i++) {
            for (Frame f : Frame.getFrames()) if (f instanceof ViewerFrame v && v.isDisplayable() && v.isVisible()) return v;
            Thread.sleep(50);
        }
        throw new AssertionError("no viewer window appeared");
    }

    private static FilterChain awaitChain(ViewerFrame f, int stages) throws InterruptedException {
        for (int i = 0; i < 100 && f.player.chain().size() != stages; i++) Thread.sleep(50);
        return f.player.chain();
    }

    private static void close(ViewerFrame f) throws Exception {
        SwingUtilities.invokeAndWait(() -> f.dispatchEvent(new WindowEvent(f, WindowEvent.WINDOW_CLOSING)));
    }
}
