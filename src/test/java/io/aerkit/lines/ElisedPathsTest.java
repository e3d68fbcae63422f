package io.aerkit.lines;

import io.aerkit.surface.EventRingBuffer;
import io.aerkit.surface.TimestampSurface;
import io.aerkit.event.EventPacket;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The detector has two per-event paths that must agree to the last bit, for every setting: the
 * loop of {@link ElisedDetector#addRun} (the 3×3 Sobel, the surfaces and the buffer in its locals)
 * and {@link ElisedDetector#addEvent} (through the surface's and the buffer's methods, the path of
 * the 5×5 kernel). The same streams go through both, with snapshots at the same times, and every
 * segment's coordinates and every region's sums are compared exactly, over {3×3, 5×5} Sobel ×
 * {aerkit, paper} clustering × {compensated, plain} fit. A third detector runs the loop with
 * {@link ElisedDetector#generalClustering} set, so that inner pixels go through the general
 * clustering loop instead of {@code clusterInside}: the same to the last bit too; and a fourth
 * with {@link ElisedDetector#walkEveryPrune} set, so that the member-age pruning walks the member
 * list every time instead of using its record of the oldest members. Before every snapshot and
 * after every stream, each detector's neighbour bytes ({@code LevelLineMap.open}, which
 * {@code clusterInside} reads instead of the neighbours' states) must agree with every pixel's
 * state; two streams run again with support-regions' settings (no flatness test, no member age).
 *
 * <p>The Sobel itself is checked against a naive one written plainly here (kernel matrices, one
 * tap at a time) on random surfaces: random stamps at random pixels (borders included), ages on
 * both sides of maxAge and taps newer than the event: {@link TimestampSurface#gradient} (3×3 and
 * 5×5) exactly, and the fused loop's through the angle it leaves in the pixel map.
 */
class ElisedPathsTest {
    private static final long SNAPSHOT_US = 1000;
    private static SimRun.Simulated bar, bars, flicker, slow;

    private static synchronized void simulate() {
        if (bar != null) return;
        bar = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 150_000);
        bars = SimRun.simulate("translating-bars", Map.of(), Map.of(), 100_000);
        // flat bursts (minSlownessUsPerPx), and a slow edge whose members age out (memberAgeUs)
        flicker = SimRun.simulate("flicker-bars", Map.of(), Map.of(), 80_000);
        slow = SimRun.simulate("stop-and-go-square", Map.of(), Map.of("thresholdSigma", "0.05", "noiseRateHz", "0.2"), 1_600_000);
    }

    record Setting(int sobel, boolean guarded, boolean compensated, boolean bare) {
        Setting(int sobel, boolean guarded, boolean compensated) { this(sobel, guarded, compensated, false); }

        void applyTo(ElisedDetector d) {
            d.setSobelSize(sobel);
            d.setGuardedMerges(guarded);
            d.setCompensated(compensated);
            if (bare) {
                d.setMinSlownessUsPerPx(0);
                d.setMemberAgeUs(Long.MAX_VALUE);
            }
        }

        @Override public String toString() {
            return sobel + "x" + sobel + ", " + (guarded ? "aerkit" : "paper") + ", " + (compensated ? "compensated" : "plain")
                    + (bare ? ", minSlownessUsPerPx 0, no member age" : "");
        }
    }

    static Stream<Arguments> settings() {
        List<Arguments> a = new ArrayList<>();
        for (int sobel : new int[]{3, 5})
            for (boolean guarded : new boolean[]{true, false})
                for (boolean comp : new boolean[]{true, false}) a.add(Arguments.of(new Setting(sobel, guarded, comp)));
        return a.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void runAndSingleEventsAgree(Setting s) {
        simulate();
        compare(bar, bar.events(), 8000, s, "rotating bar");
        // a small buffer: most evictions take a member out of its region
        compare(bar, bar.events(), 300, s, "rotating bar, buffer of 300");
        compare(bars, bars.events(), 8000, s, "translating bars");
        compare(flicker, flicker.events(), 8000, s, "flicker bars");
        compare(slow, slow.events(), 8000, s, "stop-and-go square");
        // the surfaces' epoch moves inside a run of events
        compare(bar, shifted(bar.events(), (1L << 30) - 60_000), 8000, s, "rotating bar across an epoch move");
        // support-regions' settings: no flatness test (flat and zero gradients reach the angle's
        // own test) and no member age
        Setting bare = new Setting(s.sobel(), s.guarded(), s.compensated(), true);
        compare(flicker, flicker.events(), 8000, bare, "flicker bars");
        compare(bar, bar.events(), 300, bare, "rotating bar, buffer of 300");
    }

    private static void compare(SimRun.Simulated sim, EventPacket ev, int bufferSize, Setting s, String what) {
        what = what + " (" + s + ")";
        int w = sim.geometry().width(), h = sim.geometry().height();
        ElisedDetector run = new ElisedDetector(w, h, bufferSize);
        ElisedDetector one = new ElisedDetector(w, h, bufferSize);
        ElisedDetector general = new ElisedDetector(w, h, bufferSize);
        general.generalClustering = true;
        ElisedDetector walking = new ElisedDetector(w, h, bufferSize);
        walking.walkEveryPrune = true;
        s.applyTo(run);
        s.applyTo(one);
        s.applyTo(general);
        s.applyTo(walking);
        List<String> a = byRuns(run, ev), c = byRuns(general, ev), b = new ArrayList<>(), wk = byRuns(walking, ev);
        long next = (ev.t(0) / SNAPSHOT_US + 1) * SNAPSHOT_US;
        for (int k = 0; k < ev.size(); k++) {
            long tk = ev.t(k);
            if (tk >= next) {
                snapshot(one, next, b);
                next = (tk / SNAPSHOT_US + 1) * SNAPSHOT_US;
            }
            one.addEvent(tk, ev.x(k), ev.y(k), ev.on(k));
        }
        assertTrue(a.size() > 200, what + ": segments " + a.size());
        for (int k = 0; k < Math.min(a.size(), b.size()); k++) assertEquals(a.get(k), b.get(k), what + ": row " + k);
        assertEquals(a.size(), b.size(), what + ": rows");
        assertEquals(state(run), state(one), what + ": the regions after the stream");
        for (int k = 0; k < Math.min(a.size(), c.size()); k++) assertEquals(a.get(k), c.get(k), what + ", general clustering: row " + k);
        assertEquals(a.size(), c.size(), what + ", general clustering: rows");
        assertEquals(state(run), state(general), what + ", general clustering: the regions after the stream");
        for (int k = 0; k < Math.min(a.size(), wk.size()); k++) assertEquals(a.get(k), wk.get(k), what + ", a walk at every prune: row " + k);
        assertEquals(a.size(), wk.size(), what + ", a walk at every prune: rows");
        assertEquals(state(run), state(walking), what + ", a walk at every prune: the regions after the stream");
        for (ElisedDetector d : List.of(run, one, general, walking))
            assertTrue(d.map.openConsistent(), what + ": open bytes out of step with the pixel states after the stream");
    }

    /** The stream through {@link ElisedDetector#addRun}, with a snapshot at every multiple of SNAPSHOT_US. */
    private static List<String> byRuns(ElisedDetector d, EventPacket ev) {
        List<String> out = new ArrayList<>();
        long[] t = ev.timestamps();
        short[] xs = ev.xs(), ys = ev.ys();
        byte[] ps = ev.polarities();
        int n = ev.size(), off = ev.offset();
        long next = (t[off] / SNAPSHOT_US + 1) * SNAPSHOT_US;
        int i = off;
        while (i < off + n) {
            i = d.addRun(t, xs, ys, ps, i, off + n, next);
            if (i < off + n) {
                snapshot(d, next, out);
                next = (t[i] / SNAPSHOT_US + 1) * SNAPSHOT_US;
            }
        }
        return out;
    }

    private static void snapshot(ElisedDetector d, long tUs, List<String> out) {
        // the clustering's neighbour bytes agree with every pixel's state (LevelLineMap.open)
        assertTrue(d.map.openConsistent(), "open bytes out of step with the pixel states before the snapshot at " + tUs);
        d.snapshot(tUs, (r, x1, y1, x2, y2) -> out.add(tUs + " " + r.id() + " " + Double.doubleToRawLongBits(x1) + " "
                + Double.doubleToRawLongBits(y1) + " " + Double.doubleToRawLongBits(x2) + " " + Double.doubleToRawLongBits(y2)));
    }

    /** Every live region's id, size and sums, to the last bit. */
    private static String state(ElisedDetector d) {
        StringBuilder sb = new StringBuilder();
        SupportPool p = d.regions();
        for (int i = 0; i < p.activeCount(); i++) {
            SupportRegion r = p.active(i);
            sb.append(r.id).append(':').append(r.count).append(' ').append(r.m10).append(' ').append(r.m02).append(' ')
                    .append(Double.doubleToRawLongBits(r.cos2Sum)).append(' ').append(Double.doubleToRawLongBits(r.w11)).append(' ')
                    .append(Double.doubleToRawLongBits(r.a4)).append(' ').append(Double.doubleToRawLongBits(r.b5)).append('\n');
        }
        return sb.toString();
    }

    private static EventPacket shifted(EventPacket in, long shift) {
        EventPacket out = new EventPacket(in.size());
        for (int i = 0; i < in.size(); i++) out.add(in.t(i) + shift, in.x(i), in.y(i), in.on(i));
        return out;
    }

    // ---- the naive Sobel ----

    private static final int[][] KX3 = {{-1, 0, 1}, {-2, 0, 2}, {-1, 0, 1}};
    private static final int[][] KX5 = {
            {-1, -2, 0, 2, 1},
            {-4, -8, 0, 8, 4},
            {-6, -12, 0, 12, 6},
            {-4, -8, 0, 8, 4},
            {-1, -2, 0, 2, 1}};

    /** A surface kept plainly: the latest time per pixel and polarity, null when it never fired. */
    private static final class NaiveSurface {
        final int w, h;
        final Long[][] t;

        NaiveSurface(int w, int h) {
            this.w = w;
            this.h = h;
            t = new Long[2][w * h];
        }

        void stamp(int x, int y, boolean on, long tUs) { t[on ? 1 : 0][y * w + x] = tUs; }

        /**
         * {sumX, normX, sumY, normY, used}: over the taps of the k×k window inside the sensor that
         * fired with an age tUs − t in [0, maxAge], Σ Kx·(t − tUs), Σ Kx·dx, and likewise for y
         * (Ky the transpose of Kx).
         */
        long[] sobel(int x, int y, boolean on, long tUs, long maxAge, int k) {
            int[][] kx = k == 3 ? KX3 : KX5;
            int r = k / 2;
            long sumX = 0, normX = 0, sumY = 0, normY = 0, used = 0;
            for (int dy = -r; dy <= r; dy++) {
                for (int dx = -r; dx <= r; dx++) {
                    if (dx == 0 && dy == 0) continue;
                    int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
                    Long tq = t[on ? 1 : 0][qy * w + qx];
                    if (tq == null) continue;
                    long age = tUs - tq;
                    if (age < 0 || age > maxAge) continue;
                    int wx = kx[dy + r][dx + r], wy = kx[dx + r][dy + r];
                    sumX += wx * (tq - tUs);
                    normX += wx * dx;
                    sumY += wy * (tq - tUs);
                    normY += wy * dy;
                    used++;
                }
            }
            return new long[]{sumX, normX, sumY, normY, used};
        }
    }

    /** TimestampSurface.gradient, 3×3 and 5×5, equals the naive Sobel exactly on random surfaces. */
    @Test
    void surfaceSobelIsTheNaiveOne() {
        SplittableRandom rnd = new SplittableRandom(25);
        int checked = 0, withGradient = 0, partial = 0;
        for (int round = 0; round < 200; round++) {
            int w = 1 + rnd.nextInt(12), h = 1 + rnd.nextInt(9);
            long base = rnd.nextBoolean() ? 0 : rnd.nextLong(1L << 40);
            TimestampSurface sf = new TimestampSurface(w, h);
            NaiveSurface nv = new NaiveSurface(w, h);
            long span = 1 + rnd.nextInt(100_000);
            // stamps in time order (the surface's epoch then follows the stream, as in use)
            long t = base;
            int stamps = rnd.nextInt(4 * w * h + 1);
            for (int i = 0; i < stamps; i++) {
                t += rnd.nextInt((int) Math.max(1, 2 * span / Math.max(1, stamps)) + 1);
                int x = rnd.nextInt(w), y = rnd.nextInt(h);
                boolean on = rnd.nextBoolean();
                sf.update(x, y, on, t);
                nv.stamp(x, y, on, t);
            }
            for (int q = 0; q < 50; q++) {
                int x = rnd.nextInt(w), y = rnd.nextInt(h);
                boolean on = rnd.nextBoolean();
                // the query time around the latest stamps, maxAge across the stamps' ages
                long tq = t - rnd.nextInt((int) span / 4 + 1) + rnd.nextInt(50);
                long maxAge = 1 + rnd.nextInt((int) span);
                for (int k : new int[]{3, 5}) {
                    int used = sf.gradient(x, y, on, tq, maxAge, k);
                    long[] e = nv.sobel(x, y, on, tq, maxAge, k);
                    String what = "round " + round + " " + w + "x" + h + " (" + x + "," + y + "," + on + ") t=" + tq + " maxAge=" + maxAge + " k=" + k;
                    boolean any = (e[0] | e[2]) != 0;
                    assertEquals(any ? e[4] : 0, used, what + ": taps used");
                    assertEquals(e[1] > 0 ? (double) e[0] / e[1] : 0, sf.gx(), what + ": gx");
                    assertEquals(e[3] > 0 ? (double) e[2] / e[3] : 0, sf.gy(), what + ": gy");
                    checked++;
                    if (any) withGradient++;
                    if (any && e[4] < (k == 3 ? 8 : 24) && e[4] > 0) partial++;
                }
            }
        }
        assertTrue(withGradient > checked / 4 && partial > checked / 10, "the random surfaces exercise the kernel: " + checked
                + " queries, " + withGradient + " with a gradient, " + partial + " with part of the taps");
    }

    /**
     * The fused loop's Sobel (addRun, 3×3; and the 5×5 it hands to addOne): after each event of a
     * random stream, the pixel has an angle exactly when the naive Sobel of its polarity's surface
     * is non-zero, and that angle is the naive gradient's level line (doubled-angle vector within
     * float rounding).
     */
    @Test
    void fusedLoopSobelIsTheNaiveOne() {
        SplittableRandom rnd = new SplittableRandom(2025);
        int events = 0, angles = 0;
        for (int round = 0; round < 60; round++) {
            int w = 2 + rnd.nextInt(14), h = 2 + rnd.nextInt(10);
            int k = round % 2 == 0 ? 3 : 5;
            long maxAge = 50 + rnd.nextInt(5000);
            ElisedDetector d = new ElisedDetector(w, h, 16 + rnd.nextInt(200));
            d.setSobelSize(k);
            d.setMaxAgeUs(maxAge);
            // the Sobel alone: no flatness test (the paths' agreement on it is checked above)
            d.setMinSlownessUsPerPx(0);
            d.setGuardedMerges(rnd.nextBoolean());
            NaiveSurface nv = new NaiveSurface(w, h);
            int n = 2000;
            long[] ts = new long[1];
            short[] xs = new short[1], ys = new short[1];
            byte[] ps = new byte[1];
            long t = rnd.nextBoolean() ? 0 : (1L << 30) - rnd.nextInt(1_000_000);
            for (int i = 0; i < n; i++) {
                t += rnd.nextInt((int) (12 * maxAge / (w * h)) + 2);
                int x = rnd.nextInt(w), y = rnd.nextInt(h);
                boolean on = rnd.nextInt(4) != 0;
                ts[0] = t; xs[0] = (short) x; ys[0] = (short) y; ps[0] = (byte) (on ? 1 : 0);
                long[] e = nv.sobel(x, y, on, t, maxAge, k);
                nv.stamp(x, y, on, t);
                assertEquals(1, d.addRun(ts, xs, ys, ps, 0, 1, Long.MAX_VALUE));
                LevelLineMap m = d.pixelMap();
                int p = y * w + x;
                boolean any = (e[0] | e[2]) != 0;
                String what = "round " + round + " event " + i + " (" + x + "," + y + "," + on + ") k=" + k;
                assertEquals(any, m.hasAngle(p), what + ": has an angle");
                if (any) {
                    double gx = e[1] > 0 ? (double) e[0] / e[1] : 0, gy = e[3] > 0 ? (double) e[2] / e[3] : 0;
                    double r2 = gx * gx + gy * gy;
                    assertEquals((gy * gy - gx * gx) / r2, m.c2(p), 2e-6, what + ": cos 2ω");
                    assertEquals(-2 * gx * gy / r2, m.s2(p), 2e-6, what + ": sin 2ω");
                    angles++;
                }
                events++;
                if (i % 500 == 499) d.snapshot(t + 1, null);
            }
        }
        assertTrue(angles > events / 4 && angles < events * 9 / 10, angles + " of " + events + " events with an angle");
    }
}
