package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;

import java.util.List;
import java.util.SplittableRandom;

/**
 * {@code camera-rotation}: a textured plane seen by a camera turning about its optical axis, with
 * the matching IMU signal (for IMU-aided tracking, Li et al. 2019). Camera frame: x right, y down,
 * z forward; the principal point is the sensor centre.
 *
 * <p>The camera's roll θ(t) is a positive rotation about +z (it turns +x towards +y). A static
 * world point then appears rotated by −θ about the principal point: p(t) = c + R(−θ)(p(0) − c).
 * So {@link MotionTruth#motionAt} (the image motion) has angle −θ, while the gyroscope reads
 * ω_z = +dθ/dt in °/s and the accelerometer reads gravity's reaction, 1 g up turned into the
 * camera frame: (−sin θ, −cos θ, 0) g.
 *
 * <p>Profiles: {@code constant} ω(t) = ω₀; {@code sine} ω(t) = ω₀ sin(2π f t) (back and forth).
 */
public final class CameraRotationScene extends AbstractScene implements MotionTruth {
    private final DoubleParam speed = params.doubleParam("speedDegPerS", 90, -20000, 20000, "°/s", "camera roll rate ω₀ about +z");
    private final ChoiceParam profile = params.choiceParam("profile", "constant", List.of("constant", "sine"),
            "roll rate over time: constant, or ω₀·sin(2πft)");
    private final DoubleParam frequency = params.doubleParam("frequencyHz", 1, 0.001, 1000, "Hz", "frequency f of the sine profile");
    private final DoubleParam cellPx = params.doubleParam("textureCellPx", 16, 4, 1000, "px", "cell size of the texture");
    private final DoubleParam base = params.doubleParam("intensity", 0.5, 0, 10, "", "mean intensity of the texture");

    private Texture texture;
    private double cx;
    private double cy;
    private double omega0RadPerUs;
    private boolean sine;
    private double twoPiF;
    private double viewRadius;
    private float bg;
    private CoverageRaster raster;

    public CameraRotationScene() {
        super("camera-rotation", "textured scene seen by a camera rolling about its optical axis, with matching gyro");
    }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        SplittableRandom rng = new SplittableRandom(seed ^ 0xCA3E7A11L);
        double cell = cellPx.get();
        cx = (g.width() - 1) / 2.0;
        cy = (g.height() - 1) / 2.0;
        viewRadius = Math.hypot(g.width(), g.height()) / 2;
        int n = (int) Math.ceil(2 * (viewRadius + cell) / cell);
        texture = new Texture(-n * cell / 2, -n * cell / 2, n, n, cell, 0.4, rng);
        omega0RadPerUs = Math.toRadians(speed.get()) * 1e-6;
        sine = profile.get().equals("sine");
        twoPiF = 2 * Math.PI * frequency.get() * 1e-6;
        bg = (float) base.get();
        raster = new CoverageRaster(g.width(), g.height());
    }

    /** Camera roll θ at {@code tUs} (rad). */
    public double cameraAngleRad(double tUs) {
        return sine ? omega0RadPerUs / twoPiF * (1 - Math.cos(twoPiF * tUs)) : omega0RadPerUs * tUs;
    }

    /** Camera roll rate dθ/dt at {@code tUs} (rad/s). */
    public double cameraRateRadPerS(double tUs) {
        return 1e6 * (sine ? omega0RadPerUs * Math.sin(twoPiF * tUs) : omega0RadPerUs);
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        return new RigidMotion(-cameraAngleRad(tUs), cx, cy, -cameraRateRadPerS(tUs), 0, 0);
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        texture.draw(raster, motionAt(tUs), 0, 0, 0, 1);
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) { return Math.abs(omega0RadPerUs) * 1e6 * viewRadius; }

    @Override
    public void imu(double tUs, double[] out) {
        double th = cameraAngleRad(tUs);
        out[0] = -Math.sin(th);
        out[1] = -Math.cos(th);
        out[2] = 0;
        out[3] = 0;
        out[4] = 0;
        out[5] = Math.toDegrees(cameraRateRadPerS(tUs));
    }
}
