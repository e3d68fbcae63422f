package io.aerkit.eval;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The support measure of {@code elised}'s segments on real recordings of ../shared/data (skipped,
 * and said so, when absent), with and without {@code hotpixel} before it, as {@code aerkit run}
 * reports it in summary.json: the chain's output events against the filter's snapshots.
 */
class RealSupportTest {
    private static SegmentSupport support(String file, String chain) throws Exception {
        FilterChain c = FilterRegistry.discover().chain(chain, List.of());
        try (RecordingReader r = Formats.open(TestData.file("real/" + file))) {
            SensorGeometry g = r.geometry();
            c.initialize(g);
            SegmentSupport m = new SegmentSupport(g.width(), g.height());
            c.stages().get(c.size() - 1).filter().results().subscribe(SegmentSnapshot.KIND, m::addSnapshot);
            Batch b = new Batch();
            while (r.read(b)) c.process(b, m::addEvents);
            m.finish();
            return m;
        }
    }

    @Test
    void segmentsAreSupportedAboveChanceOnTheSlowAndFlickeringRecordingsWithAndWithoutHotpixel() throws Exception {
        // measured 2026-12-24 14:10 with the defaults (in brackets: before issue 27's detector changes):
        // dark box 0.956 against chance 0.466 (0.41 against 0.34), tmpdiff 0.884 against 0.772
        // (0.74 against 0.68), aestream_davis 0.99 against 0.93: the goal, 0.85 on every
        // recording and chance + 0.3 on the dark box, is met
        String[][] cases = {
                {"dvs128_moving_dark_box_aedat2.aedat", "0.85", "0.3"},
                {"dvs128_tmpdiff_2007_aedat1.dat", "0.85", "0.05"},
                {"aestream_davis.aedat4", "0.95", "0.03"}};
        for (String[] k : cases) {
            SegmentSupport plain = support(k[0], "elised");
            SegmentSupport hot = support(k[0], "hotpixel,elised");
            String m = k[0] + ": " + plain.report() + " with hotpixel " + hot.report();
            System.out.println("RealSupportTest " + m);
            assertTrue(plain.segmentsPerSnapshot() >= 3, m);
            assertTrue(plain.support() >= Double.parseDouble(k[1]), m);
            assertTrue(plain.support() >= plain.chance() + Double.parseDouble(k[2]), m);
            assertEquals(plain.support(), hot.support(), 0.05, m);
        }
    }

    @Test
    void theHdClipIsScoredEvery50000EventsAndItsSegmentsAreSupported() throws Exception {
        // measured 2026-12-24: 5 scored snapshots in the 8.8 ms clip (every 20 ms: 2, both before
        // the buffer of 28,800 events had filled), support 1.00 against chance 0.78, 24.8
        // segments per scored snapshot (the first one, before the buffer fills, has none)
        SegmentSupport s = support("expelliarmus_evt3_sample.raw", "elised");
        String m = s.report().toString();
        System.out.println("RealSupportTest expelliarmus_evt3_sample.raw: " + m);
        assertTrue(s.snapshots() >= 4, m);
        assertTrue(s.support() >= 0.85 && s.support() >= s.chance() + 0.1, m);
        assertTrue(s.segmentsPerSnapshot() >= 10, m);
    }

    @Test
    void everyOtherRealRecordingsSegmentsAreSupported() throws Exception {
        // measured 2026-12-24 14:10 (support, chance): grasp 0.989 (0.933), tonic_sample 0.991
        // (0.904), faery_evt2 0.992 (0.819), expelliarmus_evt2 0.980 (0.820), tonic_sample_ncars
        // 1.00 (0.79; 2009 events, 0.8 segments per snapshot)
        for (String f : new String[] {"dvs128_grasp_2007_aedat1.dat", "tonic_sample.aedat4", "faery_evt2.raw",
                "expelliarmus_evt2_sample.raw", "tonic_sample_ncars.dat"}) {
            SegmentSupport s = support(f, "elised");
            String m = f + ": " + s.report();
            System.out.println("RealSupportTest " + m);
            assertTrue(s.support() >= 0.85 && s.support() > s.chance(), m);
        }
    }
}
