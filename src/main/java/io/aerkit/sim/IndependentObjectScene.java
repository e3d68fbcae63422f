package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.SplittableRandom;

/**
 * {@code independent-object}: a textured background translating as the camera's ego-motion would
 * make it, and a textured dark square moving another way in front of it (the motion-segmentation
 * case of EMSGC, Zhou et al. 2021). Both wrap around, so any duration keeps both in view.
 *
 * <p>Labels: 1 for events at pixels the object touches (coverage > 0) at either end of the
 * sample interval, which includes the pixels it uncovers; 0 for the background. Truth:
 * {@link MotionTruth} is the object's motion (centre and velocity), {@link #backgroundMotionAt}
 * the background's, {@link #objectCornersAt} the object's corners.
 *
 * <p>Rendering is exact except where an object edge and a background texture edge cross the same
 * pixel: there the occluded background is taken as the pixel's average (painter's compositing).
 */
public final class IndependentObjectScene extends AbstractScene implements MotionTruth {
    private final DoubleParam bgVx = params.doubleParam("backgroundVxPxPerS", 80, -100000, 100000, "px/s", "background (ego-motion) velocity x");
    private final DoubleParam bgVy = params.doubleParam("backgroundVyPxPerS", 0, -100000, 100000, "px/s", "background velocity y");
    private final DoubleParam objVx = params.doubleParam("objectVxPxPerS", -60, -100000, 100000, "px/s", "object velocity x");
    private final DoubleParam objVy = params.doubleParam("objectVyPxPerS", 50, -100000, 100000, "px/s", "object velocity y");
    private final DoubleParam objSize = params.doubleParam("objectSizePx", 48, 4, 10000, "px", "side of the square object");
    private final DoubleParam objX = params.doubleParam("objectStartX", 80, -100000, 100000, "px", "object centre x at t = 0");
    private final DoubleParam objY = params.doubleParam("objectStartY", 60, -100000, 100000, "px", "object centre y at t = 0");
    private final DoubleParam cellPx = params.doubleParam("textureCellPx", 16, 4, 1000, "px", "cell size of the background texture");
    private final DoubleParam objBase = params.doubleParam("objectIntensity", 0.15, 0, 10, "", "object base intensity");
    private final DoubleParam bgBase = params.doubleParam("backgroundIntensity", 0.5, 0, 10, "", "background base intensity");

    private Texture background;
    private Texture objectTexture;
    private double periodX;
    private double periodY;
    private double cell;
    private double half;
    private double objPeriodX;
    private double objPeriodY;
    private double objMargin;
    private float bg;
    private float objIntensity;
    private double bvx;
    private double bvy;
    private double ovx;
    private double ovy;
    private double ox0;
    private double oy0;
    private double speed;
    private CoverageRaster raster;
    private float[] objCov;
    private float[] objImg;
    private float[] labelCov;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public IndependentObjectScene() {
        super("independent-object", "textured background translating (ego-motion) and a square object moving another way");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        SplittableRandom rng = new SplittableRandom(seed ^ 0x5EED0B1EC7L);
        cell = cellPx.get();
        int cols = (int) Math.ceil((g.width() + 2 * cell) / cell);
        int rows = (int) Math.ceil((g.height() + 2 * cell) / cell);
        periodX = cols * cell;
        periodY = rows * cell;
        background = new Texture(0, 0, cols, rows, cell, 0.35, rng);
        half = objSize.get() / 2;
        int objCells = Math.max(1, (int) Math.floor(objSize.get() / 8));
        objectTexture = new Texture(-half, -half, objCells, objCells, objSize.get() / objCells, 0.12, rng);
        objMargin = half * Math.sqrt(2) + 1;
        objPeriodX = g.width() + 2 * objMargin;
        objPeriodY = g.height() + 2 * objMargin;
        bg = (float) bgBase.get();
        objIntensity = (float) objBase.get();
        bvx = bgVx.get() * 1e-6;
        bvy = bgVy.get() * 1e-6;
        ovx = objVx.get() * 1e-6;
        ovy = objVy.get() * 1e-6;
        ox0 = objX.get();
        oy0 = objY.get();
        speed = Math.max(Math.hypot(bgVx.get(), bgVy.get()), Math.hypot(objVx.get(), objVy.get()));
        raster = new CoverageRaster(g.width(), g.height());
        objCov = new float[g.pixels()];
        objImg = new float[g.pixels()];
        labelCov = new float[g.pixels()];
        labelRow0 = 0;
        labelRow1 = -1;
    }

