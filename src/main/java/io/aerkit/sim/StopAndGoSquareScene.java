package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * {@code stop-and-go-square}: a dark square moved slowly by hand in front of a DVS128: it moves for
 * about {@code moveS} at a peak speed drawn from [{@code minSpeedPxPerS}, {@code maxSpeedPxPerS}],
 * pauses for {@code pauseS}, and moves again in a direction that drifts from one move to the next
 * (turned by up to ±60°, towards the sensor's centre when the move would leave the view), turning
 * slightly ({@code rotationDeg} at most per move). Each move's speed rises and falls smoothly
 * (displacement D·(1 − cos πτ/T)/2). The moves are drawn from the seed at {@link #prepare}, so the
 * scene is a pure function of time. Meant with the simulator's {@code thresholdSigma=0.05
 * noiseRateHz=0.2} (docs/simulator.md): about 10 k events/s, as on a hand-held real recording.
 *
 * <p>Truth: {@link EdgeTruth} with ids 0–3 for the square's four sides; {@link MotionTruth} with the
 * square's centre as model origin.
 */
public final class StopAndGoSquareScene extends AbstractScene implements EdgeTruth, MotionTruth {
    private final DoubleParam side = params.doubleParam("sidePx", 40, 2, 10000, "px", "side of the square");
    private final DoubleParam minSpeed = params.doubleParam("minSpeedPxPerS", 30, 0, 100000, "px/s", "smallest peak speed of a move");
    private final DoubleParam maxSpeed = params.doubleParam("maxSpeedPxPerS", 50, 0, 100000, "px/s", "largest peak speed of a move");
    private final DoubleParam move = params.doubleParam("moveS", 1.0, 0.01, 100, "s", "duration of one move");
    private final DoubleParam pause = params.doubleParam("pauseS", 0.5, 0, 100, "s", "pause between two moves");
    private final DoubleParam rotation = params.doubleParam("rotationDeg", 4, 0, 90, "°", "largest turn of the square in one move");
    private final DoubleParam white = params.doubleParam("white", 1.0, 0, 10, "", "background intensity");
    private final DoubleParam black = params.doubleParam("black", 0.45, 0, 10, "", "square intensity");

    /** Moves drawn ahead; the last one's end holds still after them. */
    private static final int MOVES = 4096;
    private double moveUs;
    private double cycleUs;
    private double halfSide;
    /** Per move: start position and angle, displacement and turn, peak speed bound. */
    private double[] x0, y0, a0, dx, dy, da, vPeak;
    private float bg;
    private float weight;
    private CoverageRaster raster;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public StopAndGoSquareScene() {
        super("stop-and-go-square", "a dark square moved slowly by hand, stop and go, drifting and turning slightly (DVS128)");
    }

    @Override
    public SensorGeometry defaultGeometry() { return SensorGeometry.DVS128; }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        halfSide = side.get() / 2;
        moveUs = move.get() * 1e6;
        cycleUs = moveUs + pause.get() * 1e6;
        bg = (float) white.get();
        weight = (float) (black.get() - white.get());
        raster = new CoverageRaster(g.width(), g.height());
        x0 = new double[MOVES]; y0 = new double[MOVES]; a0 = new double[MOVES];
        dx = new double[MOVES]; dy = new double[MOVES]; da = new double[MOVES]; vPeak = new double[MOVES];
        Random rnd = new Random(seed ^ 0x5709A7D5L);
        double cx = (g.width() - 1) / 2.0, cy = (g.height() - 1) / 2.0;
        // the centre stays where the whole square (any angle) is in view, 2 px inside
        double r = halfSide * Math.sqrt(2) + 2;
        double loX = Math.min(cx, r), hiX = Math.max(cx, g.width() - 1 - r);
        double loY = Math.min(cy, r), hiY = Math.max(cy, g.height() - 1 - r);
        double x = cx, y = cy, a = 0, dir = rnd.nextDouble() * 2 * Math.PI;
        double T = move.get();
        for (int k = 0; k < MOVES; k++) {
            double v = minSpeed.get() + rnd.nextDouble() * (maxSpeed.get() - minSpeed.get());
            // peak speed D·π/(2T) of the smooth profile
            double d = 2 * T * v / Math.PI;
            dir += Math.toRadians(-60 + 120 * rnd.nextDouble());
            double ex = x + d * Math.cos(dir), ey = y + d * Math.sin(dir);
            if (ex < loX || ex > hiX || ey < loY || ey > hiY) {
                dir = Math.atan2(cy - y, cx - x) + Math.toRadians(-45 + 90 * rnd.nextDouble());
                ex = Math.max(loX, Math.min(hiX, x + d * Math.cos(dir)));
                ey = Math.max(loY, Math.min(hiY, y + d * Math.sin(dir)));
            }
            double turn = Math.toRadians(rotation.get() * (2 * rnd.nextDouble() - 1));
            x0[k] = x; y0[k] = y; a0[k] = a;
            dx[k] = ex - x; dy[k] = ey - y; da[k] = turn;
            vPeak[k] = (Math.hypot(dx[k], dy[k]) + Math.abs(turn) * halfSide * Math.sqrt(2)) * Math.PI / (2 * moveUs) * 1e6;
            x = ex; y = ey; a += turn;
        }
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        double t = Math.max(0, tUs);
        int k = (int) Math.min(MOVES - 1, Math.floor(t / cycleUs));
        double tau = t - k * cycleUs;
        double f, fv;
        if (tau >= moveUs || t >= MOVES * cycleUs) {
            f = 1;
            fv = 0;
        } else {
            f = 0.5 * (1 - Math.cos(Math.PI * tau / moveUs));
            fv = 0.5 * Math.PI / moveUs * 1e6 * Math.sin(Math.PI * tau / moveUs);
        }
        return new RigidMotion(a0[k] + f * da[k], x0[k] + f * dx[k], y0[k] + f * dy[k], fv * da[k], fv * dx[k], fv * dy[k]);
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        Shapes.rect(motionAt(tUs), 0, 0, halfSide, halfSide, xs, ys);
        raster.fillPolygon(xs, ys, 4, weight);
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) {
        int k = (int) Math.min(MOVES - 1, Math.floor(Math.max(0, tUs) / cycleUs));
        return vPeak[k];
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) {
        double[] x = new double[4];
        double[] y = new double[4];
        Shapes.rect(motionAt(tUs), 0, 0, halfSide, halfSide, x, y);
        List<TrueSegment> l = new ArrayList<>(4);
        for (int i = 0; i < 4; i++) l.add(new TrueSegment(i, x[i], y[i], x[(i + 1) % 4], y[(i + 1) % 4]));
        return l;
    }
}
