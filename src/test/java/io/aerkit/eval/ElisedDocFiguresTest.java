package io.aerkit.eval;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.lines.ElisedFilter;
import io.aerkit.lines.OrientationField;
import io.aerkit.lines.OrientationFilter;
import io.aerkit.lines.RegionSnapshot;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.lines.SupportRegionsFilter;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import io.aerkit.sim.TrueSegment;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The figures docs/elised.md states, asserted at the values it prints (with a small margin for
 * other JVMs and CPUs, whose {@code Math} functions may differ in the last bit): the speed
 * independence of the segment lengths, the {@code orientation} filter's accuracy and band pass,
 * and that every region {@code support-regions} publishes on the translating bars lies on a true
 * edge. The scoring follows {@code io.aerkit.lines.OrientationFilterTest} and
 * {@code SupportRegionsFilterTest}, which assert looser bounds on the same streams.
 */
class ElisedDocFiguresTest {
    /** Generator events of a scene with default simulator parameters, no frames or IMU. */
    private static Simulator events(Scene scene, long durationUs) {
        Simulator sim = new Simulator(scene);
        sim.parameters().set("frameRateHz", "0");
        sim.parameters().set("imuRateHz", "0");
        sim.start(null, durationUs);
        return sim;
    }

    @Test
    void segmentLengthsAtTwiceAndFourTimesTheSpeedAreTheFiguresInTheDoc() {
        double[] speeds = {360, 720, 1440};
        SegmentLengthHistogram[] h = new SegmentLengthHistogram[3];
        for (int k = 0; k < 3; k++) {
            // the same stretch of the rotation, 40° to 72°: scored from 110 ms to 200 ms at 360 °/s
            double scale = 360 / speeds[k];
            long skipUs = (long) (110_000 * scale);
            Scene scene = Scenes.create("rotating-bar");
            scene.parameters().set("speedDegPerS", Double.toString(speeds[k]));
            Simulator sim = events(scene, (long) (200_000 * scale));
            ElisedFilter f = new ElisedFilter();
            f.initialize(sim.geometry());
            SegmentLengthHistogram hk = new SegmentLengthHistogram(5, 200);
            f.results().subscribe(SegmentSnapshot.KIND, s -> { if (s.timeUs() >= skipUs) hk.add(s); });
            Batch b = new Batch();
            while (sim.next(b)) f.filterPacket(b.events());
            h[k] = hk;
            assertTrue(hk.total() > 30, speeds[k] + " °/s: segments " + hk.total());
        }
        String m = String.format("TV distance (5 px bins) 1x-2x %.3f, 1x-4x %.3f; lengths %.1f±%.1f, %.1f±%.1f, %.1f±%.1f px; segments %d, %d, %d",
                h[0].distance(h[1]), h[0].distance(h[2]), h[0].meanPx(), h[0].sdPx(), h[1].meanPx(), h[1].sdPx(),
                h[2].meanPx(), h[2].sdPx(), h[0].total(), h[1].total(), h[2].total());
        System.out.println(m);
        // docs/elised.md: 133.6 ± 1.3, 133.0 ± 1.3, 132.7 ± 1.1 px; TV 0.03 (2×) and 0.10 (4×)
        double[] mean = {133.6, 133.0, 132.7};
        double[] sd = {1.3, 1.3, 1.1};
        for (int k = 0; k < 3; k++) {
            assertEquals(mean[k], h[k].meanPx(), 0.1, m);
            assertEquals(sd[k], h[k].sdPx(), 0.1, m);
        }
        // one of the 44 segments at 4× moving to the next bin changes a distance by up to 0.023
        assertEquals(0.033, h[0].distance(h[1]), 0.025, m);
        assertEquals(0.099, h[0].distance(h[2]), 0.025, m);
    }

