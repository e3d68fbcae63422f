package io.aerkit.sim;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.Parameters;

import java.util.function.Consumer;

/**
 * Renders a {@link Scene} through the {@link EventModel} into {@link Batch}es of events, APS frames
 * and IMU samples, reproducibly from a seed.
 *
 * <p>Typical use, in memory:
 * <pre>{@code
 * Scene scene = Scenes.create("rotating-bar");
 * scene.parameters().set("speedDegPerS", "360");
 * Simulator sim = new Simulator(scene);
 * sim.parameters().set("frameRateHz", "0");           // events only
 * sim.start(null, 1_000_000);                           // scene's default geometry, 1 s
 * Batch b = new Batch();
 * while (sim.next(b)) { ... b.events() ... ((EdgeTruth) scene).edgesAt(b.lastTimestamp()) ... }
 * }</pre>
 * or {@link #run}, or {@link SimulatedRecording} to use a simulation wherever a
 * {@link io.aerkit.io.RecordingReader} is expected.
 *
 * <p>Sampling: the scene is rendered at instants spaced so that no point moves more than
 * {@code maxStepPx} between them (from {@link Scene#maxSpeedPxPerS}), at most {@code maxStepUs}
 * apart. Batches cover consecutive spans of {@code batchUs}; each holds the events, the frames
 * whose timestamp (exposure midpoint) and the IMU samples that fall in its span. Frames average
 * the scene over their exposure (sampled like the events), so fast motion blurs; 8-bit gray,
 * value = round(255 · min(1, I / frameWhite)). IMU samples are the scene's exact reading plus
 * optional white noise and gyroscope bias. Timestamps are µs from 0.
 *
 * <p>Parameters are read by {@link #start}. Not thread-safe.
 */
public final class Simulator {
    private final Scene scene;
    private final Parameters params = new Parameters("sim");
    private final DoubleParam threshold = params.doubleParam("threshold", 0.2, 0.01, 5, "log",
            "nominal contrast threshold C (ON and OFF)");
    private final DoubleParam sigma = params.doubleParam("thresholdSigma", 0.03, 0, 1, "log",
            "standard deviation of the per-pixel thresholds");
    private final LongParam refractory = params.longParam("refractoryUs", 50, 0, 1_000_000, "µs",
            "refractory period: later events of the pixel are dropped, its reference still moves");
    private final DoubleParam noise = params.doubleParam("noiseRateHz", 0.1, 0, 10_000, "Hz",
            "background (leak/shot) noise events per pixel per second");
    private final DoubleParam epsilon = params.doubleParam("epsilon", 1e-3, 1e-9, 1, "",
            "offset of the log intensity L = log(epsilon + I)");
    private final DoubleParam maxStepPx = params.doubleParam("maxStepPx", 0.25, 0.001, 2, "px",
            "largest image motion between two samples");
    private final LongParam maxStepUs = params.longParam("maxStepUs", 1000, 1, 1_000_000, "µs",
            "largest time between two samples");
    private final LongParam batchUs = params.longParam("batchUs", 10_000, 1, 100_000_000, "µs", "time span of one batch");
    private final DoubleParam frameRate = params.doubleParam("frameRateHz", 20, 0, 10_000, "Hz", "APS frame rate (0: no frames)");
    private final LongParam exposure = params.longParam("exposureUs", 5000, 1, 10_000_000, "µs", "APS exposure, centred on the frame timestamp");
    private final DoubleParam frameWhite = params.doubleParam("frameWhite", 1.0, 1e-6, 1e6, "", "intensity that maps to 255 in frames");
    private final DoubleParam imuRate = params.doubleParam("imuRateHz", 1000, 0, 100_000, "Hz", "IMU sample rate (0: no IMU)");
    private final DoubleParam gyroNoise = params.doubleParam("gyroNoiseDegPerS", 0, 0, 1000, "°/s",
            "standard deviation of white noise added to each gyroscope axis");
    private final DoubleParam gyroBias = params.doubleParam("gyroBiasDegPerS", 0, -1000, 1000, "°/s",
            "constant bias added to each gyroscope axis");
    private final DoubleParam accelNoise = params.doubleParam("accelNoiseG", 0, 0, 10, "g",
            "standard deviation of white noise added to each accelerometer axis");
    private final LongParam seed = params.longParam("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE, "",
            "seeds thresholds, noise and scene textures");

