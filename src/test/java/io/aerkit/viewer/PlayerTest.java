package io.aerkit.viewer;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.filters.RefractoryFilter;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The playback thread without a window: run-to, step, seek by re-opening, chain edits, overlays, trails, failures. */
class PlayerTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;
    private final LinkedBlockingQueue<Snapshot> snapshots = new LinkedBlockingQueue<>();
    private final SyntheticBarReader[] last = new SyntheticBarReader[1];
    private final Player player = new Player(snapshots::add, (p, o) -> last[0] = new SyntheticBarReader(p, o, G, 1e6, 0.5, 1_000_000));

    @AfterEach
    void close() { player.close(); }

    private Snapshot open(FilterChain chain) throws Exception {
        player.setChain(chain, null);
        player.open(Path.of("bar")).get(10, TimeUnit.SECONDS);
        return null;
    }

    @Test
    void runToShowsTheBarAtThatTimeAndTheFilterOverlay() throws Exception {
        open(new FilterChain(List.of(new LineProbeFilter())));
        player.setWindowUs(5_000);
        Snapshot s = player.runTo(300_000).get(10, TimeUnit.SECONDS);
        assertTrue(s.timeUs() >= 300_000 && s.timeUs() < 301_000, "time " + s.timeUs());
        assertTrue(!s.playing() && !s.atEnd());
        assertBarAt(s.image(), 300_000, 5_000);
        assertEquals(1, s.overlays().size(), "one line result, no trail (a long line is not point-like)");
        assertEquals(1, s.stages().size());
        assertEquals(s.stages().get(0).eventsIn(), player.eventsIn());
    }

    @Test
    void seekWithoutIndexReopensSkipsAndClearsTheImage() throws Exception {
        open(new FilterChain());
        player.setWindowUs(5_000);
        player.runTo(200_000).get(10, TimeUnit.SECONDS);
        SyntheticBarReader first = last[0];
        player.seek(700_000);
        Snapshot s = player.runTo(702_000).get(10, TimeUnit.SECONDS);
        assertTrue(last[0] != first, "a reader without seek is re-opened");
        assertTrue(s.timeUs() >= 702_000 && s.timeUs() < 703_000, "time " + s.timeUs());
        assertBarAt(s.image(), s.timeUs(), 2_000);
    }

    @Test
    void stepAdvancesByOneWindowAndChainEditsApplyBetweenBatches() throws Exception {
        open(new FilterChain());
        player.setWindowUs(10_000);
        player.runTo(100_000).get(10, TimeUnit.SECONDS);
        player.edit(c -> c.add(new RefractoryFilter()), null);
        snapshots.clear();
        player.step();
        Snapshot s = awaitSnapshot(x -> x.timeUs() >= 110_000);
        assertTrue(s.timeUs() < 111_000 && !s.playing(), "time " + s.timeUs());
        assertEquals(1, s.stages().size());
        assertEquals("refractory", s.stages().get(0).label());
        assertTrue(s.stages().get(0).eventsIn() > 0 && s.stages().get(0).eventsIn() <= 11_000, "only the step's events reach the new filter");
    }

    @Test
    void pointResultsGetAFadingTrailAndFailuresAreReported() throws Exception {
        open(new FilterChain(List.of(new PointProbe())));
        Snapshot s = player.runTo(100_000).get(10, TimeUnit.SECONDS);
        assertTrue(s.overlays().size() > 5, "latest point plus its trail: " + s.overlays().size());
        assertEquals(1f, s.overlays().get(s.overlays().size() - 1).alpha());
        assertTrue(s.overlays().get(0).alpha() < 1f);
        player.edit(c -> c.add(new Boom()), null);
        Snapshot f = player.runTo(200_000).get(10, TimeUnit.SECONDS);
        assertNotNull(f.message());
        assertTrue(f.message().startsWith("filter boom failed at t = "), f.message());
        assertTrue(!f.playing());
    }

    /** --calib reaches the chain of the opened recording; undistort then moves the bar's events. */
    @Test
    void theCalibrationReachesTheChain() throws Exception {
        io.aerkit.camera.CameraCalibration c = io.aerkit.camera.CameraCalibration.of(150, 150, 119.5, 89.5,
                io.aerkit.camera.CameraCalibration.Distortion.RADTAN, new double[]{-0.45, 0.2}, 240, 180, "--calib");
        io.aerkit.filters.UndistortFilter u = new io.aerkit.filters.UndistortFilter();
        player.setCalibration(c);
        open(new FilterChain(List.of(u)));
        Snapshot s = player.runTo(100_000).get(10, TimeUnit.SECONDS);
        assertEquals(c, u.calibration().orElseThrow());
        assertTrue(s.stages().get(0).eventsOut() > 0, "undistort passes the bar's events");
        assertEquals(null, s.message());
    }

    /** Adding undistort with no calibration is reported in the status message; the chain and playback go on. */
    @Test
    void aFilterThatCannotStartIsReportedAndNotAdded() throws Exception {
        open(new FilterChain());
        player.runTo(50_000).get(10, TimeUnit.SECONDS);
        player.edit(c -> c.add(new io.aerkit.filters.UndistortFilter()), null);
        Snapshot s = player.runTo(100_000).get(10, TimeUnit.SECONDS);
        assertNotNull(s.message());
        assertTrue(s.message().startsWith("undistort needs a camera calibration"), s.message());
        assertEquals(0, s.stages().size());
        assertTrue(s.timeUs() >= 99_000, "playback went on to " + s.timeUs());
    }

    /** A loaded chain that cannot start is reported and the chain before it stays; a chain file's calibration lets it start. */
    @Test
    void aLoadedChainThatCannotStartLeavesThePreviousChain() throws Exception {
        FilterChain before = new FilterChain();
        before.add(new io.aerkit.filters.PolarityFilter());
        open(before);
        player.runTo(50_000).get(10, TimeUnit.SECONDS);
        FilterChain undistorting = new FilterChain();
        undistorting.add(new io.aerkit.filters.UndistortFilter());
        player.setChain(undistorting, null, null);
        Snapshot s = player.runTo(100_000).get(10, TimeUnit.SECONDS);
        assertNotNull(s.message());
        assertTrue(s.message().startsWith("undistort needs a camera calibration"), s.message());
        assertTrue(player.chain() == before, "the chain that could not start replaced the running one");
        assertEquals(1, s.stages().size());
        io.aerkit.camera.CameraCalibration cal = io.aerkit.io.calib.CalibrationSpec.inline(
                (G.width() / 2.0) + "," + (G.width() / 2.0) + "," + (G.width() / 2.0 - 0.5) + "," + (G.height() / 2.0 - 0.5));
        player.setChain(undistorting, cal, null);
        player.runTo(150_000).get(10, TimeUnit.SECONDS);
        assertTrue(player.chain() == undistorting, "with the chain file's calibration the chain starts");
    }

    private Snapshot awaitSnapshot(java.util.function.Predicate<Snapshot> p) throws InterruptedException {
        long end = System.nanoTime() + 10_000_000_000L;
        while (System.nanoTime() < end) {
            Snapshot s = snapshots.poll(100, TimeUnit.MILLISECONDS);
            if (s != null && p.test(s)) return s;
        }
        throw new AssertionError("no matching snapshot within 10 s");
    }

    /** Every event pixel lies on the bar as it swept during (t − window, t], and there are many. */
    private void assertBarAt(BufferedImage img, long tUs, long windowUs) {
        SyntheticBarReader bar = last[0];
        double cx = G.width() / 2.0, cy = G.height() / 2.0;
        int events = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = img.getRGB(x, y) & 0xFFFFFF;
                if (c != EventImage.ON_COLOR && c != EventImage.OFF_COLOR) continue;
                events++;
                double best = Double.MAX_VALUE;
                for (long t = tUs - windowUs; t <= tUs; t += 250) {
                    double a = bar.angleAt(t);
                    double d = Math.abs(-(x + 0.5 - cx) * Math.sin(a) + (y + 0.5 - cy) * Math.cos(a));
                    best = Math.min(best, d);
                }
                assertTrue(best < 2.5, "pixel (" + x + "," + y + ") is " + best + " px from the bar at t=" + tUs);
            }
        }
        assertTrue(events > 100, "event pixels: " + events);
    }

    /** Publishes a small circle at the mean of each packet. */
    static final class PointProbe extends AbstractEventFilter {
        record Point(long timeUs, double x, double y) implements Result {
            @Override public void draw(OverlayCanvas c) { c.circle(x, y, 3, 0x00FFFF); }
        }
        static final ResultKind<Point> KIND = new ResultKind<>("points", "points.csv", "", Point.class, (r, sb) -> { });
        PointProbe() { super("pointprobe", "test"); results.declare(KIND); }
        @Override protected void onInitialize(SensorGeometry g) { }
        @Override public void reset() { }
        @Override
        public EventPacket filterPacket(EventPacket in) {
            if (in.isEmpty()) return in;
            double sx = 0, sy = 0;
            for (int i = 0; i < in.size(); i++) { sx += in.x(i); sy += in.y(i); }
            results.publish(KIND, new Point(in.lastTimestamp(), sx / in.size(), sy / in.size()));
            return in;
        }
    }

    /** Fails on its first packet. */
    static final class Boom extends AbstractEventFilter {
        Boom() { super("boom", "test"); }
        @Override protected void onInitialize(SensorGeometry g) { }
        @Override public void reset() { }
        @Override public EventPacket filterPacket(EventPacket in) { throw new IllegalStateException("boom"); }
    }
}