    @Test
    void everyPublishedSupportRegionLiesOnATrueEdge() {
        Scene scene = Scenes.create("translating-bars");
        scene.parameters().set("speedPxPerS", "400");
        Simulator sim = events(scene, 150_000);
        SensorGeometry g = sim.geometry();
        EventPacket all = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        SupportRegionsFilter f = new SupportRegionsFilter();
        f.initialize(g);
        List<RegionSnapshot> snaps = new ArrayList<>();
        f.results().subscribe(RegionSnapshot.KIND, snaps::add);
        f.filterPacket(all);
        EdgeTruth truth = (EdgeTruth) scene;
        int regions = 0, scoredSnapshots = 0, longRegions = 0;
        for (RegionSnapshot r : snaps) {
            if (r.timeUs() < 20_000) continue;
            scoredSnapshots++;
            for (int i = 0; i < r.size(); i++) {
                regions++;
                double x = r.cx(i) - 0.5, y = r.cy(i) - 0.5; // the truth has pixel centres at integers
                TrueSegment best = null;
                double bestD = Double.MAX_VALUE;
                for (TrueSegment e : truth.edgesAt(r.timeUs())) {
                    double d = e.distanceToSegment(x, y);
                    if (d < bestD) { bestD = d; best = e; }
                }
                double da = Math.abs(r.angleDeg(i) - best.orientationDeg()) % 180;
                da = Math.min(da, 180 - da);
                String where = "region " + r.id(i) + " at " + r.timeUs() + " µs";
                assertTrue(bestD <= 4, where + ": centroid " + bestD + " px from the nearest true edge");
                assertTrue(da <= 5, where + ": orientation " + da + "° from its edge's");
                if (best.length() > 100) {
                    longRegions++;
                    assertEquals(best.length(), r.lengthPx(i), 0.1 * best.length(), where + ": length on a 130 px edge");
                }
            }
        }
        System.out.printf("support-regions: %d regions in %d snapshots from 20 ms, %d on the long edges%n",
                regions, scoredSnapshots, longRegions);
        // docs/elised.md: 104 regions in 26 snapshots, 52 on the long edges (more than 80 and 40 asserted)
        assertTrue(regions > 80, "regions published: " + regions);
        assertTrue(longRegions > 40, "regions on the long edges: " + longRegions);
    }
    /** The doc's orientation stream: two horizontal bars translating at 400 px/s towards 60°, 150 ms. */
    private static Simulator orientationScene(Scene[] scene) {
        scene[0] = Scenes.create("translating-bars");
        scene[0].parameters().set("speedPxPerS", "400");
        scene[0].parameters().set("directionDeg", "60");
        return events(scene[0], 150_000);
    }

    private static EventPacket all(Simulator sim) {
        EventPacket all = new EventPacket(1 << 16);
        Batch b = new Batch();
        while (sim.next(b)) all.addAll(b.events());
        return all;
    }

    /** The true edge within 1 px of (x, y) and at least 3 px from its ends, or null. */
    private static TrueSegment edgeOf(EdgeTruth truth, double tUs, int x, int y) {
        TrueSegment best = null;
        double bestD = 1.0;
        for (TrueSegment e : truth.edgesAt(tUs)) {
            double d = e.distanceToSegment(x, y);
            if (d > bestD) continue;
            if (Math.hypot(x - e.x0(), y - e.y0()) < 3 || Math.hypot(x - e.x1(), y - e.y1()) < 3) continue;
            best = e;
            bestD = d;
        }
        return best;
    }

    private static double angleDiff(double a, double b) {
        double d = Math.abs(a - b) % 180;
        return Math.min(d, 180 - d);
    }

