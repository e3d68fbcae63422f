package io.aerkit.segment;

import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The segment filter on generator streams, scored against the generator's exact per-event labels
 * (short runs: a few 15 000-event windows each; the full figures are in docs/segmentation.md).
 */
class SegmentFilterTest {
    @Test
    void separatesTheObjectFromADenselyTexturedBackground() {
        SegmentOnGenerator r = new SegmentOnGenerator("independent-object", 160_000, 5, List.of(), List.of());
        System.out.println("segment, independent-object: " + r.score);
        assertEquals(r.events, r.labels.stream().mapToInt(SegmentLabels::size).sum(), "every event is labelled");
        assertTrue(r.score.windows() >= 4, r.score.toString());
        assertTrue(r.score.detectionRate() >= MIN_DETECTION_DENSE, r.score.toString());
        assertTrue(r.score.meanIou() >= MIN_IOU_DENSE, r.score.toString());
        // a full window late in the run: two clusters, background (80, 0) px/s and object (-60, 50) px/s
        SegmentModels last = r.models.get(r.models.size() - 2);
        assertEquals(2, last.size(), "clusters of a full window");
        double[] a = last.model(0);
        double[] b = last.model(1);
        double[] bg = a[0] > 0 ? a : b;
        double[] obj = a[0] > 0 ? b : a;
        assertEquals(80, bg[0], 12, "background vx");
        assertEquals(0, bg[1], 5, "background vy");
        assertEquals(-60, obj[0], 10, "object vx");
        assertEquals(50, obj[1], 12, "object vy");
    }

    @Test
    void separatesScatteredBlobs() {
        SegmentOnGenerator r = new SegmentOnGenerator("scattered-blobs", 600_000, 5, List.of(), List.of());
        System.out.println("segment, scattered-blobs: " + r.score);
        assertTrue(r.score.detectionRate() >= MIN_DETECTION_BLOBS, r.score.toString());
        assertTrue(r.score.meanIou() >= MIN_IOU_BLOBS, r.score.toString());
    }

    /**
     * What these short runs reach now (dense, 0.16 s: IoU 0.646, 4 of 5 windows; blobs, 0.6 s: IoU 0.776, 15 of 18 objects),
     * a little below for platform differences: regression bounds, well under the targets
     * (docs/segmentation.md has the longer runs and what is not met).
     */
    static final double MIN_IOU_DENSE = 0.6;
    static final double MIN_DETECTION_DENSE = 0.8;
    static final double MIN_IOU_BLOBS = 0.72;
    static final double MIN_DETECTION_BLOBS = 0.8;
}
