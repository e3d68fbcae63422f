package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.List;

/**
 * {@code flicker-bars}: the {@code translating-bars} scene (its defaults: horizontal bars of 70 and
 * 130 px moving down) beside two round lamps that flicker like mains-powered lights: bright most of
 * the period, a sharp dip once per period (a raised-cosine dip of {@code dipUs} to
 * {@code 1 − lampDepth} of the lamp's brightness), at {@code lampHz}, the second lamp a third of a
 * period after the first. Every pixel of a lamp fires at once at each dip (OFF, then ON as the light
 * recovers), so a lamp holds no level line, only bursts. The lamps sit at the left and right of the
 * sensor, outside the bars' path.
 *
 * <p>Truth: {@link EdgeTruth}: the bars' edges only (ids as in {@code translating-bars}), and
 * their {@link MotionTruth}; labels:
 * 1 for events at a lamp's pixels, 0 for the rest.
 */
public final class FlickerBarsScene extends AbstractScene implements EdgeTruth, MotionTruth {
    private final DoubleParam speed = params.doubleParam("speedPxPerS", 200, 0, 100000, "px/s", "the bars' translation speed");
    private final DoubleParam lampHz = params.doubleParam("lampHz", 100, 0.1, 10000, "Hz", "flicker frequency of the lamps");
    private final DoubleParam depth = params.doubleParam("lampDepth", 0.5, 0, 0.99, "", "depth of the dip (fraction of the lamp's brightness)");
    private final DoubleParam dip = params.doubleParam("dipUs", 1500, 10, 1_000_000, "µs", "duration of the dip");
    private final DoubleParam radius = params.doubleParam("lampRadiusPx", 9, 1, 1000, "px", "radius of each lamp");
    private final DoubleParam bright = params.doubleParam("lampBright", 3, 0, 100, "", "lamp intensity outside its dips");

    private final TranslatingBarsScene bars = new TranslatingBarsScene();
    private double periodUs;
    private double dipUs;
    private double lampDepth;
    private double lampLevel;
    private double[] lampX;
    private double lampY;
    private double[] phaseUs;
    private double r;
    private double barsSpeed;
    private CoverageRaster raster;
    private boolean[] lampPixel;
    private static final int SIDES = 48;
    private final double[] xs = new double[SIDES];
    private final double[] ys = new double[SIDES];

    public FlickerBarsScene() {
        super("flicker-bars", "translating bars beside two lamps flickering at 100 Hz; truth: the bars' edges only");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        bars.parameters().set("speedPxPerS", Double.toString(speed.get()));
        bars.prepare(g, seed);
        barsSpeed = speed.get();
        periodUs = 1e6 / lampHz.get();
        dipUs = Math.min(dip.get(), periodUs);
        lampDepth = depth.get();
        lampLevel = bright.get();
        r = Shapes.equalAreaRadius(radius.get(), SIDES);
        double margin = radius.get() + 4;
        lampX = new double[]{margin, g.width() - 1 - margin};
        lampY = (g.height() - 1) / 2.0;
        phaseUs = new double[]{0, periodUs / 3};
        raster = new CoverageRaster(g.width(), g.height());
        lampPixel = new boolean[g.pixels()];
        float[] cover = new float[g.pixels()];
        for (double lx : lampX) {
            Shapes.disk(lx, lampY, r, SIDES, xs, ys);
            raster.fillPolygon(xs, ys, SIDES, 1);
        }
        raster.addTo(cover);
        for (int i = 0; i < cover.length; i++) lampPixel[i] = cover[i] > 1e-6;
    }

    /** The lamp's brightness factor at tUs: 1, but a raised-cosine dip to 1 − depth at the start of each period. */
    private double flicker(double tUs, double phase) {
        double u = (tUs - phase) % periodUs;
        if (u < 0) u += periodUs;
        if (u >= dipUs) return 1;
        return 1 - lampDepth * 0.5 * (1 - Math.cos(2 * Math.PI * u / dipUs));
    }

    @Override
    public void render(double tUs, float[] image) {
        bars.render(tUs, image);
        for (int k = 0; k < 2; k++) {
            Shapes.disk(lampX[k], lampY, r, SIDES, xs, ys);
            // the lamp replaces the white background (intensity 1 of translating-bars)
            raster.fillPolygon(xs, ys, SIDES, lampLevel * flicker(tUs, phaseUs[k]) - 1);
        }
        raster.addTo(image);
    }

    /**
     * The bars' speed, and during a dip (and 0.2 ms before it) the speed that makes the simulator
     * sample the dip finely: its default 0.25 px steps then mean at most 50 µs, some 30 samples per dip.
     */
    @Override
    public double maxSpeedPxPerS(double tUs) {
        for (double ph : phaseUs) {
            double u = (tUs - ph + 200) % periodUs;
            if (u < 0) u += periodUs;
            if (u <= dipUs + 200) return Math.max(barsSpeed, 5000);
        }
        return barsSpeed;
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) { return bars.edgesAt(tUs); }

    /** The bars' motion (as in {@code translating-bars}). */
    @Override
    public RigidMotion motionAt(double tUs) { return bars.motionAt(tUs); }

    @Override public boolean hasLabels() { return true; }

    @Override
    public int label(int pixel) { return lampPixel[pixel] ? 1 : 0; }
}