    private SensorGeometry geometry;
    private EventModel model;
    private float[] image;
    private float[] frameSum;
    private float[] frameTmp;
    private EventLabels labels;
    private long durationUs;
    private double tUs;
    private long batchStartUs;
    private long frameIndex;
    private long imuIndex;
    private final double[] imuValues = new double[6];
    private java.util.SplittableRandom imuRng;
    private long samples;

    public Simulator(Scene scene) { this.scene = scene; }

    public Scene scene() { return scene; }

    /** The simulator's parameters (owner name "sim"). */
    public Parameters parameters() { return params; }

    /**
     * Applies one {@code name=value} setting as written on the command line: {@code sim.name} sets a
     * simulator parameter, {@code SCENE.name} a scene parameter, and a bare {@code name} the scene's
     * parameter of that name or else the simulator's. Errors name the parameter and list the known ones.
     */
    public void set(String setting) {
        int eq = setting.indexOf('=');
        if (eq <= 0) throw new IllegalArgumentException("setting '" + setting + "' is not name=value");
        String name = setting.substring(0, eq).trim();
        String value = setting.substring(eq + 1).trim();
        Parameters sp = scene.parameters();
        if (name.startsWith("sim.")) {
            params.set(name.substring(4), value);
        } else if (name.startsWith(scene.name() + ".")) {
            sp.set(name.substring(scene.name().length() + 1), value);
        } else if (sp.values().containsKey(name)) {
            sp.set(name, value);
        } else if (params.values().containsKey(name)) {
            params.set(name, value);
        } else {
            throw new IllegalArgumentException("no parameter '" + name + "' in scene " + scene.name() + " (" + String.join(", ", sp.values().keySet())
                    + ") or the simulator (sim." + String.join(", sim.", params.values().keySet()) + ")");
        }
    }

    /**
     * Prepares the scene and the pixels for a run of {@code durationUs}; {@code g} null means the
     * scene's default geometry. Resets any previous run.
     */
    public void start(SensorGeometry g, long durationUs) {
        if (durationUs <= 0) throw new IllegalArgumentException("duration must be > 0 µs, got " + durationUs);
        if (frameRate.get() > 0 && exposure.get() > 1e6 / frameRate.get()) {
            throw new IllegalArgumentException("sim.exposureUs (" + exposure.get() + ") is longer than the frame period ("
                    + Math.round(1e6 / frameRate.get()) + " µs)");
        }
        geometry = g != null ? g : scene.defaultGeometry();
        this.durationUs = durationUs;
        scene.prepare(geometry, seed.get());
        model = new EventModel(geometry.width(), geometry.height(), threshold.get(), sigma.get(), refractory.get(),
                noise.get(), epsilon.get(), seed.get());
        image = new float[geometry.pixels()];
        frameSum = new float[geometry.pixels()];
        frameTmp = new float[geometry.pixels()];
        labels = scene.hasLabels() ? new EventLabels() : null;
        imuRng = new java.util.SplittableRandom(seed.get() ^ 0x1A0C0FFEEL);
        tUs = 0;
        batchStartUs = 0;
        frameIndex = 0;
        imuIndex = 0;
        samples = 1;
        scene.render(0, image);
        model.start(image);
    }

    public SensorGeometry geometry() { return geometry; }
    public long durationUs() { return durationUs; }

    /** Per-event labels so far in event order, or null when the scene has none. */
    public EventLabels labels() { return labels; }

    /** Events dropped by the model so far, by reason. */
    public DropCounts dropped() { return model.dropped(); }

    /** The pixel model (thresholds, counts). */
    public EventModel model() { return model; }

