package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.LongParam;

import java.util.Arrays;

/**
 * Refractory period: after a pixel passes an event, further events at that pixel (either
 * polarity) within {@code periodUs} are blocked. The reference is the last <em>passed</em> event,
 * so a steadily firing pixel passes one event per period. Events outside the sensor are dropped and
 * counted as "outside_sensor".
 */
public final class RefractoryFilter extends AbstractEventFilter {
    private static final long NEVER = Long.MIN_VALUE / 4;

    private final LongParam periodUs = params.longParam("periodUs", 1000, 0, 60_000_000, "µs",
            "Minimum time between two passed events at one pixel");
    private long[] lastPassUs = new long[0];
    private int width;
    private int height;

    public RefractoryFilter() {
        super("refractory", "Blocks events at a pixel for a refractory period after it fired");
    }

    @Override
    protected void onInitialize(SensorGeometry g) {
        width = g.width();
        height = g.height();
        lastPassUs = new long[g.pixels()];
        reset();
    }

    @Override
    public void reset() {
        Arrays.fill(lastPassUs, NEVER);
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        int n = in.size();
        EventPacket out = output(n);
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        long[] ot = out.timestamps();
        short[] ox = out.xs();
        short[] oy = out.ys();
        byte[] op = out.polarities();
        long[] last = lastPassUs;
        long period = periodUs.get();
        int w = width;
        int h = height;
        int k = 0;
        int outside = 0;
        for (int i = in.offset(), end = i + n; i < end; i++) {
            int x = xs[i] & 0xFFFF;
            int y = ys[i] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            int idx = y * w + x;
            long ti = t[i];
            if (ti - last[idx] >= period) {
                last[idx] = ti;
                ot[k] = ti;
                ox[k] = xs[i];
                oy[k] = ys[i];
                op[k] = ps[i];
                k++;
            }
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        return out;
    }
}
