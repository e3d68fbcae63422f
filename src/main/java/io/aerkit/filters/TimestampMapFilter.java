package io.aerkit.filters;

import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/**
 * Base of filters that keep one timestamp per pixel in a flat map, optionally padded by a border
 * of {@code pad} pixels so neighbourhood writes need no bounds checks. Reset sets every cell to
 * {@link #NEVER}, a time far enough in the past that any difference with it is huge but cannot
 * overflow. The map is the whole state ({@link #saveState}: tag {@code name/1}, sensor size, map).
 */
abstract class TimestampMapFilter extends AbstractEventFilter {
    static final long NEVER = Long.MIN_VALUE / 4;

    private final int pad;
    protected long[] map = new long[0];
    protected int width;
    protected int height;
    /** Row length of the map: width + 2·pad. */
    protected int stride;

    TimestampMapFilter(String name, String description, int pad) {
        super(name, description);
        this.pad = pad;
    }

    @Override
    protected final void onInitialize(SensorGeometry g) {
        width = g.width();
        height = g.height();
        stride = width + 2 * pad;
        map = new long[stride * (height + 2 * pad)];
        reset();
    }

    @Override
    public void reset() {
        Arrays.fill(map, NEVER);
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.longs(map);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        in.longs(map);
    }

    /** Map index of pixel (x, y) (inside the sensor). */
    protected final int cell(int x, int y) {
        return (y + pad) * stride + x + pad;
    }
}
