package io.aerkit.viewer;

import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;

import javax.imageio.ImageIO;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.JSplitPane;
import javax.swing.KeyStroke;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;
import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Graphics2D;
import java.awt.datatransfer.DataFlavor;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The viewer window: menu (open, recent files, chain files, screenshot), transport controls
 * (play/pause, step, speed, display window, rendering mode, frames), the event view, the chain
 * panel, the timeline and the status bar. Snapshots from the {@link Player} are coalesced: the
 * EDT only ever paints the newest one, so a fast playback thread cannot flood it.
 */
final class ViewerFrame extends JFrame {
    /** Speed choices: labels and factors (∞ = as fast as the machine goes). */
    private static final String[] SPEED_LABELS = {"1/100×", "1/30×", "1/10×", "1/3×", "1/2×", "1×", "2×", "5×", "10×", "100×", "max"};
    private static final double[] SPEEDS = {0.01, 1 / 30.0, 0.1, 1 / 3.0, 0.5, 1, 2, 5, 10, 100, Double.POSITIVE_INFINITY};

    final Player player;
    private final FilterRegistry registry;
    private final ViewerSettings settings;
    private final EventView view = new EventView();
    private final StatusBar status = new StatusBar();
    private final Timeline timeline;
    private final ChainPanel chainPanel;
    private final JButton playButton = new JButton("Play");
    private final JMenu recentMenu = new JMenu("Open Recent");
    private final JComboBox<String> speedBox = new JComboBox<>(SPEED_LABELS);
    private final JComboBox<String> modeBox = new JComboBox<>(new String[]{"Time slice", "Time surface"});
    private final JCheckBox framesBox = new JCheckBox("Frames");
    private SpinnerNumberModel windowModel;
    private final AtomicReference<Snapshot> latest = new AtomicReference<>();
    private final AtomicBoolean scheduled = new AtomicBoolean();
    private Snapshot shown = Snapshot.empty();

