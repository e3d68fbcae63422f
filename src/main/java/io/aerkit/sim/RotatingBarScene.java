package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.ArrayList;
import java.util.List;

/**
 * {@code rotating-bar}: a black bar on a white disk spinning at a constant angular velocity about
 * the disk's centre (the spinning disk of ELiSeD, Brändli et al. 2016). The bar is centred on the
 * disk, so it turns about its own midpoint.
 *
 * <p>Truth: {@link EdgeTruth} with ids 0 and 1 the long sides (model y = −w/2 and +w/2), 2 and 3 the
 * ends (model x = −l/2 and +l/2); {@link MotionTruth} with the rotation angle and the fixed centre.
 * Only the bar moves; the disk is rotation-invariant and produces no events.
 */
public final class RotatingBarScene extends AbstractScene implements EdgeTruth, MotionTruth {
    private static final int DISK_VERTICES = 720;

    private final DoubleParam speed = params.doubleParam("speedDegPerS", 180, -20000, 20000, "°/s",
            "angular velocity (positive turns +x towards +y, clockwise as displayed)");
    private final DoubleParam startAngle = params.doubleParam("startAngleDeg", 0, -360, 360, "°", "bar angle at t = 0");
    private final DoubleParam barLength = params.doubleParam("barLengthPx", 140, 2, 10000, "px", "bar length (at most the disk diameter)");
    private final DoubleParam barWidth = params.doubleParam("barWidthPx", 10, 0.5, 1000, "px", "bar width");
    private final DoubleParam diskRadius = params.doubleParam("diskRadiusPx", 80, 1, 10000, "px", "radius of the white disk");
    private final DoubleParam centreX = params.doubleParam("centreX", -1, -1, 32767, "px", "rotation centre x (−1: sensor centre)");
    private final DoubleParam centreY = params.doubleParam("centreY", -1, -1, 32767, "px", "rotation centre y (−1: sensor centre)");
    private final DoubleParam white = params.doubleParam("white", 1.0, 0, 10, "", "disk intensity");
    private final DoubleParam black = params.doubleParam("black", 0.1, 0, 10, "", "bar intensity");
    private final DoubleParam background = params.doubleParam("background", 0.3, 0, 10, "", "intensity outside the disk");

    private double omegaRadPerUs;
    private double angle0;
    private double halfLength;
    private double halfWidth;
    private double cx;
    private double cy;
    private float barWeight;
    private float[] staticImage;
    private CoverageRaster raster;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public RotatingBarScene() {
        super("rotating-bar", "black bar on a white disk spinning at a constant rate (ELiSeD's spinning disk)");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        omegaRadPerUs = Math.toRadians(speed.get()) * 1e-6;
        angle0 = Math.toRadians(startAngle.get());
        halfLength = barLength.get() / 2;
        halfWidth = barWidth.get() / 2;
        if (Math.hypot(halfLength, halfWidth) > diskRadius.get() + 1e-9) {
            throw new IllegalArgumentException(name() + ": the bar (" + barLength.get() + " × " + barWidth.get()
                    + " px) must fit inside the disk of radius " + diskRadius.get() + " px");
        }
        cx = centreX.get() < 0 ? (g.width() - 1) / 2.0 : centreX.get();
        cy = centreY.get() < 0 ? (g.height() - 1) / 2.0 : centreY.get();
        barWeight = (float) (black.get() - white.get());
        raster = new CoverageRaster(g.width(), g.height());
        staticImage = new float[g.pixels()];
        fill(staticImage, (float) background.get());
        double[] dx = new double[DISK_VERTICES];
        double[] dy = new double[DISK_VERTICES];
        Shapes.disk(cx, cy, Shapes.equalAreaRadius(diskRadius.get(), DISK_VERTICES), DISK_VERTICES, dx, dy);
        raster.fillPolygon(dx, dy, DISK_VERTICES, white.get() - background.get());
        raster.addTo(staticImage);
    }

    @Override
    public void render(double tUs, float[] image) {
        System.arraycopy(staticImage, 0, image, 0, staticImage.length);
        Shapes.rect(motionAt(tUs), 0, 0, halfLength, halfWidth, xs, ys);
        raster.fillPolygon(xs, ys, 4, barWeight);
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) {
        return Math.abs(omegaRadPerUs) * 1e6 * Math.hypot(halfLength, halfWidth);
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        return new RigidMotion(angle0 + omegaRadPerUs * tUs, cx, cy, omegaRadPerUs * 1e6, 0, 0);
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) {
        double[] x = new double[4];
        double[] y = new double[4];
        Shapes.rect(motionAt(tUs), 0, 0, halfLength, halfWidth, x, y);
        List<TrueSegment> l = new ArrayList<>(4);
        l.add(new TrueSegment(0, x[0], y[0], x[1], y[1]));
        l.add(new TrueSegment(1, x[3], y[3], x[2], y[2]));
        l.add(new TrueSegment(2, x[0], y[0], x[3], y[3]));
        l.add(new TrueSegment(3, x[1], y[1], x[2], y[2]));
        return l;
    }
}