    /** Scene renderings used for events so far. */
    public long samples() { return samples; }

    /** Fills {@code into} with the next span; false (and {@code into} empty) after the duration. */
    public boolean next(Batch into) {
        if (model == null) throw new IllegalStateException("call start() first");
        into.clear();
        if (batchStartUs >= durationUs) return false;
        long end = Math.min(durationUs, batchStartUs + batchUs.get());
        while (tUs < end) {
            double t1 = Math.min(end, tUs + stepUs(tUs));
            scene.render(t1, image);
            if (labels != null) scene.labelInterval(tUs, t1);
            model.step(tUs, t1, image, into.events(), scene, labels);
            tUs = t1;
            samples++;
        }
        addFrames(into, batchStartUs, end);
        addImu(into, batchStartUs, end);
        batchStartUs = end;
        return true;
    }

    /** Runs to the end, handing each batch (reused between calls) to {@code sink}. */
    public void run(SensorGeometry g, long durationUs, Consumer<Batch> sink) {
        start(g, durationUs);
        Batch b = new Batch();
        while (next(b)) sink.accept(b);
    }

    private double stepUs(double t) {
        double step = maxStepUs.get();
        double v = scene.maxSpeedPxPerS(t);
        if (v > 0) {
            step = Math.min(step, maxStepPx.get() / v * 1e6);
            // the speed may grow within the step (accelerating scenes): take the larger bound
            double v2 = scene.maxSpeedPxPerS(t + step);
            if (v2 > v) step = Math.min(step, maxStepPx.get() / v2 * 1e6);
        }
        return Math.max(step, 0.05);
    }

    private void addFrames(Batch into, long from, long to) {
        double rate = frameRate.get();
        if (rate <= 0) return;
        double period = 1e6 / rate;
        long exp = exposure.get();
        while (true) {
            long ts = Math.round((frameIndex + 0.5) * period);
            if (ts >= to) return;
            if (ts >= from) into.frames().add(renderFrame(ts, exp));
            frameIndex++;
        }
    }

    /** The average of the scene over [ts − exp/2, ts + exp/2], sampled at the event step. */
    private Frame renderFrame(long ts, long exp) {
        long es = ts - exp / 2;
        long ee = es + exp;
        java.util.Arrays.fill(frameSum, 0);
        double t = es;
        // midpoint rule over sub-intervals no longer than the event sampling step
        while (t < ee) {
            double dt = Math.min(ee - t, stepUs(t));
            scene.render(t + dt / 2, frameTmp);
            float w = (float) dt;
            for (int i = 0; i < frameTmp.length; i++) frameSum[i] += w * frameTmp[i];
            t += dt;
        }
        byte[] px = new byte[frameSum.length];
        double scale = 255.0 / (exp * frameWhite.get());
        for (int i = 0; i < px.length; i++) {
            long v = Math.round(frameSum[i] * scale);
            px[i] = (byte) Math.max(0, Math.min(255, v));
        }
        return Frame.of8Bit(ts, es, ee, geometry.width(), geometry.height(), 1, 0, 0, px);
    }

    private void addImu(Batch into, long from, long to) {
        double rate = imuRate.get();
        if (rate <= 0) return;
        double period = 1e6 / rate;
        double gn = gyroNoise.get();
        double gb = gyroBias.get();
        double an = accelNoise.get();
        while (true) {
            long ts = Math.round(imuIndex * period);
            if (ts >= to) return;
            if (ts >= from) {
                scene.imu(ts, imuValues);
                double[] v = imuValues;
                for (int c = 0; c < 6; c++) {
                    double sd = c < 3 ? an : gn;
                    if (sd > 0) v[c] += sd * EventModel.gaussian(imuRng);
                    if (c >= 3) v[c] += gb;
                }
                into.imu().add(ts, (float) v[0], (float) v[1], (float) v[2], (float) v[3], (float) v[4], (float) v[5], 25f);
            }
            imuIndex++;
        }
    }
}
