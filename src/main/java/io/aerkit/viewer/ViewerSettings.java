package io.aerkit.viewer;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;

/**
 * The viewer's per-user settings in a plain properties file: window bounds, the chain (as
 * chain-file text, see {@link io.aerkit.pipeline.ChainFile}), display options and recent files.
 * The file is {@code $XDG_CONFIG_HOME/aerkit/viewer.properties} (default {@code ~/.config}), or
 * the path in the system property {@value #PROPERTY} (tests use a temporary file).
 */
public final class ViewerSettings {
    public static final String PROPERTY = "aerkit.viewer.settings";
    static final int MAX_RECENT = 8;

    private final Path file;
    private final Properties props = new Properties();

    ViewerSettings(Path file) { this.file = file; }

    /** The settings file in use. */
    public static Path defaultFile() {
        String p = System.getProperty(PROPERTY);
        if (p != null && !p.isBlank()) return Path.of(p);
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("aerkit").resolve("viewer.properties");
    }

    /** Loads the file; a missing or unreadable file gives the defaults (the viewer must start anyway). */
    static ViewerSettings load(Path file) {
        ViewerSettings s = new ViewerSettings(file);
        if (Files.isRegularFile(file)) {
            try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
                s.props.load(r);
            } catch (IOException | IllegalArgumentException e) {
                s.props.clear();
            }
        }
        return s;
    }

    void save() throws IOException {
        Path dir = file.toAbsolutePath().getParent();
        if (dir != null) Files.createDirectories(dir);
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            props.store(w, "aerkit viewer settings");
        }
    }

    Path file() { return file; }

    String get(String key, String def) { return props.getProperty(key, def); }

    void put(String key, String value) {
        if (value == null) props.remove(key);
        else props.setProperty(key, value);
    }

    int getInt(String key, int def) {
        try { return Integer.parseInt(props.getProperty(key, "").trim()); } catch (NumberFormatException e) { return def; }
    }

    double getDouble(String key, double def) {
        try { return Double.parseDouble(props.getProperty(key, "").trim()); } catch (NumberFormatException e) { return def; }
    }

    List<Path> recent() {
        List<Path> l = new ArrayList<>();
        for (int i = 0; i < MAX_RECENT; i++) {
            String p = props.getProperty("recent." + i);
            if (p != null && !p.isBlank()) l.add(Path.of(p));
        }
        return l;
    }

    /** Puts {@code p} first in the recent list (without duplicates). */
    void addRecent(Path p) {
        List<Path> l = recent();
        Path abs = p.toAbsolutePath().normalize();
        l.remove(abs);
        l.add(0, abs);
        for (int i = 0; i < MAX_RECENT; i++) put("recent." + i, i < l.size() ? l.get(i).toString() : null);
    }
}
