package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;

import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * {@code scattered-blobs}: a few textured squares ("blobs"), each moving its own way, over a
 * sparse background of small bright dots translating as the camera's ego-motion would make them
 * (the multi-object case of motion segmentation). Everything wraps around, so any duration keeps
 * every blob in view most of the time. Blob k (1-based) is drawn over blobs before it.
 *
 * <p>Labels: k for events at pixels blob k touches (coverage > 0) at either end of the sample
 * interval (the front-most blob when several do), 0 for the background. Blob velocities are fixed
 * per index (see {@link #VELOCITIES}); their start positions and textures come from the seed.
 */
public final class ScatteredBlobsScene extends AbstractScene {
    /** Blob velocities (px/s), by blob index. */
    static final double[][] VELOCITIES = {{-60, 50}, {70, -45}, {-35, -75}, {85, 60}, {0, 90}, {-90, 0}};

    private final IntParam blobs = params.intParam("blobs", 3, 1, VELOCITIES.length, "", "number of moving blobs");
    private final DoubleParam blobSize = params.doubleParam("blobSizePx", 30, 4, 1000, "px", "side of each blob");
    private final IntParam dots = params.intParam("backgroundDots", 60, 0, 10000, "", "number of background dots");
    private final DoubleParam dotSize = params.doubleParam("dotSizePx", 4, 1, 100, "px", "side of each background dot");
    private final DoubleParam bgVx = params.doubleParam("backgroundVxPxPerS", 40, -100000, 100000, "px/s", "background (ego-motion) velocity x");
    private final DoubleParam bgVy = params.doubleParam("backgroundVyPxPerS", 10, -100000, 100000, "px/s", "background velocity y");
    private final DoubleParam speedScale = params.doubleParam("blobSpeedScale", 1, 0, 100, "", "factor on every blob velocity");

    private int k;
    private double half;
    private double[] bx0;
    private double[] by0;
    private double[] bvx;
    private double[] bvy;
    private Texture[] textures;
    private float[] base;
    private double[] dx;
    private double[] dy;
    private double dotHalf;
    private double periodX;
    private double periodY;
    private double margin;
    private double gvx;
    private double gvy;
    private double speed;
    private CoverageRaster raster;
    private float[] cov;
    private float[] img;
    private byte[] labelMap;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public ScatteredBlobsScene() {
        super("scattered-blobs", "a few textured blobs moving different ways over a sparse background of dots (ego-motion)");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        SplittableRandom rng = new SplittableRandom(seed ^ 0xB10B5L);
        k = blobs.get();
        half = blobSize.get() / 2;
        margin = half * Math.sqrt(2) + 1;
        periodX = g.width() + 2 * margin;
        periodY = g.height() + 2 * margin;
        bx0 = new double[k];
        by0 = new double[k];
        bvx = new double[k];
        bvy = new double[k];
        textures = new Texture[k];
        base = new float[k];
        double s = speedScale.get();
        speed = Math.hypot(bgVx.get(), bgVy.get());
        for (int i = 0; i < k; i++) {
            // start positions spread over the sensor: one per vertical band, random height
            bx0[i] = (i + 0.5) * g.width() / k + (rng.nextDouble() - 0.5) * 10;
            by0[i] = half + rng.nextDouble() * Math.max(1, g.height() - 2 * half);
            bvx[i] = VELOCITIES[i][0] * s * 1e-6;
            bvy[i] = VELOCITIES[i][1] * s * 1e-6;
            speed = Math.max(speed, Math.hypot(VELOCITIES[i][0], VELOCITIES[i][1]) * s);
            int cells = Math.max(1, (int) Math.floor(blobSize.get() / 8));
            textures[i] = new Texture(-half, -half, cells, cells, blobSize.get() / cells, 0.12, rng);
            base[i] = (float) (0.12 + 0.06 * i);
        }
        int nd = dots.get();
        dotHalf = dotSize.get() / 2;
        dx = new double[nd];
        dy = new double[nd];
        for (int i = 0; i < nd; i++) {
            dx[i] = rng.nextDouble() * g.width();
            dy[i] = rng.nextDouble() * g.height();
        }
        gvx = bgVx.get() * 1e-6;
        gvy = bgVy.get() * 1e-6;
        raster = new CoverageRaster(g.width(), g.height());
        cov = new float[g.pixels()];
        img = new float[g.pixels()];
        labelMap = new byte[g.pixels()];
    }

    private static double wrap(double v, double p) {
        double r = v % p;
        return r < 0 ? r + p : r;
    }

    /** Blob i's rigid motion at {@code tUs} (centre; no rotation). */
    RigidMotion blobAt(int i, double tUs) {
        double x = wrap(bx0[i] + bvx[i] * tUs + margin, periodX) - margin;
        double y = wrap(by0[i] + bvy[i] * tUs + margin, periodY) - margin;
        return new RigidMotion(0, x, y, 0, bvx[i] * 1e6, bvy[i] * 1e6);
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, 0.35f);
        double ox = gvx * tUs;
        double oy = gvy * tUs;
        double pw = width + 2 * dotHalf + 2;
        double ph = height + 2 * dotHalf + 2;
        for (int i = 0; i < dx.length; i++) {
            double x = wrap(dx[i] + ox + dotHalf + 1, pw) - dotHalf - 1;
            double y = wrap(dy[i] + oy + dotHalf + 1, ph) - dotHalf - 1;
            raster.fillRect(x - dotHalf, y - dotHalf, x + dotHalf, y + dotHalf, 0.5);
        }
        raster.addTo(image);
        for (int i = 0; i < k; i++) {
            RigidMotion m = blobAt(i, tUs);
            Shapes.rect(m, 0, 0, half, half, xs, ys);
            raster.fillPolygon(xs, ys, 4, 1);
            raster.addTo(cov);
            raster.fillPolygon(xs, ys, 4, base[i]);
            textures[i].draw(raster, m, 0, 0, 0, 1);
            raster.addTo(img);
            int r0 = Math.max(0, (int) Math.floor(m.tyPx() - half) - 2);
            int r1 = Math.min(height - 1, (int) Math.ceil(m.tyPx() + half) + 2);
            for (int p = r0 * width, e = (r1 + 1) * width; p < e && r0 <= r1; p++) {
                float c = cov[p];
                if (c != 0) image[p] = image[p] * (1 - c) + img[p];
                cov[p] = 0;
                img[p] = 0;
            }
        }
    }

    @Override
    public double maxSpeedPxPerS(double tUs) { return speed; }

    @Override public boolean hasLabels() { return true; }

    @Override
    public java.util.List<String> labelMeanings() {
        java.util.List<String> m = new java.util.ArrayList<>();
        m.add("background");
        for (int i = 1; i <= blobs.get(); i++) m.add("blob " + i);
        return m;
    }

    @Override
    public void labelInterval(double t0Us, double t1Us) {
        Arrays.fill(labelMap, (byte) 0);
        for (int i = 0; i < k; i++) {
            for (double t : new double[]{t0Us, t1Us}) {
                Shapes.rect(blobAt(i, t), 0, 0, half, half, xs, ys);
                raster.fillPolygon(xs, ys, 4, 1);
            }
            raster.addTo(cov);
            for (int p = 0; p < cov.length; p++) {
                if (cov[p] > 1e-6f) labelMap[p] = (byte) (i + 1);
                cov[p] = 0;
            }
        }
    }

    @Override
    public int label(int pixel) { return labelMap[pixel]; }
}
