package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.Parameter.LongParam;

/**
 * Refractory period: after a pixel passes an event, further events at that pixel (either
 * polarity) within {@code periodUs} are blocked. The reference is the last <em>passed</em> event,
 * so a steadily firing pixel passes one event per period. Events outside the sensor are dropped and
 * counted as "outside_sensor".
 */
public final class RefractoryFilter extends TimestampMapFilter {
    private final LongParam periodUs = params.longParam("periodUs", 1000, 0, 60_000_000, "µs",
            "Minimum time between two passed events at one pixel");

    public RefractoryFilter() {
        super("refractory", "Blocks events at a pixel for a refractory period after it fired", 0);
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
        long[] last = map;
        long period = periodUs.get();
        int w = width;
        int h = height;
        int outside = 0;
        int k = 0;
        for (int j = in.offset(), end = j + n; j < end; j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            int idx = y * w + x;
            long tj = t[j];
            ot[k] = tj;
            ox[k] = (short) x;
            oy[k] = (short) y;
            op[k] = ps[j];
            if (tj - last[idx] >= period) {
                last[idx] = tj;
                k++;
            }
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        return out;
    }
}
