package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.ArrayList;
import java.util.List;

/**
 * {@code translating-bars}: two parallel black bars of about 70 and 130 px on a white background,
 * translating at a constant velocity (the rolling barrel of ELiSeD, Brändli et al. 2016). By
 * default the bars are horizontal and move down, perpendicular to their length, and at t = 0 the
 * pair is centred on the sensor.
 *
 * <p>The motion is periodic: once the pair has left the sensor it re-enters from the other side
 * (the period is chosen so that the jump happens while both bars are wholly outside the view), so
 * recordings of any duration keep showing bars.
 *
 * <p>Truth: {@link EdgeTruth} with ids 0–3 for the short bar (0, 1 long sides, 2, 3 ends) and 4–7 for
 * the long bar; {@link MotionTruth} with the pair's centre as model origin, the bar angle as the
 * (constant) rotation, and the velocity.
 */
public final class TranslatingBarsScene extends AbstractScene implements EdgeTruth, MotionTruth {
    private final DoubleParam speed = params.doubleParam("speedPxPerS", 200, 0, 100000, "px/s", "translation speed");
    private final DoubleParam direction = params.doubleParam("directionDeg", 90, -360, 360, "°",
            "direction of motion in the image (0 = +x right, 90 = +y down)");
    private final DoubleParam barAngle = params.doubleParam("barAngleDeg", 0, -360, 360, "°", "orientation of the bars (0 = horizontal)");
    private final DoubleParam shortLength = params.doubleParam("shortBarPx", 70, 2, 10000, "px", "length of the short bar");
    private final DoubleParam longLength = params.doubleParam("longBarPx", 130, 2, 10000, "px", "length of the long bar");
    private final DoubleParam barWidth = params.doubleParam("barWidthPx", 10, 0.5, 1000, "px", "width of both bars");
    private final DoubleParam gap = params.doubleParam("gapPx", 50, 0, 10000, "px", "distance between the bars' centre lines");
    private final DoubleParam start = params.doubleParam("startPx", 0, -100000, 100000, "px",
            "position of the pair along the direction of motion at t = 0 (0 = sensor centre)");
    private final DoubleParam white = params.doubleParam("white", 1.0, 0, 10, "", "background intensity");
    private final DoubleParam black = params.doubleParam("black", 0.1, 0, 10, "", "bar intensity");

    private double startPx;
    private double vx;
    private double vy;
    private double vPxPerUs;
    private double dirX;
    private double dirY;
    private double periodPx;
    private double cx;
    private double cy;
    private double angle;
    private double halfWidth;
    private double[] barCentreY;
    private double[] barHalfLength;
    private float bg;
    private float weight;
    private CoverageRaster raster;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public TranslatingBarsScene() {
        super("translating-bars", "two parallel black bars (~70 and ~130 px) translating (ELiSeD's rolling barrel)");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        double d = Math.toRadians(direction.get());
        dirX = Math.cos(d);
        dirY = Math.sin(d);
        vPxPerUs = speed.get() * 1e-6;
        startPx = start.get();
        vx = speed.get() * dirX;
        vy = speed.get() * dirY;
        angle = Math.toRadians(barAngle.get());
        halfWidth = barWidth.get() / 2;
        barCentreY = new double[]{-gap.get() / 2, gap.get() / 2};
        barHalfLength = new double[]{shortLength.get() / 2, longLength.get() / 2};
        cx = (g.width() - 1) / 2.0;
        cy = (g.height() - 1) / 2.0;
        // half extents along the motion of the sensor and of the pair (bounding radius)
        double viewHalf = 0.5 * (Math.abs(dirX) * g.width() + Math.abs(dirY) * g.height());
        double pairHalf = Math.hypot(Math.max(barHalfLength[0], barHalfLength[1]), gap.get() / 2 + halfWidth);
        periodPx = 2 * (viewHalf + pairHalf) + 2;
        bg = (float) white.get();
        weight = (float) (black.get() - white.get());
        raster = new CoverageRaster(g.width(), g.height());
    }

    /** Signed position of the pair along the motion, wrapped into [−P/2, P/2). */
    private double along(double tUs) {
        double s = startPx + vPxPerUs * tUs + periodPx / 2;
        s %= periodPx;
        if (s < 0) s += periodPx;
        return s - periodPx / 2;
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        RigidMotion m = motionAt(tUs);
        for (int b = 0; b < 2; b++) {
            Shapes.rect(m, 0, barCentreY[b], barHalfLength[b], halfWidth, xs, ys);
            raster.fillPolygon(xs, ys, 4, weight);
        }
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) { return vPxPerUs * 1e6; }

    @Override
    public RigidMotion motionAt(double tUs) {
        double s = along(tUs);
        return new RigidMotion(angle, cx + s * dirX, cy + s * dirY, 0, vx, vy);
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) {
        RigidMotion m = motionAt(tUs);
        double[] x = new double[4];
        double[] y = new double[4];
        List<TrueSegment> l = new ArrayList<>(8);
        for (int b = 0; b < 2; b++) {
            Shapes.rect(m, 0, barCentreY[b], barHalfLength[b], halfWidth, x, y);
            int id = 4 * b;
            l.add(new TrueSegment(id, x[0], y[0], x[1], y[1]));
            l.add(new TrueSegment(id + 1, x[3], y[3], x[2], y[2]));
            l.add(new TrueSegment(id + 2, x[0], y[0], x[3], y[3]));
            l.add(new TrueSegment(id + 3, x[1], y[1], x[2], y[2]));
        }
        return l;
    }
}
