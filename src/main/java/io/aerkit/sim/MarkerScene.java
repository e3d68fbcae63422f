package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import io.aerkit.marker.MarkerDictionary;
import io.aerkit.pipeline.Parameter.BoolParam;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.StringParam;

import java.util.List;

/**
 * {@code marker}: a square binary marker of an OpenCV dictionary on a white background, passing
 * the sensor horizontally, vertically or diagonally at a constant speed (the setup of Sarmadi et
 * al. 2021, whose sensor was a DVS128, the default geometry here). The cells come from the marker
 * package's dictionaries ({@link MarkerDictionary#cellsWithBorder}, OpenCV's own dictionary bytes
 * with a one-cell black border), so the bits follow OpenCV's conventions.
 *
 * <p>The pass repeats: the marker starts just outside the sensor (or centred, with
 * {@code startOutside=false}), crosses it and re-enters from the start side once it has wholly
 * left. Truth: {@link MarkerTruth} (dictionary, id, corners, full visibility) and
 * {@link MotionTruth} (the marker centre's position and velocity, its rotation).
 */
public final class MarkerScene extends AbstractScene implements MarkerTruth, MotionTruth {
    private final StringParam dictionaryName = params.stringParam("dictionary", "DICT_ARUCO_MIP_36h12",
            "OpenCV dictionary, e.g. DICT_4X4_50, DICT_6X6_250, ARUCO_MIP_36H12, DICT_APRILTAG_36h11");
    private final IntParam id = params.intParam("id", 0, 0, 1_000_000, "", "marker id within the dictionary");
    private final DoubleParam size = params.doubleParam("sizePx", 64, 4, 10000, "px", "side of the marker, black border included");
    private final ChoiceParam motion = params.choiceParam("motion", "horizontal", List.of("horizontal", "vertical", "diagonal"),
            "direction of the pass (horizontal: left to right, vertical: top to bottom, diagonal: top-left to bottom-right)");
    private final BoolParam reverse = params.boolParam("reverse", false, "pass the other way");
    private final DoubleParam speed = params.doubleParam("speedPxPerS", 300, 0, 100000, "px/s", "speed of the pass");
    private final DoubleParam rotation = params.doubleParam("rotationDeg", 0, -360, 360, "°", "in-plane rotation of the marker");
    private final BoolParam startOutside = params.boolParam("startOutside", true, "start just outside the sensor (false: centred)");
    private final DoubleParam white = params.doubleParam("white", 1.0, 0, 10, "", "background and white cells");
    private final DoubleParam black = params.doubleParam("black", 0.1, 0, 10, "", "black cells and border");

    private String dict;
    private int markerId;
    private int side;
    private double half;
    private double cell;
    private double dirX;
    private double dirY;
    private double vPxPerUs;
    private double startPx;
    private double periodPx;
    private double cx;
    private double cy;
    private double angle;
    private float bg;
    private double contrast;
    /** White runs per row as (row, firstColumn, lastColumn) triples. */
    private int[] runs;
    private int runCount;
    private CoverageRaster raster;
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];

    public MarkerScene() {
        super("marker", "square binary marker (any OpenCV dictionary) passing a DVS128 (Sarmadi's setup)");
    }

    @Override
    public SensorGeometry defaultGeometry() { return SensorGeometry.DVS128; }

    @Override
    protected void onPrepare(SensorGeometry g, long seed) {
        MarkerDictionary d = MarkerDictionary.byName(dictionaryName.get());
        dict = d.name();
        markerId = id.get();
        boolean[] cells = d.cellsWithBorder(markerId, 1);
        side = (int) Math.round(Math.sqrt(cells.length));
        runs = new int[3 * cells.length];
        runCount = 0;
        for (int r = 0; r < side; r++) {
            int c = 0;
            while (c < side) {
                if (!cells[r * side + c]) { c++; continue; }
                int c0 = c;
                while (c < side && cells[r * side + c]) c++;
                runs[3 * runCount] = r;
                runs[3 * runCount + 1] = c0;
                runs[3 * runCount + 2] = c - 1;
                runCount++;
            }
        }
        half = size.get() / 2;
        cell = size.get() / side;
        double sgn = reverse.get() ? -1 : 1;
        switch (motion.get()) {
            case "vertical" -> { dirX = 0; dirY = sgn; }
            case "diagonal" -> { dirX = sgn * Math.sqrt(0.5); dirY = sgn * Math.sqrt(0.5); }
            default -> { dirX = sgn; dirY = 0; }
        }
        vPxPerUs = speed.get() * 1e-6;
        double viewHalf = 0.5 * (Math.abs(dirX) * g.width() + Math.abs(dirY) * g.height());
        periodPx = 2 * (viewHalf + half * Math.sqrt(2)) + 2;
        startPx = startOutside.get() ? -periodPx / 2 : 0;
        cx = (g.width() - 1) / 2.0;
        cy = (g.height() - 1) / 2.0;
        angle = Math.toRadians(rotation.get());
        bg = (float) white.get();
        contrast = black.get() - white.get();
        raster = new CoverageRaster(g.width(), g.height());
    }

    private double along(double tUs) {
        double s = startPx + vPxPerUs * tUs + periodPx / 2;
        s %= periodPx;
        if (s < 0) s += periodPx;
        return s - periodPx / 2;
    }

    @Override
    public RigidMotion motionAt(double tUs) {
        double s = along(tUs);
        return new RigidMotion(angle, cx + s * dirX, cy + s * dirY, 0, vPxPerUs * 1e6 * dirX, vPxPerUs * 1e6 * dirY);
    }

    @Override
    public void render(double tUs, float[] image) {
        fill(image, bg);
        RigidMotion m = motionAt(tUs);
        Shapes.rect(m, 0, 0, half, half, xs, ys);
        raster.fillPolygon(xs, ys, 4, contrast);
        for (int k = 0; k < runCount; k++) {
            int r = runs[3 * k];
            double x0 = -half + runs[3 * k + 1] * cell;
            double x1 = -half + (runs[3 * k + 2] + 1) * cell;
            double y0 = -half + r * cell;
            Shapes.rect(m, 0.5 * (x0 + x1), y0 + 0.5 * cell, 0.5 * (x1 - x0), 0.5 * cell, xs, ys);
            raster.fillPolygon(xs, ys, 4, -contrast);
        }
        raster.addTo(image);
    }

    @Override
    public double maxSpeedPxPerS(double tUs) { return vPxPerUs * 1e6; }

    @Override public String dictionary() { return dict; }
    @Override public int markerId() { return markerId; }

    @Override
    public double[] cornersAt(double tUs) {
        double[] x = new double[4];
        double[] y = new double[4];
        Shapes.rect(motionAt(tUs), 0, 0, half, half, x, y);
        return new double[]{x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3]};
    }

    @Override
    public boolean fullyVisibleAt(double tUs) {
        double[] c = cornersAt(tUs);
        for (int k = 0; k < 4; k++) {
            double x = c[2 * k];
            double y = c[2 * k + 1];
            if (x < -0.5 || y < -0.5 || x > width - 0.5 || y > height - 0.5) return false;
        }
        return true;
    }
}