    ViewerFrame(FilterRegistry registry, ViewerSettings settings, Opener opener) {
        super("aerkit viewer");
        this.registry = registry;
        this.settings = settings;
        this.player = new Player(this::offer, opener);
        this.timeline = new Timeline(player::seek);
        this.chainPanel = new ChainPanel(player, registry, e -> {
            status.setError(e);
            status.show(shown);
        });
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        setJMenuBar(menus());

        JPanel transport = new JPanel(new BorderLayout());
        transport.add(transportControls(), BorderLayout.WEST);
        transport.add(timeline, BorderLayout.CENTER);
        JPanel south = new JPanel(new BorderLayout());
        south.add(transport, BorderLayout.NORTH);
        south.add(status, BorderLayout.SOUTH);
        JPanel center = new JPanel(new BorderLayout());
        center.add(displayControls(), BorderLayout.NORTH);
        center.add(view, BorderLayout.CENTER);
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, center, chainPanel);
        split.setResizeWeight(1.0);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(south, BorderLayout.SOUTH);
        setTransferHandler(new FileDrop());
        addWindowListener(new WindowAdapter() {
            @Override public void windowClosed(WindowEvent e) { player.close(); }
        });
        rebuildRecent();
    }

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.add(item("Open…", KeyEvent.VK_O, this::chooseAndOpen));
        file.add(recentMenu);
        file.addSeparator();
        file.add(item("Load Chain…", KeyEvent.VK_L, this::loadChain));
        file.add(item("Export Chain…", KeyEvent.VK_E, this::exportChain));
        file.addSeparator();
        file.add(item("Save Screenshot…", KeyEvent.VK_S, this::chooseScreenshot));
        file.addSeparator();
        file.add(item("Quit", KeyEvent.VK_Q, this::dispose));
        bar.add(file);
        return bar;
    }

    private static JMenuItem item(String text, int key, Runnable r) {
        JMenuItem i = new JMenuItem(text);
        i.setAccelerator(KeyStroke.getKeyStroke(key, java.awt.Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx()));
        i.addActionListener(e -> r.run());
        return i;
    }

    private JPanel transportControls() {
        JPanel p = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        playButton.setToolTipText("Play or pause (space)");
        playButton.addActionListener(e -> player.togglePlay());
        JButton step = new JButton("Step");
        step.setToolTipText("Advance by one display window");
        step.addActionListener(e -> player.step());
        speedBox.setToolTipText("Playback speed relative to real time");
        speedBox.addActionListener(e -> player.setSpeed(SPEEDS[speedBox.getSelectedIndex()]));
        speedBox.setSelectedIndex(indexOfSpeed(settings.getDouble("speed", 1)));
        p.add(playButton);
        p.add(step);
        p.add(new JLabel("Speed"));
        p.add(speedBox);
        getRootPane().registerKeyboardAction(e -> player.togglePlay(), KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, 0),
                javax.swing.JComponent.WHEN_IN_FOCUSED_WINDOW);
        return p;
    }

    private JPanel displayControls() {
        JPanel p = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        p.setBorder(BorderFactory.createEmptyBorder(2, 2, 2, 2));
        windowModel = new SpinnerNumberModel(settings.getDouble("windowMs", 20), 0.1, 10_000, 1);
        JSpinner window = new JSpinner(windowModel);
        window.setToolTipText("Display window: the time slice shown, or the time constant of the decaying surface (ms)");
        window.addChangeListener(e -> player.setWindowUs(Math.round(windowModel.getNumber().doubleValue() * 1000)));
        player.setWindowUs(Math.round(windowModel.getNumber().doubleValue() * 1000));
        JComboBox<String> mode = modeBox;
        mode.setToolTipText("Time slice: ON/OFF colours of the last window; time surface: colours fading with age");
        mode.addActionListener(e -> player.setMode(mode.getSelectedIndex() == 0 ? EventImage.Mode.SLICE : EventImage.Mode.TIME_SURFACE));
        mode.setSelectedIndex("TIME_SURFACE".equals(settings.get("mode", "SLICE")) ? 1 : 0);
        JCheckBox frames = framesBox;
        frames.setSelected(Boolean.parseBoolean(settings.get("frames", "true")));
        frames.setToolTipText("Show APS frames under the events");
        frames.addActionListener(e -> player.setShowFrames(frames.isSelected()));
        player.setShowFrames(frames.isSelected());
        p.add(new JLabel("Window (ms)"));
        p.add(window);
        p.add(mode);
        p.add(frames);
        return p;
    }

    /** Applies display options given on the command line (EDT); the controls follow. */
    void applyDisplay(Viewer.Display d) {
        if (d.windowMs() != null) windowModel.setValue(d.windowMs());
        if (d.surface() != null) modeBox.setSelectedIndex(d.surface() ? 1 : 0);
        if (d.frames() != null && d.frames() != framesBox.isSelected()) framesBox.doClick();
    }

    private static int indexOfSpeed(double s) {
        for (int i = 0; i < SPEEDS.length; i++) if (SPEEDS[i] == s) return i;
        return 5;
    }

    // ---- snapshots ----

    /** Called on the playback thread: keeps the newest snapshot and schedules one repaint. */
    private void offer(Snapshot s) {
        latest.set(s);
        if (scheduled.compareAndSet(false, true)) {
            SwingUtilities.invokeLater(() -> {
                scheduled.set(false);
                apply(latest.get());
            });
        }
    }

    /** Shows a snapshot (EDT). */
    void apply(Snapshot s) {
        if (s == null) return;
        shown = s;
        view.show(s);
        timeline.show(s);
        status.show(s);
        chainPanel.showStats(s.stages());
        playButton.setText(s.playing() ? "Pause" : "Play");
        setTitle(s.file().isEmpty() ? "aerkit viewer" : s.file() + " — aerkit viewer");
    }

    // ---- files ----

    /** Opens a recording and remembers it in the recent list; errors are shown in the status bar. */
    java.util.concurrent.CompletableFuture<Void> openFile(Path p) {
        java.util.concurrent.CompletableFuture<Void> f = player.open(p);
        f.whenComplete((v, e) -> SwingUtilities.invokeLater(() -> {
            status.setError(e == null ? null : p.getFileName() + ": " + e.getMessage());
            status.show(shown);
            if (e == null) {
                settings.addRecent(p);
                rebuildRecent();
            }
        }));
        return f;
    }

    private void rebuildRecent() {
        recentMenu.removeAll();
        List<Path> recent = settings.recent();
        for (Path p : recent) {
            JMenuItem i = new JMenuItem(p.getFileName().toString());
            i.setToolTipText(p.toString());
            i.addActionListener(e -> openFile(p));
            recentMenu.add(i);
        }
        recentMenu.setEnabled(!recent.isEmpty());
    }

    private void chooseAndOpen() {
        JFileChooser fc = new JFileChooser(settings.get("lastDir", "."));
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            settings.put("lastDir", fc.getSelectedFile().getParent());
            openFile(fc.getSelectedFile().toPath());
        }
    }

    private void loadChain() {
        JFileChooser fc = new JFileChooser(settings.get("lastDir", "."));
        if (fc.showOpenDialog(this) != JFileChooser.APPROVE_OPTION) return;
        try {
            java.nio.file.Path file = fc.getSelectedFile().toPath();
            String text = java.nio.file.Files.readString(file);
            FilterChain c = ChainFile.parse(text, file.toString(), registry);
            player.setChain(c, chainCalibration(text, file), () -> chainPanel.refresh(0));
        } catch (IOException | IllegalArgumentException e) {
            JOptionPane.showMessageDialog(this, e.getMessage(), "Cannot load chain", JOptionPane.ERROR_MESSAGE);
        }
    }

    /** The chain file's {@code calib} line (a relative path taken from the file's folder), or null. */
    private static io.aerkit.camera.CameraCalibration chainCalibration(String text, java.nio.file.Path file) throws IOException {
        String v = ChainFile.options(text, file.toString()).get("calib");
        return v == null ? null : io.aerkit.io.calib.CalibrationSpec.parse(v, file.toAbsolutePath().getParent());
    }

    private void exportChain() {
        JFileChooser fc = new JFileChooser(settings.get("lastDir", "."));
        fc.setSelectedFile(new File("chain.txt"));
        if (fc.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) return;
        try {
            String warning = exportChain(player.chain(), player.calibration(), fc.getSelectedFile().toPath());
            if (warning != null) JOptionPane.showMessageDialog(this, warning, "Chain exported without its calibration", JOptionPane.WARNING_MESSAGE);
        } catch (IOException e) {
            JOptionPane.showMessageDialog(this, e.getMessage(), "Cannot export chain", JOptionPane.ERROR_MESSAGE);
        }
    }

    /**
     * Writes {@code chain} to {@code file} with a {@code calib} line holding {@code cal} (null: none)
     * inline, so that the file replays the chain as it runs here; returns a warning when the
     * calibration exists but only a file can hold it (an equidistant lens, a camera-IMU
     * calibration), else null.
     */
    static String exportChain(io.aerkit.pipeline.FilterChain chain, io.aerkit.camera.CameraCalibration cal, java.nio.file.Path file) throws IOException {
        java.util.Optional<String> inline = cal == null ? java.util.Optional.empty() : io.aerkit.io.calib.CalibrationSpec.inlineOf(cal);
        String text = ChainFile.format(chain, inline.isPresent() ? java.util.Map.of("calib", inline.get()) : java.util.Map.of());
        java.nio.file.Files.writeString(file, text, java.nio.charset.StandardCharsets.UTF_8);
        if (cal == null || inline.isPresent()) return null;
        return "The chain runs with the calibration from " + cal.source() + ", which the chain file's inline calib line cannot hold ("
                + cal.distortion() + (cal.imuToCamera().isPresent() ? ", with an IMU part" : "") + "); add 'calib = FILE' to "
                + file + " by hand, or give --calib FILE.";
    }

    private void chooseScreenshot() {
        JFileChooser fc = new JFileChooser(settings.get("lastDir", "."));
        fc.setSelectedFile(new File("aerkit-view.png"));
        if (fc.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) return;
        try {
            saveScreenshot(fc.getSelectedFile().toPath());
        } catch (IOException e) {
            JOptionPane.showMessageDialog(this, e.getMessage(), "Cannot save screenshot", JOptionPane.ERROR_MESSAGE);
        }
    }

    /** Replaces the chain (EDT). */
    void setChain(FilterChain c) { player.setChain(c, () -> chainPanel.refresh(0)); }

    /** Paints the window's content into a PNG (EDT). */
    void saveScreenshot(Path out) throws IOException {
        javax.swing.JRootPane root = getRootPane();
        BufferedImage img = new BufferedImage(Math.max(1, root.getWidth()), Math.max(1, root.getHeight()), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            root.paint(g);
        } finally {
            g.dispose();
        }
        if (!ImageIO.write(img, "png", out.toFile())) throw new IOException(out + ": no PNG writer available");
    }

    /** Stores window, chain and display settings (EDT). */
    void storeSettings() {
        settings.put("window.x", Integer.toString(getX()));
        settings.put("window.y", Integer.toString(getY()));
        settings.put("window.width", Integer.toString(getWidth()));
        settings.put("window.height", Integer.toString(getHeight()));
        settings.put("chain", ChainFile.format(player.chain()));
        settings.put("speed", Double.toString(player.speed()));
        settings.put("windowMs", Double.toString(player.windowUs() / 1000.0));
        settings.put("mode", player.mode().name());
        settings.put("frames", Boolean.toString(player.showFrames()));
    }

    /** Accepts recordings dropped on the window. */
    private final class FileDrop extends TransferHandler {
        @Override
        public boolean canImport(TransferSupport s) { return s.isDataFlavorSupported(DataFlavor.javaFileListFlavor); }

        @Override
        public boolean importData(TransferSupport s) {
            try {
                List<?> files = (List<?>) s.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
                if (files.isEmpty()) return false;
                openFile(((File) files.get(0)).toPath());
                return true;
            } catch (java.awt.datatransfer.UnsupportedFlavorException | IOException e) {
                status.setError("drop failed: " + e.getMessage());
                return false;
            }
        }
    }
}
