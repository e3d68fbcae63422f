package io.aerkit.track;

import io.aerkit.eval.TracksFiles;
import io.aerkit.surface.NearestPointMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The tracker's parts against exact answers: the nearest-point map, the registration, the tracks file. */
class IcpPartsTest {
    @Test
    void nearestPointMapIsExactAtCells() {
        Random r = new Random(5);
        for (int rep = 0; rep < 20; rep++) {
            int n = 1 + r.nextInt(40);
            double[] xs = new double[n];
            double[] ys = new double[n];
            for (int i = 0; i < n; i++) { xs[i] = 10 + r.nextInt(25); ys[i] = 20 + r.nextInt(25); }
            NearestPointMap m = new NearestPointMap(6, 16, 33, 33, xs, ys, n);
            for (int y = 16; y < 49; y++) {
                for (int x = 6; x < 39; x++) {
                    double best = Double.POSITIVE_INFINITY;
                    for (int i = 0; i < n; i++) best = Math.min(best, (xs[i] - x) * (xs[i] - x) + (ys[i] - y) * (ys[i] - y));
                    int j = m.nearestToCell(x, y);
                    double d = (xs[j] - x) * (xs[j] - x) + (ys[j] - y) * (ys[j] - y);
                    assertEquals(best, d, 1e-12, "cell " + x + "," + y);
                    assertEquals(best, (xs[m.nearest(x, y)] - x) * (xs[m.nearest(x, y)] - x) + (ys[m.nearest(x, y)] - y) * (ys[m.nearest(x, y)] - y), 1e-12);
                }
            }
            assertEquals(-1, m.nearest(4.2, 30), "outside the map");
            assertTrue(m.nearest(5.4, 30) >= 0, "a cell around it is in the map");
        }
    }

    /** A corner of two edges, moved by a known rotation and translation: ICP from the start pose finds it. */
    @Test
    void registrationRecoversAKnownMotion() {
        int n = 40;
        double[] xs = new double[n];
        double[] ys = new double[n];
        double[] nx = new double[n];
        double[] ny = new double[n];
        for (int i = 0; i < 20; i++) { xs[i] = 50 + i; ys[i] = 50; nx[i] = 0; ny[i] = 1; }
        for (int i = 20; i < n; i++) { xs[i] = 50; ys[i] = 50 + (i - 19); nx[i] = 1; ny[i] = 0; }
        PointModel model = new PointModel(50, 50, xs, ys, nx, ny, n, 4);
        double th = Math.toRadians(3);
        double tx = 50.6;
        double ty = 49.7;
        // data: points along both edges (not at the model points) under the motion
        float[] dx = new float[80];
        float[] dy = new float[80];
        for (int k = 0; k < 80; k++) {
            double s = 0.25 * (k % 40) + 0.1;
            double mx = k < 40 ? s : 0;
            double my = k < 40 ? 0 : s + 0.5;
            dx[k] = (float) (Math.cos(th) * mx - Math.sin(th) * my + tx);
            dy[k] = (float) (Math.sin(th) * mx + Math.cos(th) * my + ty);
        }
        RigidIcp icp = new RigidIcp();
        assertTrue(icp.register(dx, dy, 80, model, 0, 50, 50, 2, 0, 50, 1e-6, 3));
        assertEquals(th, icp.theta(), 1e-3);
        assertEquals(tx, icp.x(), 0.02);
        assertEquals(ty, icp.y(), 0.02);
        assertEquals(80, icp.inliers());
    }

    @Test
    void tracksFileErrorsNameFileAndLine(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("tracks.txt");
        Files.writeString(f, "# id t x y\n0 0.5 1 2\n0 0.6 1.5 2.5\n\n1 0.5 3\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TracksFiles.readTracks(f));
        assertTrue(e.getMessage().startsWith(f + ": line 5: expected 4 fields"), e.getMessage());
        Files.writeString(f, "0 0.5 1 2\n0 0.4 1 2\n");
        e = assertThrows(IllegalArgumentException.class, () -> TracksFiles.readTracks(f));
        assertTrue(e.getMessage().contains("line 2") && e.getMessage().contains("back in time"), e.getMessage());
        Files.writeString(f, "# rpg\n3 1.000001 10.5 20.25\n3 1.000002\t11 21\n");
        var t = TracksFiles.readTracks(f).get(3);
        assertEquals(1_000_001, t.firstUs());
        assertEquals(1_000_002, t.lastUs());
        assertEquals(21, t.y()[1]);
    }
}
