package io.aerkit.segment;

import io.aerkit.pipeline.OverlayCanvas;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The result kinds' rows and drawing: what run, batch and the viewer use with no per-filter code. */
class SegmentResultsTest {
    @Test
    void labelsWriteOneRowPerEventAndDrawEachEventInItsClustersColour() {
        SegmentLabels l = new SegmentLabels(3, 300, new long[]{100, 200, 300}, new short[]{1, 2, 3}, new short[]{4, 5, 6},
                new int[]{7, -1, 9});
        StringBuilder sb = new StringBuilder();
        SegmentLabels.KIND.appendRows(l, sb);
        assertEquals("3,100,1,4,7\n3,200,2,5,-1\n3,300,3,6,9\n", sb.toString());
        assertEquals("labels.csv", SegmentLabels.KIND.fileName());
        assertEquals("window,t_us,x,y,label", SegmentLabels.KIND.header());
        List<int[]> px = new ArrayList<>();
        l.draw(new OverlayCanvas() {
            @Override public void line(double x1, double y1, double x2, double y2, int rgb) { }
            @Override public void circle(double cx, double cy, double radius, int rgb) { }
            @Override public void text(double x, double y, String text, int rgb) { }
            @Override public void pixel(int x, int y, int rgb) { px.add(new int[]{x, y, rgb}); }
        });
        assertEquals(3, px.size());
        assertEquals(OverlayCanvas.colorForId(7), px.get(0)[2]);
        assertEquals(SegmentLabels.NOISE_RGB, px.get(1)[2]);
        assertEquals(OverlayCanvas.colorForId(9), px.get(2)[2]);
        assertEquals(3, px.get(2)[0]);
        assertEquals(6, px.get(2)[1]);
    }

    @Test
    void windowsAndModelsRows() {
        StringBuilder sb = new StringBuilder();
        SegmentWindow.KIND.appendRows(new SegmentWindow(2, 1000, 41000, 15000, 2), sb);
        assertEquals("2,1000,41000,15000,2,0.040000\n", sb.toString());
        sb.setLength(0);
        SegmentModels.KIND.appendRows(new SegmentModels(2, 41000, new long[]{5}, new double[][]{{80, -1.5, 0, 0.25}},
                new int[]{1200}, new double[]{10, 20}), sb);
        assertEquals("2,41000,5,80.000,-1.500,0.000000,0.250000,1200,10.000,20.000\n", sb.toString());
    }
}
