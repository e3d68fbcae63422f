package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.BoolParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

/**
 * Region of interest: passes events inside the rectangle [x, x+width) × [y, y+height), or outside
 * it when {@code invert} is set. A width or height of 0 extends the region to the sensor's edge.
 * Events outside the sensor are dropped and counted as "outside_sensor" (also when inverted). No
 * state beyond the sensor size.
 */
public final class RegionOfInterestFilter extends AbstractEventFilter {
    private final IntParam x0 = params.intParam("x", 0, 0, 32767, "px", "Left edge of the region");
    private final IntParam y0 = params.intParam("y", 0, 0, 32767, "px", "Top edge of the region");
    private final IntParam roiWidth = params.intParam("width", 0, 0, 32767, "px", "Width of the region (0: to the right edge)");
    private final IntParam roiHeight = params.intParam("height", 0, 0, 32767, "px", "Height of the region (0: to the bottom edge)");
    private final BoolParam invert = params.boolParam("invert", false, "Pass the events outside the region instead");

    public RegionOfInterestFilter() {
        super("roi", "Passes events inside (or outside) a rectangular region of interest");
    }

    @Override
    protected void onInitialize(SensorGeometry g) { }

    @Override
    public void reset() { }

    @Override
    public void saveState(StateWriter out) { writeStateHeader(out, 1); }

    @Override
    public void restoreState(StateReader in) { readStateHeader(in, 1); }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        int xa = x0.get();
        int ya = y0.get();
        int xb = roiWidth.get() == 0 ? Integer.MAX_VALUE : xa + roiWidth.get();
        int yb = roiHeight.get() == 0 ? Integer.MAX_VALUE : ya + roiHeight.get();
        boolean inv = invert.get();
        int w = geometry().width();
        int h = geometry().height();
        int n = in.size();
        byte[] keep = keepMask(n);
        short[] xs = in.xs();
        short[] ys = in.ys();
        int outside = 0;
        for (int i = 0, j = in.offset(); i < n; i++, j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) {
                outside++;
                keep[i] = 0;
                continue;
            }
            boolean inside = x >= xa && x < xb && y >= ya && y < yb;
            keep[i] = inside != inv ? (byte) 1 : (byte) 0;
        }
        drops.add("outside_sensor", outside);
        return select(in, keep);
    }
}
