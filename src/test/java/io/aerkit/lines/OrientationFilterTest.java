package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.sim.EdgeTruth;
import io.aerkit.sim.TrueSegment;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The orientation filter against the generator's exact edges: two horizontal bars translating at
 * 60° (down and to the right), so their long horizontal sides and their short vertical ends both
 * move across themselves and fire.
 */
class OrientationFilterTest {
    /** Generator stream of the scene (no frames, no IMU) and the scene for its truth. */
    static SimRun.Simulated scene(long durationUs) {
        return SimRun.simulate("translating-bars", Map.of("speedPxPerS", "400", "directionDeg", "60"), Map.of(), durationUs);
    }

    /**
     * The true edge an event at (x, y, t) belongs to: within 1 px of it and at least 3 px from its
     * ends (corners have no single orientation), or null.
     */
    static TrueSegment edgeOf(EdgeTruth truth, double tUs, int x, int y) {
        TrueSegment best = null;
        double bestD = 1.0;
        for (TrueSegment s : truth.edgesAt(tUs)) {
            double d = s.distanceToSegment(x, y);
            if (d > bestD) continue;
            if (Math.hypot(x - s.x0(), y - s.y0()) < 3 || Math.hypot(x - s.x1(), y - s.y1()) < 3) continue;
            best = s;
            bestD = d;
        }
        return best;
    }

    static double angleDiff(double a, double b) {
        double d = Math.abs(a - b) % 180;
        return Math.min(d, 180 - d);
    }

    /** The published field: each edge pixel's orientation equals its true edge's, horizontal and vertical. */
    @Test
    void orientationOfEdgeEventsMatchesTheTrueEdgeAngle() {
        SimRun.Simulated s = scene(150_000);
        EventPacket all = s.events();
        EdgeTruth truth = s.truth();
        OrientationFilter f = new OrientationFilter();
        f.parameters().set("toleranceDeg", "90");
        f.parameters().set("snapshotUs", "5000");
        f.initialize(s.geometry());
        List<OrientationField> fields = new ArrayList<>();
        f.results().subscribe(OrientationField.KIND, fields::add);
        f.filterPacket(all);
        List<Double> errH = new ArrayList<>(), errV = new ArrayList<>();
        long prevEnd = Long.MIN_VALUE;
        for (OrientationField fld : fields) {
            Set<Integer> seen = new HashSet<>();
            for (int i = 0; i < fld.size(); i++) {
                assertTrue(seen.add(fld.y(i) * 240 + fld.x(i)), "a pixel is listed once per snapshot");
                assertTrue(fld.eventUs(i) < fld.timeUs() && fld.eventUs(i) >= fld.timeUs() - 5000,
                        "row event time inside the snapshot period");
                if (fld.eventUs(i) < 20_000) continue;
                TrueSegment e = edgeOf(truth, fld.eventUs(i), fld.x(i), fld.y(i));
                if (e == null) continue;
                double err = angleDiff(fld.angleDeg(i), e.orientationDeg());
                (angleDiff(e.orientationDeg(), 0) < 1 ? errH : errV).add(err);
            }
            assertTrue(fld.timeUs() > prevEnd);
            prevEnd = fld.timeUs();
        }
        for (List<Double> err : List.of(errH, errV)) {
            double[] e = err.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            assertTrue(e.length > 300, "edge pixels scored: " + e.length);
            double median = e[e.length / 2];
            long within10 = Arrays.stream(e).filter(v -> v <= 10).count();
            System.out.printf("orientation: %d edge pixels, median error %.2f°, %.1f %% within 10°%n",
                    e.length, median, 100.0 * within10 / e.length);
            assertTrue(median <= 2.0, "median angle error " + median);
            assertTrue(within10 >= 0.9 * e.length, "within 10°: " + within10 + " of " + e.length);
        }
    }

