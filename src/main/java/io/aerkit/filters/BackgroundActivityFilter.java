package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.LongParam;

import java.util.Arrays;

/**
 * Background-activity (noise) filter: an event passes when one of its 8 neighbours (not the pixel
 * itself) had an event, passed or not, within {@code windowUs} before it. Each event stamps its
 * time into its neighbours' cells of a support map padded by one pixel, so the test is one read
 * and the update eight writes, with no border branches.
 */
public final class BackgroundActivityFilter extends AbstractEventFilter {
    private static final long NEVER = Long.MIN_VALUE / 4;

    private final LongParam windowUs = params.longParam("windowUs", 10_000, 1, 60_000_000, "µs",
            "An event passes when a neighbour fired at most this long before");
    private long[] support = new long[0];
    private int width;
    private int height;
    private int stride;

    public BackgroundActivityFilter() {
        super("ba", "Background-activity filter: passes events supported by a recent neighbour");
    }

    @Override
    protected void onInitialize(SensorGeometry g) {
        width = g.width();
        height = g.height();
        stride = width + 2;
        support = new long[stride * (height + 2)];
        reset();
    }

    @Override
    public void reset() {
        Arrays.fill(support, NEVER);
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
        long[] s = support;
        long win = windowUs.get();
        int w = width;
        int h = height;
        int st = stride;
        int k = 0;
        int outside = 0;
        for (int i = in.offset(), end = i + n; i < end; i++) {
            int x = xs[i] & 0xFFFF;
            int y = ys[i] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            long ti = t[i];
            int c = (y + 1) * st + x + 1;
            if (ti - s[c] <= win) {
                ot[k] = ti;
                ox[k] = xs[i];
                oy[k] = ys[i];
                op[k] = ps[i];
                k++;
            }
            s[c - st - 1] = ti; s[c - st] = ti; s[c - st + 1] = ti;
            s[c - 1] = ti;                      s[c + 1] = ti;
            s[c + st - 1] = ti; s[c + st] = ti; s[c + st + 1] = ti;
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        return out;
    }
}
