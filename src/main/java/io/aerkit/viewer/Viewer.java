package io.aerkit.viewer;

import com.formdev.flatlaf.FlatDarkLaf;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;

import javax.swing.SwingUtilities;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * Starts the desktop viewer: interactively (returns when the window closes), in screenshot mode
 * (plays to a time as fast as possible, saves the window as PNG, closes) or in playback-check
 * mode (plays the whole file at a speed and reports whether it kept up).
 */
public final class Viewer {
    /**
     * What to start with.
     *
     * @param file        recording to open, or null
     * @param chainSpec   "a,b" filters, or null
     * @param chainFile   chain file, or null (neither: the chain saved in the settings)
     * @param settings    "label.param=value" applied after the chain
     * @param screenshot  PNG to write (screenshot mode), or null
     * @param atSeconds   screenshot time after the first timestamp
     * @param size        window size, or null for the saved one
     * @param speed       playback speed (∞ for as fast as possible)
     * @param playToEnd   play from the start and close at the end, reporting the lag
     * @param settingsFile settings file to read and (interactive mode only) write, or null for the default
     * @param display     display options, each null for the saved setting
     * @param calibration the camera calibration of {@code --calib} (before the recording's own), or null
     */
    public record Options(Path file, String chainSpec, Path chainFile, List<String> settings, Path screenshot,
                          double atSeconds, Dimension size, double speed, boolean playToEnd, Path settingsFile,
                          Display display, io.aerkit.camera.CameraCalibration calibration) {
        /** Without a calibration of the command line. */
        public Options(Path file, String chainSpec, Path chainFile, List<String> settings, Path screenshot,
                       double atSeconds, Dimension size, double speed, boolean playToEnd, Path settingsFile, Display display) {
            this(file, chainSpec, chainFile, settings, screenshot, atSeconds, size, speed, playToEnd, settingsFile, display, null);
        }
    }

    /**
     * Display choices given on the command line (null: as saved).
     *
     * @param windowMs time slice or decay constant in ms
     * @param surface  true for the decaying time surface, false for time slices
     * @param frames   whether APS frames are drawn under the events
     */
    public record Display(Double windowMs, Boolean surface, Boolean frames) {
        public static final Display SAVED = new Display(null, null, null);
    }

    private Viewer() { }

    /** Runs the viewer; returns the exit code. */
    public static int run(Options o, PrintWriter out) throws Exception {
        return run(o, out, java.util.Map.of());
    }

    /** Runs the viewer, opening files with these format options ({@code -O key=value}). */
    public static int run(Options o, PrintWriter out, java.util.Map<String, String> formatOptions) throws Exception {
        return run(o, out, FilterRegistry.discover(), new Sources(formatOptions));
    }

    /**
     * Runs the viewer with these format options, reading live streams ({@code tcp://},
     * {@code unix:}) as {@code live} says and serving {@code streamOut} ({@code [KIND=]ADDRESS},
     * possibly empty) with {@code compression} while a source plays.
     */
    public static int run(Options o, PrintWriter out, java.util.Map<String, String> formatOptions, io.aerkit.io.dvnet.LiveOptions live,
                          List<String> streamOut, io.aerkit.io.aedat4.Compression compression) throws Exception {
        return run(o, out, FilterRegistry.discover(), new Sources(formatOptions, live), streamOut, compression);
    }

    /** Runs with a given filter registry and reader source (tests). */
    static int run(Options o, PrintWriter out, FilterRegistry registry, Opener opener) throws Exception {
        return run(o, out, registry, opener, List.of(), io.aerkit.io.aedat4.Compression.NONE);
    }

