package io.aerkit.pipeline;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.ConcurrentHashMap;

/**
 * A whole input stream for the conformance checks: events sorted by time, and the frames and IMU
 * samples that travel beside them. Frame or IMU sample k is delivered, as {@link FilterChain} does,
 * after every event before its time and before the rest ({@link #framePos}, {@link #imuPos} give
 * the index of the first event at or after it).
 */
public record ConformanceStream(String name, SensorGeometry geometry, EventPacket events, List<Frame> frames,
                                ImuPacket imu, int[] framePos, int[] imuPos) {
    /** The default generator scene of the suite, for filters whose {@link EventFilter#exampleScene()} is empty. */
    public static final String DEFAULT_SCENE = "rotating-bar";
    /** Length of a generator stream: a fraction of a second keeps the suite fast. */
    public static final long SCENE_DURATION_US = 150_000;

    private static final Map<String, ConformanceStream> SCENES = new ConcurrentHashMap<>();

    public ConformanceStream {
        framePos = new int[frames.size()];
        for (int k = 0; k < framePos.length; k++) framePos[k] = events.lowerBound(frames.get(k).timestampUs());
        imuPos = new int[imu.size()];
        for (int k = 0; k < imuPos.length; k++) imuPos[k] = events.lowerBound(imu.t(k));
    }

    public ConformanceStream(String name, SensorGeometry geometry, EventPacket events, List<Frame> frames, ImuPacket imu) {
        this(name, geometry, events, frames, imu, null, null);
    }

    /**
     * Initialises {@code f} for {@code g} with {@link #calibrationFor}: every run of the suite gives
     * its filters the camera's calibration, as the CLI does when one is known, so filters that need
     * one (undistort) run, and the rest ignore it.
     */
    public static void initialize(EventFilter f, SensorGeometry g) {
        f.initialize(g, calibrationFor(g));
    }

    /**
     * The suite's calibration of a sensor: a mild radtan lens (k1 -0.25, k2 0.08, p1 0.001,
     * p2 -0.0008), focal length 0.9 of the width, principal point a little off the centre, so
     * undistortion moves most pixels and drops the corners' events.
     */
    public static io.aerkit.camera.CameraCalibration calibrationFor(SensorGeometry g) {
        double f = 0.9 * g.width();
        return io.aerkit.camera.CameraCalibration.of(f, f * 1.01, (g.width() - 1) / 2.0 + 1.5, (g.height() - 1) / 2.0 - 1.0,
                io.aerkit.camera.CameraCalibration.Distortion.RADTAN, new double[]{-0.25, 0.08, 0.001, -0.0008, 0},
                g.width(), g.height(), "the conformance suite");
    }

    /** Events only. */
    public static ConformanceStream of(String name, SensorGeometry g, EventPacket events) {
        return new ConformanceStream(name, g, events, List.of(), new ImuPacket());
    }

    /**
     * {@link #SCENE_DURATION_US} of a generator scene at its default parameters and geometry, with the
     * simulator's default frames (20 Hz) and IMU (1 kHz), seeded; simulated once per scene name.
     */
    public static ConformanceStream scene(String sceneName) {
        return SCENES.computeIfAbsent(sceneName, n -> {
            Scene scene = Scenes.create(n);
            Simulator sim = new Simulator(scene);
            sim.parameters().set("seed", "3");
            sim.start(null, SCENE_DURATION_US);
            EventPacket events = new EventPacket(1 << 16);
            List<Frame> frames = new ArrayList<>();
            ImuPacket imu = new ImuPacket();
            Batch b = new Batch();
            while (sim.next(b)) {
                events.addAll(b.events());
                frames.addAll(b.frames());
                imu.addAll(b.imu());
            }
            return new ConformanceStream("scene " + n, sim.geometry(), events, frames, imu);
        });
    }

    /** The scene a filter names, or the default. */
    public static ConformanceStream sceneFor(EventFilter f) {
        String s = f.exampleScene();
        return scene(s == null || s.isEmpty() ? DEFAULT_SCENE : s);
    }

    public int size() { return events.size(); }

    /**
     * The earliest and latest time of every input a filter is given: events, and the frames and IMU
     * samples when it wants them.
     */
    public long[] span(EventFilter f) {
        long lo = Long.MAX_VALUE;
        long hi = Long.MIN_VALUE;
        if (events.size() > 0) {
            lo = events.firstTimestamp();
            hi = events.lastTimestamp();
        }
        if (f.wantsFrames()) {
            for (Frame fr : frames) {
                lo = Math.min(lo, fr.timestampUs());
                hi = Math.max(hi, fr.timestampUs());
            }
        }
        if (f.wantsImu()) {
            for (int k = 0; k < imu.size(); k++) {
                lo = Math.min(lo, imu.t(k));
                hi = Math.max(hi, imu.t(k));
            }
        }
        return new long[]{lo, hi};
    }

    /** The first {@code count} events (all when fewer), with the frames and IMU samples up to the last of them. */
    public ConformanceStream head(int count) {
        if (count >= events.size()) return this;
        EventPacket e = events.slice(0, count).copy();
        long end = count == 0 ? Long.MIN_VALUE : e.lastTimestamp();
        List<Frame> f = new ArrayList<>();
        for (Frame fr : frames) if (fr.timestampUs() <= end) f.add(fr);
        ImuPacket m = new ImuPacket();
        for (int k = 0; k < imu.size(); k++) if (imu.t(k) <= end) m.addFrom(imu, k);
        return new ConformanceStream(name + ", first " + count + " events", geometry, e, f, m);
    }

    /** True when (x, y) of event i (unsigned 16-bit coordinates) lies on the sensor. */
    public static boolean inside(EventPacket p, int i, SensorGeometry g) {
        return (p.x(i) & 0xFFFF) < g.width() && (p.y(i) & 0xFFFF) < g.height();
    }

    /**
     * This stream with {@code count} events outside the sensor mixed in at seeded random places
     * (never after the last event), each with the time of the event it precedes: x or y at or past
     * the edge, up to 0x7FFF, and 0xFFFF (-1 as a signed short).
     */
    public ConformanceStream withOutsideEvents(int count, long seed) {
        Random r = new Random(seed);
        int n = events.size();
        int[] before = new int[count];
        for (int k = 0; k < count; k++) before[k] = r.nextInt(Math.max(1, n));
        java.util.Arrays.sort(before);
        int w = geometry.width();
        int h = geometry.height();
        EventPacket out = new EventPacket(n + count);
        int k = 0;
        for (int i = 0; i < n; i++) {
            while (k < count && before[k] == i) {
                int x;
                int y;
                switch (k % 5) {
                    case 0 -> { x = w; y = r.nextInt(h); }
                    case 1 -> { x = r.nextInt(w); y = h + r.nextInt(100); }
                    case 2 -> { x = 0xFFFF; y = r.nextInt(h); }
                    case 3 -> { x = 0x7FFF; y = 0x7FFF; }
                    default -> { x = w + r.nextInt(500); y = 0xFFFF; }
                }
                out.add(events.t(i), x, y, r.nextBoolean());
                k++;
            }
            out.addFrom(events, i);
        }
        return new ConformanceStream(name + " with " + count + " events outside the sensor", geometry, out, frames, imu);
    }
}
