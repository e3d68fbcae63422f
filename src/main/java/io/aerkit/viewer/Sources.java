package io.aerkit.viewer;

import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.SimulatedRecording;
import io.aerkit.sim.Simulator;

import java.io.IOException;
import java.nio.file.Path;

/**
 * What the viewer can open: any recording {@link Formats} detects, and {@code sim:SCENE} (for
 * example {@code sim:rotating-bar}), the generator's scene with its default parameters for
 * {@value #SIM_SECONDS} s, so the viewer shows synthetic streams without writing a file first, and
 * live DV network streams ({@code tcp://HOST:PORT}, {@code unix:/path}).
 */
final class Sources implements Opener {
    static final String SIM_PREFIX = "sim:";
    static final long SIM_SECONDS = 10;

    /** Format options for every file opened ({@code -O key=value}), possibly empty. */
    private final java.util.Map<String, String> formatOptions;

    Sources() { this(java.util.Map.of()); }

    /** How live streams are read. */
    private final io.aerkit.io.dvnet.LiveOptions live;

    Sources(java.util.Map<String, String> formatOptions) { this(formatOptions, io.aerkit.io.dvnet.LiveOptions.DEFAULT); }

    Sources(java.util.Map<String, String> formatOptions, io.aerkit.io.dvnet.LiveOptions live) {
        this.formatOptions = java.util.Map.copyOf(formatOptions);
        this.live = live;
    }

    static boolean isSimulation(Path p) { return p.toString().startsWith(SIM_PREFIX); }

    /**
     * A live DV network stream: {@code tcp://HOST:PORT} or {@code unix:/path} (comma-separated for
     * several servers). As a Path the two slashes of {@code tcp://} are one; {@link #address} restores them.
     */
    static boolean isLiveStream(Path p) { return p.toString().startsWith("tcp:/") || p.toString().startsWith("unix:"); }

    /** The stream address a live path stands for. */
    static String address(Path p) { return p.toString().replaceAll("tcp:/+", "tcp://"); }

    @Override
    public boolean isLive(Path file) { return isLiveStream(file); }

    @Override
    public RecordingReader open(Path file, ReadOptions options) throws IOException {
        if (isSimulation(file)) {
            String scene = file.toString().substring(SIM_PREFIX.length());
            try {
                return new SimulatedRecording(new Simulator(Scenes.create(scene)), null, SIM_SECONDS * 1_000_000L);
            } catch (IllegalArgumentException e) {
                throw new IOException(file + ": " + e.getMessage(), e);
            }
        }
        if (isLiveStream(file)) return new io.aerkit.io.dvnet.DvStreamReader(address(file), options, live);
        return Formats.open(file, formatOptions.isEmpty() ? options : options.withFormatOptions(formatOptions));
    }

    @Override
    public long knownDurationUs(Path file) { return isSimulation(file) ? SIM_SECONDS * 1_000_000L : -1; }
}
