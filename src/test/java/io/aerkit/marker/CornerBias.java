package io.aerkit.marker;

import io.aerkit.sim.MarkerTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;

import java.util.Map;

/** Prints the mean signed corner errors (x, y per corner) of a marker pass: CornerBias dict id motion speed. */
final class CornerBias {
    public static void main(String[] a) {
        Map<String, String> sp = Map.of("dictionary", a[0], "id", a[1], "motion", a[2], "speedPxPerS", a[3]);
        MarkerRun r = MarkerRun.run(sp, Map.of(), MarkerRun.aruco(a[0]), (long) (2.2 * 250e6 / Double.parseDouble(a[3])));
        Scene s = Scenes.create("marker");
        sp.forEach(s.parameters()::set);
        s.prepare(s.defaultGeometry(), 1);
        MarkerTruth tr = (MarkerTruth) s;
        double[] sum = new double[8];
        int n = 0;
        for (MarkerDetections d : r.detections) {
            double mid = d.timeUs() - 5000;
            if (!tr.fullyVisibleAt(mid)) continue;
            double[] c = tr.cornersAt(mid);
            for (MarkerDetections.Marker m : d.markers()) {
                for (int k = 0; k < 8; k++) sum[k] += m.corners()[k] - c[k];
                n++;
            }
        }
        StringBuilder b = new StringBuilder();
        for (int k = 0; k < 8; k++) b.append(String.format(" %+.3f", sum[k] / n));
        System.out.println(r.eval + " | signed dx,dy per corner:" + b);
    }
}
