package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.BoolParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;

import java.util.ArrayList;
import java.util.List;

/**
 * {@code rotating-star}: a black star on a white background, turning about its centre with a
 * constant angular acceleration from rest up to a top speed, then at that speed (the star of
 * Tedaldi et al. 2016, which reached 1600 °/s). Defaults: 10 points, 1000 °/s², top speed
 * 1800 °/s (reached at 1.8 s; 1600 °/s at 1.6 s).
 *
 * <p>Truth: {@link MotionTruth} (angle θ(t) = ½αt² until the top speed, then linear; centre fixed),
 * {@link VertexTruth} with 2·points vertices alternating tip (even index) and inner corner (odd),
 * tip 0 at the start angle, and {@link EdgeTruth} with edge k joining vertex k to vertex k+1.
 *
 * <p>With {@code cameraRoll} the same images are read as a still star centred on the principal
 * point (the sensor centre) seen by a camera rolling about its optical axis: the star turning by
 * φ(t) in the image is the camera turning by θ = −φ about +z, so the IMU reads ω_z = −dφ/dt (°/s)
 * and gravity's reaction (−sin θ, −cos θ, 0) g, as {@link CameraRotationScene} does. Without it
 * the camera is still and level (the default IMU reading).
 */
public final class RotatingStarScene extends AbstractScene implements MotionTruth, VertexTruth, EdgeTruth {
    private final IntParam points = params.intParam("points", 10, 3, 100, "", "number of star points");
    private final DoubleParam outer = params.doubleParam("outerRadiusPx", 70, 2, 10000, "px", "radius of the tips");
    private final DoubleParam inner = params.doubleParam("innerRadiusPx", 35, 1, 10000, "px", "radius of the inner corners");
    private final DoubleParam accel = params.doubleParam("accelerationDegPerS2", 1000, -1e6, 1e6, "°/s²", "angular acceleration from rest");
    private final DoubleParam topSpeed = params.doubleParam("maxSpeedDegPerS", 1800, 0, 1e5, "°/s", "speed at which the acceleration stops");
    private final DoubleParam startAngle = params.doubleParam("startAngleDeg", -90, -360, 360, "°", "direction of tip 0 at t = 0");
    private final DoubleParam white = params.doubleParam("white", 1.0, 0, 10, "", "background intensity");
    private final DoubleParam black = params.doubleParam("black", 0.1, 0, 10, "", "star intensity");
    private final BoolParam cameraRoll = params.boolParam("cameraRoll", false,
            "read the images as a camera rolling about its optical axis in front of a still star: the IMU gets that roll's gyro");

    private int n;
    private double[] mx;
    private double[] my;
    private double alphaRadPerUs2;
    private double topRadPerUs;
    private double tTopUs;
    private double cx;
    private double cy;
    private double rOuter;
    private float bg;
    private float weight;
    private double[] xs;
    private double[] ys;
    private CoverageRaster raster;

    public RotatingStarScene() {
        super("rotating-star", "black 10-point star spinning up from rest (Tedaldi's star, beyond 1600 °/s)");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        if (inner.get() >= outer.get()) {
            throw new IllegalArgumentException(name() + ": innerRadiusPx (" + inner.get() + ") must be below outerRadiusPx (" + outer.get() + ")");
        }
        n = 2 * points.get();
        mx = new double[n];
        my = new double[n];
        double a0 = Math.toRadians(startAngle.get());
        for (int k = 0; k < n; k++) {
            double r = k % 2 == 0 ? outer.get() : inner.get();
            double a = a0 + Math.PI * k / points.get();
            mx[k] = r * Math.cos(a);
            my[k] = r * Math.sin(a);
        }
        alphaRadPerUs2 = Math.toRadians(accel.get()) * 1e-12;
        topRadPerUs = Math.toRadians(topSpeed.get()) * 1e-6;
        tTopUs = alphaRadPerUs2 == 0 ? Double.POSITIVE_INFINITY : topRadPerUs / Math.abs(alphaRadPerUs2);
        cx = (g.width() - 1) / 2.0;
        cy = (g.height() - 1) / 2.0;
        rOuter = outer.get();
        bg = (float) white.get();
        weight = (float) (black.get() - white.get());
        xs = new double[n];
        ys = new double[n];
        raster = new CoverageRaster(g.width(), g.height());
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        double t = Math.max(0, tUs);
        double angle;
        double omega;
        if (t <= tTopUs) {
            angle = 0.5 * alphaRadPerUs2 * t * t;
            omega = alphaRadPerUs2 * t;
        } else {
            double sgn = Math.signum(alphaRadPerUs2);
            angle = 0.5 * alphaRadPerUs2 * tTopUs * tTopUs + sgn * topRadPerUs * (t - tTopUs);
            omega = sgn * topRadPerUs;
        }
        return new RigidMotion(angle, cx, cy, omega * 1e6, 0, 0);
    }

    private void place(RigidMotion m, double[] x, double[] y) {
        double c = Math.cos(m.angleRad());
        double s = Math.sin(m.angleRad());
        for (int k = 0; k < n; k++) {
            x[k] = c * mx[k] - s * my[k] + cx;
            y[k] = s * mx[k] + c * my[k] + cy;
        }
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        place(motionAt(tUs), xs, ys);
        raster.fillPolygon(xs, ys, n, weight);
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) {
        return Math.abs(motionAt(tUs).omegaRadPerS()) * rOuter;
    }

    @Override
    public void imu(double tUs, double[] out) {
        if (!cameraRoll.get()) {
            super.imu(tUs, out);
            return;
        }
        RigidMotion m = motionAt(tUs);
        double roll = -m.angleRad();
        out[0] = -Math.sin(roll);
        out[1] = -Math.cos(roll);
        out[2] = 0;
        out[3] = 0;
        out[4] = 0;
        out[5] = Math.toDegrees(-m.omegaRadPerS());
    }

    @Override
    public int vertexCount() { return n; }

    @Override
    public double[] verticesAt(double tUs) {
        double[] x = new double[n];
        double[] y = new double[n];
        place(motionAt(tUs), x, y);
        double[] out = new double[2 * n];
        for (int k = 0; k < n; k++) {
            out[2 * k] = x[k];
            out[2 * k + 1] = y[k];
        }
        return out;
    }

    @Override
    public List<TrueSegment> edgesAt(double tUs) {
        double[] v = verticesAt(tUs);
        List<TrueSegment> l = new ArrayList<>(n);
        for (int k = 0; k < n; k++) {
            int j = (k + 1) % n;
            l.add(new TrueSegment(k, v[2 * k], v[2 * k + 1], v[2 * j], v[2 * j + 1]));
        }
        return l;
    }
}
