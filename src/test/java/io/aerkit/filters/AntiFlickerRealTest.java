package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;

import java.io.IOException;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * antiflicker on the DAVIS346 recording with two lamps at 100 Hz (../shared/data/real/aestream_davis.aedat4,
 * 130 ms). The lamps' pixels are located here, apart from the filter, by the periodicity of their
 * events: a pixel is a lamp pixel when it has at least 20 events and at least 70 % of them have an
 * event of the same polarity at the same pixel 10 ms (±1 ms) before or after.
 */
class AntiFlickerRealTest {
    private static final long PERIOD_US = 10_000;
    private static final long SLACK_US = 1_000;
    /** Past the first dips, which prove a lamp (3 periods of 10 ms and the first dip). */
    private static final long AFTER_US = 50_000;

    @Test
    void removesTheLampsAndKeepsTheRest() throws IOException {
        EventPacket all;
        SensorGeometry g;
        try (RecordingReader r = Formats.open(TestData.file("real/aestream_davis.aedat4"))) {
            g = r.geometry();
            all = TestData.readAll(r);
        }
        boolean[] lamp = periodicPixels(all, g);
        int lampPixels = 0;
        for (boolean b : lamp) if (b) lampPixels++;
        long lampIn = 0;
        for (int i = 0; i < all.size(); i++) if (lamp[all.y(i) * g.width() + all.x(i)]) lampIn++;
        System.out.printf("aestream_davis: %d lamp pixels hold %d of %d events (%.3f)%n", lampPixels, lampIn, all.size(),
                (double) lampIn / all.size());
        assertTrue(lampIn > 0.2 * all.size(), "the lamps hold about a third of the events; found " + lampIn);
        for (int periods = 1; periods <= 3; periods++) {
            double[] r = removed(all, g, lamp, periods);
            System.out.printf("  periods=%d: removed %.3f of the lamp events (%.3f of those from %d ms on), %.4f of the rest,"
                    + " %.3f of all%n", periods, r[0], r[1], AFTER_US / 1000, r[2], r[3]);
            if (periods == 3) {
                assertTrue(r[1] >= 0.90, "lamp events removed once 3 periods proved them: " + r[1]);
                assertTrue(r[0] >= 0.60, "lamp events removed: " + r[0]);
                assertTrue(r[2] <= 0.02, "other events removed: " + r[2]);
            }
        }
    }

    /** The default filter with {@code periods}: removed fractions {lamp, lamp from AFTER_US on, rest, all}. */
    private static double[] removed(EventPacket all, SensorGeometry g, boolean[] lamp, int periods) {
        AntiFlickerFilter f = new AntiFlickerFilter();
        f.parameters().set("periods", Integer.toString(periods));
        f.initialize(g);
        EventPacket out = f.filterPacket(all);
        long from = all.t(0) + AFTER_US;
        long[] in = new long[3];
        long[] kept = new long[3];
        for (int i = 0; i < all.size(); i++) {
            boolean l = lamp[all.y(i) * g.width() + all.x(i)];
            in[l ? 0 : 2]++;
            if (l && all.t(i) >= from) in[1]++;
        }
        for (int i = 0; i < out.size(); i++) {
            boolean l = lamp[out.y(i) * g.width() + out.x(i)];
            kept[l ? 0 : 2]++;
            if (l && out.t(i) >= from) kept[1]++;
        }
        return new double[]{1 - (double) kept[0] / in[0], 1 - (double) kept[1] / in[1], 1 - (double) kept[2] / in[2],
                1 - (double) out.size() / all.size()};
    }

    /** Pixels whose events repeat after one period (see the class comment). */
    static boolean[] periodicPixels(EventPacket all, SensorGeometry g) {
        int px = g.pixels();
        int[] count = new int[px];
        for (int i = 0; i < all.size(); i++) count[all.y(i) * g.width() + all.x(i)]++;
        int[] start = new int[px + 1];
        for (int i = 0; i < px; i++) start[i + 1] = start[i] + count[i];
        long[] t = new long[all.size()];
        boolean[] on = new boolean[all.size()];
        int[] fill = start.clone();
        for (int i = 0; i < all.size(); i++) {
            int c = all.y(i) * g.width() + all.x(i);
            t[fill[c]] = all.t(i);
            on[fill[c]++] = all.on(i);
        }
        boolean[] lamp = new boolean[px];
        for (int c = 0; c < px; c++) {
            int n = count[c];
            if (n < 20) continue;
            int periodic = 0;
            for (int i = start[c]; i < start[c + 1]; i++) {
                boolean hit = false;
                for (int j = start[c]; j < start[c + 1] && !hit; j++) {
                    if (on[j] != on[i]) continue;
                    long d = Math.abs(t[j] - t[i]);
                    hit = d >= PERIOD_US - SLACK_US && d <= PERIOD_US + SLACK_US;
                }
                if (hit) periodic++;
            }
            lamp[c] = periodic >= 0.7 * n;
        }
        return lamp;
    }
}