    /** The background's translation at {@code tUs} (texture origin; no rotation). */
    public RigidMotion backgroundMotionAt(double tUs) {
        return new RigidMotion(0, bvx * tUs, bvy * tUs, 0, bvx * 1e6, bvy * 1e6);
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        double x = wrap(ox0 + ovx * tUs + objMargin, objPeriodX) - objMargin;
        double y = wrap(oy0 + ovy * tUs + objMargin, objPeriodY) - objMargin;
        return new RigidMotion(0, x, y, 0, ovx * 1e6, ovy * 1e6);
    }

    /** The object's corners at {@code tUs}: x0, y0, ... x3, y3 (top-left, top-right, bottom-right, bottom-left). */
    public double[] objectCornersAt(double tUs) {
        double[] x = new double[4];
        double[] y = new double[4];
        Shapes.rect(motionAt(tUs), 0, 0, half, half, x, y);
        return new double[]{x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3]};
    }

    private static double wrap(double v, double p) {
        double r = v % p;
        return r < 0 ? r + p : r;
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        background.draw(raster, backgroundMotionAt(tUs), periodX, periodY, cell, 1);
        raster.addTo(image);
        RigidMotion m = motionAt(tUs);
        Shapes.rect(m, 0, 0, half, half, xs, ys);
        raster.fillPolygon(xs, ys, 4, 1);
        raster.addTo(objCov);
        raster.fillPolygon(xs, ys, 4, objIntensity);
        objectTexture.draw(raster, m, 0, 0, 0, 1);
        raster.addTo(objImg);
        // only the rows the object touches hold coverage; composite them and clear them for the next call
        int r0 = Math.max(0, (int) Math.floor(min(ys)) - 1);
        int r1 = Math.min(height - 1, (int) Math.ceil(max(ys)) + 1);
        for (int i = r0 * width, e = (r1 + 1) * width; i < e && r0 <= r1; i++) {
            float c = objCov[i];
            if (c != 0) image[i] = image[i] * (1 - c) + objImg[i];
            objCov[i] = 0;
            objImg[i] = 0;
        }
    }

    private static double min(double[] v) { return Math.min(Math.min(v[0], v[1]), Math.min(v[2], v[3])); }

    private static double max(double[] v) { return Math.max(Math.max(v[0], v[1]), Math.max(v[2], v[3])); }

    @Override
    public double maxSpeedPxPerS(double tUs) { return speed; }

    @Override public boolean hasLabels() { return true; }

    @Override
    public void labelInterval(double t0Us, double t1Us) {
        if (labelRow0 <= labelRow1) java.util.Arrays.fill(labelCov, labelRow0 * width, (labelRow1 + 1) * width, 0);
        Shapes.rect(motionAt(t0Us), 0, 0, half, half, xs, ys);
        raster.fillPolygon(xs, ys, 4, 1);
        double lo = min(ys);
        double hi = max(ys);
        Shapes.rect(motionAt(t1Us), 0, 0, half, half, xs, ys);
        raster.fillPolygon(xs, ys, 4, 1);
        raster.addTo(labelCov);
        labelRow0 = Math.max(0, (int) Math.floor(Math.min(lo, min(ys))) - 1);
        labelRow1 = Math.min(height - 1, (int) Math.ceil(Math.max(hi, max(ys))) + 1);
    }

    private int labelRow0 = 0;
    private int labelRow1 = -1;

    @Override
    public int label(int pixel) { return labelCov[pixel] > 1e-6f ? 1 : 0; }
}
