package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.Parameter.LongParam;

/**
 * Background-activity (noise) filter: an event passes when one of its 8 neighbours (not the pixel
 * itself) had an event, passed or not, within {@code windowUs} before it. Each event stamps its
 * time into its neighbours' cells of a support map padded by one pixel, so the test is one read
 * and the update eight writes, with no border branches.
 */
public final class BackgroundActivityFilter extends TimestampMapFilter {
    private final LongParam windowUs = params.longParam("windowUs", 10_000, 1, 60_000_000, "µs",
            "An event passes when a neighbour fired at most this long before");

    public BackgroundActivityFilter() {
        super("ba", "Background-activity filter: passes events supported by a recent neighbour", 1);
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        // one fused pass (test, copy, advance when passed): measured 1.5x faster than a mask plus select()
        int n = in.size();
        EventPacket out = output(n + 1);
        long[] t = in.timestamps();
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        long[] ot = out.timestamps();
        short[] ox = out.xs();
        short[] oy = out.ys();
        byte[] op = out.polarities();
        long[] s = map;
        long win = windowUs.get();
        int w = width;
        int h = height;
        int st = stride;
        int outside = 0;
        int k = 0;
        for (int j = in.offset(), end = j + n; j < end; j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            long tj = t[j];
            int c = (y + 1) * st + x + 1;
            ot[k] = tj;
            ox[k] = (short) x;
            oy[k] = (short) y;
            op[k] = ps[j];
            if (tj - s[c] <= win) k++;
            s[c - st - 1] = tj; s[c - st] = tj; s[c - st + 1] = tj;
            s[c - 1] = tj;                      s[c + 1] = tj;
            s[c + st - 1] = tj; s[c + st] = tj; s[c + st + 1] = tj;
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        return out;
    }
}
