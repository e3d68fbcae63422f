package io.aerkit.eval;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.sim.TrueSegment;

import java.util.List;

/** The true edges at one time as a drawable result (white), for renders that compare with truth. */
public record TruthEdges(long timeUs, List<TrueSegment> edges) implements Result {
    @Override
    public void draw(OverlayCanvas canvas) {
        // generator coordinates have pixel centres at integers, the overlay's at +0.5
        for (TrueSegment e : edges) canvas.line(e.x0() + 0.5, e.y0() + 0.5, e.x1() + 0.5, e.y1() + 0.5, 0xFFFFFF);
    }
}