    @Test
    void orientationFieldErrorsAreTheFiguresInTheDoc() {
        Scene[] scene = new Scene[1];
        Simulator sim = orientationScene(scene);
        EventPacket all = all(sim);
        EdgeTruth truth = (EdgeTruth) scene[0];
        OrientationFilter f = new OrientationFilter();
        f.parameters().set("toleranceDeg", "90");
        f.parameters().set("snapshotUs", "5000");
        f.initialize(sim.geometry());
        List<OrientationField> fields = new ArrayList<>();
        f.results().subscribe(OrientationField.KIND, fields::add);
        f.filterPacket(all);
        List<Double> errH = new ArrayList<>(), errV = new ArrayList<>();
        for (OrientationField fld : fields) {
            for (int i = 0; i < fld.size(); i++) {
                if (fld.eventUs(i) < 20_000) continue;
                TrueSegment e = edgeOf(truth, fld.eventUs(i), fld.x(i), fld.y(i));
                if (e == null) continue;
                (angleDiff(e.orientationDeg(), 0) < 1 ? errH : errV).add(angleDiff(fld.angleDeg(i), e.orientationDeg()));
            }
        }
        // docs/elised.md: 24,236 horizontal-edge rows, median 1.00°, 98.3 % within 10°; 407 vertical-end rows, 0.55°, 94.6 %
        double[][] want = {{24_236, 1.00, 98.3}, {407, 0.55, 94.6}};
        List<List<Double>> got = List.of(errH, errV);
        for (int k = 0; k < 2; k++) {
            double[] e = got.get(k).stream().mapToDouble(Double::doubleValue).sorted().toArray();
            double median = e[e.length / 2];
            double within10 = 100.0 * Arrays.stream(e).filter(v -> v <= 10).count() / e.length;
            String m = String.format("%s: %d rows, median %.2f°, %.1f %% within 10°", k == 0 ? "horizontal" : "vertical",
                    e.length, median, within10);
            System.out.println("orientation field " + m);
            assertEquals(want[k][0], e.length, 0.01 * want[k][0], m);
            assertEquals(want[k][1], median, 0.01, m);
            assertEquals(want[k][2], within10, 0.1, m);
        }
    }

    @Test
    void orientationBandPassFractionsAreTheFiguresInTheDoc() {
        Scene[] scene = new Scene[1];
        Simulator sim = orientationScene(scene);
        EventPacket all = all(sim);
        EdgeTruth truth = (EdgeTruth) scene[0];
        // docs/elised.md: 0° ± 20° passes 98.6 % of 185,810 horizontal-edge events and 0.0 % of 4,616
        // vertical ones; 90° ± 20° passes 99.7 % of the vertical ones and 0.1 % of the horizontal ones
        double[][] want = {{0, 185_810, 98.6, 4_616, 0.0}, {90, 4_616, 99.7, 185_810, 0.1}};
        for (double[] w : want) {
            OrientationFilter f = new OrientationFilter();
            f.parameters().set("centerDeg", Double.toString(w[0]));
            f.parameters().set("toleranceDeg", "20");
            f.initialize(sim.geometry());
            EventPacket out = f.filterPacket(all);
            Set<String> passed = new HashSet<>();
            for (int i = out.offset(); i < out.offset() + out.size(); i++) {
                passed.add(out.timestamps()[i] + ":" + out.xs()[i] + ":" + out.ys()[i] + ":" + out.polarities()[i]);
            }
            int in = 0, inPassed = 0, outBand = 0, outPassed = 0;
            for (int i = all.offset(); i < all.offset() + all.size(); i++) {
                long t = all.timestamps()[i];
                if (t < 20_000) continue;
                TrueSegment e = edgeOf(truth, t, all.xs()[i], all.ys()[i]);
                if (e == null) continue;
                boolean p = passed.contains(t + ":" + all.xs()[i] + ":" + all.ys()[i] + ":" + all.polarities()[i]);
                if (angleDiff(e.orientationDeg(), w[0]) < 1) { in++; if (p) inPassed++; }
                else if (angleDiff(e.orientationDeg(), w[0]) > 89) { outBand++; if (p) outPassed++; }
            }
            String m = String.format("band %.0f° ± 20°: %d in band, %.1f %% passed; %d out of band, %.1f %% passed",
                    w[0], in, 100.0 * inPassed / in, outBand, 100.0 * outPassed / outBand);
            System.out.println("orientation " + m);
            assertEquals(w[1], in, 0.01 * w[1], m);
            assertEquals(w[2], 100.0 * inPassed / in, 0.1, m);
            assertEquals(w[3], outBand, 0.01 * w[3], m);
            assertEquals(w[4], 100.0 * outPassed / outBand, 0.1, m);
        }
    }
}