    static int run(Options o, PrintWriter out, FilterRegistry registry, Opener opener, List<String> streamOut,
                   io.aerkit.io.aedat4.Compression compression) throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw new IllegalStateException("no display: the viewer needs a graphical display (set DISPLAY, or run under xvfb-run -a)");
        }
        ViewerSettings settings = ViewerSettings.load(o.settingsFile() != null ? o.settingsFile() : ViewerSettings.defaultFile());
        FilterChain chain = initialChain(o, registry, settings);
        boolean interactive = o.screenshot() == null && !o.playToEnd();
        CountDownLatch closed = new CountDownLatch(1);
        ViewerFrame frame = onEdt(() -> {
            FlatDarkLaf.setup();
            ViewerFrame f = new ViewerFrame(registry, settings, opener);
            // No pack(): it would create the native window at the preferred size first, and on X11 a
            // late configure event of that size can overwrite the size set next (seen under Xvfb).
            if (o.size() != null) {
                f.setSize(o.size());
            } else if (settings.getInt("window.width", 0) > 200) {
                f.setBounds(settings.getInt("window.x", 40), settings.getInt("window.y", 40),
                        settings.getInt("window.width", 1100), settings.getInt("window.height", 700));
            } else {
                f.setSize(1100, 700);
            }
            f.addWindowListener(new java.awt.event.WindowAdapter() {
                @Override public void windowClosing(java.awt.event.WindowEvent e) { if (interactive) f.storeSettings(); }
                @Override public void windowClosed(java.awt.event.WindowEvent e) { closed.countDown(); }
            });
            f.setChain(chain);
            if (o.display() != null) f.applyDisplay(o.display());
            f.setVisible(true);
            return f;
        });
        frame.player.setSpeed(o.speed());
        frame.player.setCalibration(o.calibration());
        frame.player.setStreamOut(streamOut, compression);
        if (o.file() != null) {
            try {
                frame.openFile(o.file()).get();
            } catch (ExecutionException e) {
                if (!interactive) {
                    SwingUtilities.invokeLater(frame::dispose);
                    throw e.getCause() instanceof Exception ex ? ex : e;
                }
            }
        }
        if (o.screenshot() != null) return screenshot(frame, o, out);
        if (o.playToEnd()) return playToEnd(frame, o, out);
        closed.await();
        try {
            settings.save();
        } catch (IOException e) {
            out.println("could not save viewer settings to " + settings.file() + ": " + e.getMessage());
        }
        return 0;
    }

    private static FilterChain initialChain(Options o, FilterRegistry registry, ViewerSettings settings) throws IOException {
        FilterChain chain;
        if (o.chainFile() != null) {
            chain = ChainFile.read(o.chainFile(), registry);
        } else if (o.chainSpec() != null) {
            chain = registry.chain(o.chainSpec(), List.of());
        } else {
            String saved = settings.get("chain", "");
            try {
                chain = ChainFile.parse(saved, settings.file().toString(), registry);
            } catch (IllegalArgumentException e) {
                // a plug-in may have gone from the class path since; start empty rather than not at all
                chain = new FilterChain();
            }
        }
        for (String s : o.settings()) FilterRegistry.applySetting(chain, s);
        return chain;
    }

    private static int screenshot(ViewerFrame frame, Options o, PrintWriter out) throws Exception {
        try {
            Snapshot s = frame.player.runTo(Math.round(o.atSeconds() * 1e6)).get(10, TimeUnit.MINUTES);
            if (s.atEnd() && s.timeUs() < o.atSeconds() * 1e6) {
                out.printf(Locale.ROOT, "note: the recording ends at %.3f s, before --at %.3f s; screenshot of the end%n",
                        s.timeUs() / 1e6, o.atSeconds());
            }
            onEdt(() -> {
                frame.apply(s);
                frame.getRootPane().validate();
                frame.saveScreenshot(o.screenshot());
                return null;
            });
            out.printf(Locale.ROOT, "wrote %s (t = %.3f s, %d overlay drawings)%n", o.screenshot(), s.timeUs() / 1e6, s.overlays().size());
            if (s.message() != null) throw new IOException(s.message());
            return 0;
        } catch (TimeoutException e) {
            throw new IOException("playback did not reach " + o.atSeconds() + " s within 10 minutes");
        } finally {
            SwingUtilities.invokeLater(frame::dispose);
        }
    }

    private static int playToEnd(ViewerFrame frame, Options o, PrintWriter out) throws Exception {
        try {
            long t0 = System.nanoTime();
            Snapshot s = frame.player.runToEndPlaying().get(24, TimeUnit.HOURS);
            if (s.message() != null) throw new IOException(s.message());
            double wall = (System.nanoTime() - t0) / 1e9;
            double rec = s.timeUs() / 1e6;
            out.printf(Locale.ROOT, "played %,d events, %.3f s of recording in %.3f s wall at speed %s: %.2f M events/s of recording time, "
                            + "real-time factor %.2f; largest lag behind the clock %.3f s, %d stall(s) over 1 s%n",
                    frame.player.eventsIn(), rec, wall, Double.isInfinite(o.speed()) ? "max" : Double.toString(o.speed()),
                    frame.player.eventsIn() / Math.max(rec, 1e-9) / 1e6, rec / wall, frame.player.maxLagUs() / 1e6, frame.player.stalls());
            return 0;
        } finally {
            SwingUtilities.invokeLater(frame::dispose);
        }
    }

    /** Something that runs on the EDT and may throw. */
    private interface EdtTask<T> { T run() throws Exception; }

    private static <T> T onEdt(EdtTask<T> task) throws Exception {
        Object[] result = new Object[1];
        Exception[] error = new Exception[1];
        try {
            SwingUtilities.invokeAndWait(() -> {
                try { result[0] = task.run(); } catch (Exception e) { error[0] = e; }
            });
        } catch (InvocationTargetException e) {
            throw e.getCause() instanceof Exception ex ? ex : e;
        }
        if (error[0] != null) throw error[0];
        @SuppressWarnings("unchecked") T t = (T) result[0];
        return t;
    }
}
