package io.aerkit.eval;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class SegmentsEvaluatorTest {
    @TempDir
    Path dir;

    private Path write(String body) throws IOException {
        Path f = dir.resolve("labels.csv");
        Files.writeString(f, "window,t_us,x,y,label\n" + body);
        return f;
    }

    @Test
    void scoresTheBestClusterPerWindowAndObject() throws IOException {
        // window 0: object events 0..3; cluster 7 holds 0,1,2 and 4 -> IoU 3/5; cluster 9 holds 3 and 5 -> 1/5
        // window 1: object 1 events 6,7 exactly cluster 7 -> IoU 1; object 2 event 8 only noise -> IoU 0
        Path f = write("0,1,0,0,7\n0,2,0,0,7\n0,3,0,0,7\n0,4,0,0,9\n0,5,0,0,7\n0,6,0,0,9\n"
                + "1,7,0,0,3\n1,8,0,0,7\n1,9,0,0,7\n1,10,0,0,-1\n");
        int[] truth = {1, 1, 1, 1, 0, 0, 0, 1, 1, 2};
        SegmentsEvaluator ev = SegmentsEvaluator.score(SegmentsEvaluator.Labels.read(f), i -> truth[(int) i], truth.length);
        assertEquals(2, ev.windows());
        assertEquals(3, ev.scores().size());
        assertEquals(3.0 / 5, ev.scores().get(0).iou(), 1e-12);
        assertEquals(7, ev.scores().get(0).bestCluster());
        assertEquals(1.0, ev.scores().get(1).iou(), 1e-12);
        assertEquals(0.0, ev.scores().get(2).iou(), 1e-12);
        assertFalse(ev.scores().get(2).detected());
        assertEquals((0.6 + 1 + 0) / 3, ev.meanIou(), 1e-12);
        assertEquals(2.0 / 3, ev.detectionRate(), 1e-12);
    }

    @Test
    void objectsBelowTheLeastSizeAreCountedNotScored() throws IOException {
        // as above; with at least 2 events per (window, object), window 1's object 2 (one event) is left out
        Path f = write("0,1,0,0,7\n0,2,0,0,7\n0,3,0,0,7\n0,4,0,0,9\n0,5,0,0,7\n0,6,0,0,9\n"
                + "1,7,0,0,3\n1,8,0,0,7\n1,9,0,0,7\n1,10,0,0,-1\n");
        int[] truth = {1, 1, 1, 1, 0, 0, 0, 1, 1, 2};
        SegmentsEvaluator ev = SegmentsEvaluator.score(SegmentsEvaluator.Labels.read(f), i -> truth[(int) i], truth.length, 2);
        assertEquals(2, ev.scores().size());
        assertEquals(1, ev.objectsBelowMinimum());
        assertEquals((0.6 + 1) / 2, ev.meanIou(), 1e-12);
        assertEquals(1.0, ev.detectionRate(), 1e-12);
        assertEquals(1L, ev.report().get("objects_below_min"));
        // 0 scores every object, as the three-argument form
        assertEquals(0, SegmentsEvaluator.score(SegmentsEvaluator.Labels.read(f), i -> truth[(int) i], truth.length, 0).objectsBelowMinimum());
        assertThrows(IllegalArgumentException.class,
                () -> SegmentsEvaluator.score(SegmentsEvaluator.Labels.read(f), i -> truth[(int) i], truth.length, -1));
    }

    @Test
    void aCountThatDiffersFromTheTruthIsAnError() throws IOException {
        Path f = write("0,1,0,0,1\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SegmentsEvaluator.score(SegmentsEvaluator.Labels.read(f), i -> 0, 2));
        assertTrue(e.getMessage().contains("labels.csv") && e.getMessage().contains("1 labelled events"), e.getMessage());
    }

    @Test
    void aBadLineNamesFileAndLine() throws IOException {
        Path f = write("0,1,0,0,1\n0,2,0,zero\n");
        IOException e = assertThrows(IOException.class, () -> SegmentsEvaluator.Labels.read(f));
        assertTrue(e.getMessage().contains("labels.csv: line 3"), e.getMessage());
    }
}