    /** A band around 0° keeps the horizontal edges' events and drops the vertical ends'; around 90° the reverse. */
    @Test
    void bandPassSelectsEdgesByOrientation() {
        SimRun.Simulated s = scene(150_000);
        EventPacket all = s.events();
        EdgeTruth truth = s.truth();
        for (double center : new double[]{0, 90}) {
            OrientationFilter f = new OrientationFilter();
            f.parameters().set("centerDeg", Double.toString(center));
            f.parameters().set("toleranceDeg", "20");
            f.initialize(s.geometry());
            EventPacket out = f.filterPacket(all);
            // count events per (time, pixel) so the input's edge events can be classified as passed or not
            Set<String> passed = new HashSet<>();
            for (int i = out.offset(); i < out.offset() + out.size(); i++) {
                passed.add(out.timestamps()[i] + ":" + out.xs()[i] + ":" + out.ys()[i] + ":" + out.polarities()[i]);
            }
            int inBand = 0, inBandPassed = 0, outBand = 0, outBandPassed = 0;
            for (int i = all.offset(); i < all.offset() + all.size(); i++) {
                long t = all.timestamps()[i];
                if (t < 20_000) continue;
                TrueSegment e = edgeOf(truth, t, all.xs()[i], all.ys()[i]);
                if (e == null) continue;
                boolean p = passed.contains(t + ":" + all.xs()[i] + ":" + all.ys()[i] + ":" + all.polarities()[i]);
                if (angleDiff(e.orientationDeg(), center) < 1) { inBand++; if (p) inBandPassed++; }
                else if (angleDiff(e.orientationDeg(), center) > 89) { outBand++; if (p) outBandPassed++; }
            }
            System.out.printf("band %.0f°: in-band edge events %d, passed %.1f %%; out-of-band %d, passed %.1f %%%n",
                    center, inBand, 100.0 * inBandPassed / inBand, outBand, 100.0 * outBandPassed / outBand);
            assertTrue(inBand > 1000 && outBand > 1000);
            assertTrue(inBandPassed >= 0.85 * inBand, "in-band passed " + inBandPassed + " of " + inBand);
            assertTrue(outBandPassed <= 0.05 * outBand, "out-of-band passed " + outBandPassed + " of " + outBand);
        }
    }

    /** An isolated event has no angle: dropped by default, passed with undefined=pass; outside the sensor is counted. */
    @Test
    void undefinedAndOutsideEvents() {
        for (String mode : new String[]{"drop", "pass"}) {
            OrientationFilter f = new OrientationFilter();
            f.parameters().set("undefined", mode);
            f.initialize(SensorGeometry.DAVIS240);
            EventPacket in = new EventPacket(4);
            in.add(100, 10, 10, true);
            in.add(200, 500, 10, true);
            EventPacket out = f.filterPacket(in);
            assertEquals(mode.equals("pass") ? 1 : 0, out.size());
            assertEquals(1, f.dropped().asMap().getOrDefault("outside_sensor", 0L));
        }
    }

    /** A time ramp along x gives exactly 90° (vertical level lines) with both kernels. */
    @Test
    void rampGivesExactAngleWithBothKernels() {
        for (String k : new String[]{"3", "5"}) {
            OrientationFilter f = new OrientationFilter();
            f.parameters().set("sobelSize", k);
            f.parameters().set("centerDeg", "90");
            f.parameters().set("toleranceDeg", "0.01");
            f.initialize(SensorGeometry.DAVIS240);
            EventPacket in = new EventPacket(64);
            for (int x = 0; x < 5; x++) for (int y = 28; y <= 36; y++) in.add(1000 + 100L * x, 20 + x, y, false);
            EventPacket out = f.filterPacket(in);
            // the first column has no older neighbour (no angle); away from the ramp's top and bottom
            // rows (where the window is cut asymmetrically), every later event is at exactly 90°
            int inner = 0;
            for (int i = out.offset(); i < out.offset() + out.size(); i++) {
                assertTrue(out.xs()[i] > 20, "kernel " + k);
                if (out.ys()[i] >= 30 && out.ys()[i] <= 34) inner++;
            }
            assertEquals(20, inner, "kernel " + k);
        }
    }
}
