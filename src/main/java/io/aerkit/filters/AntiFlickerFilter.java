package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/**
 * Anti-flicker: removes the events of pixels that blink periodically within a frequency band, as a
 * mains-powered lamp does (an OFF burst once per period as the light dips, ON events as it recovers).
 *
 * <p>Per pixel it keeps the time of the last accepted ON→OFF transition (the start of a dip), the
 * period before it, the polarity of the last event and a count of consecutive periods that lie in
 * the band and agree with the one before within {@code jitter}. A transition closer than the band's
 * shortest period to the last accepted one is part of the same dip (noise inside a burst) and is
 * ignored; a gap longer than the band's longest period (times 1 + jitter) ends the run. While a pixel
 * has {@code periods} such periods in a row, all its events (both polarities) are removed and
 * counted in {@link #dropped()} as {@code flicker}; everything else passes. The first periods of a
 * lamp pass (they prove it). A moving edge makes one transition per passage, far apart in time, so
 * it never builds a run unless a periodic pattern sweeps the pixel inside the band.
 *
 * <p>State is two flat arrays: {@code lastUs} (long) and {@code info} (int: period in µs above bit 8,
 * run count in bits 1–7, last polarity in bit 0). The per-event work is two loads, a few compares
 * and two stores.
 */
public final class AntiFlickerFilter extends AbstractEventFilter {
    static final long NEVER = Long.MIN_VALUE / 4;
    private static final int MAX_RUN = 127;

    private final DoubleParam minFreqHz = params.doubleParam("minFreqHz", 50, 1, 100_000, "Hz",
            "Lowest blinking frequency removed");
    private final DoubleParam maxFreqHz = params.doubleParam("maxFreqHz", 520, 1, 100_000, "Hz",
            "Highest blinking frequency removed");
    private final IntParam periods = params.intParam("periods", 3, 1, MAX_RUN, "",
            "Consecutive in-band periods that prove a pixel blinks (its events pass until then)");
    private final DoubleParam jitter = params.doubleParam("jitter", 0.25, 0, 1, "",
            "Largest relative change between consecutive periods of one blinking pixel");

    private long[] lastUs = new long[0];
    private int[] info = new int[0];
    private int width;
    private int height;

    public AntiFlickerFilter() {
        super("antiflicker", "Removes the events of pixels blinking periodically within a frequency band (flickering lights)");
    }

    @Override
    protected void onInitialize(SensorGeometry g) {
        width = g.width();
        height = g.height();
        lastUs = new long[g.pixels()];
        info = new int[g.pixels()];
        reset();
    }

    @Override
    public void reset() {
        Arrays.fill(lastUs, NEVER);
        Arrays.fill(info, 0);
    }

    @Override public String exampleScene() { return "translating-bars"; }

    @Override
    public EventPacket filterPacket(EventPacket in) {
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
        long[] last = lastUs;
        int[] inf = info;
        // the band as periods, read once per packet; minPeriod > maxPeriod is an empty band
        long minPeriod = (long) Math.ceil(1e6 / maxFreqHz.get());
        long maxPeriod = Math.min((long) Math.floor(1e6 / minFreqHz.get()), (1 << 23) - 1);
        double tol = jitter.get();
        long maxGap = (long) Math.floor(maxPeriod * (1 + tol));
        int need = periods.get();
        int w = width;
        int h = height;
        int outside = 0;
        int removed = 0;
        int k = 0;
        // one fused pass (update, test, copy, advance when passed), as in the refractory filter
        for (int j = in.offset(), end = j + n; j < end; j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            int idx = y * w + x;
            long tj = t[j];
            int s = inf[idx];
            int pol = ps[j] != 0 ? 1 : 0;
            int run = (s >>> 1) & MAX_RUN;
            int period = s >>> 8;
            long dt = tj - last[idx];
            if (dt > maxGap) run = 0;                       // the pixel stopped blinking, or never did
            if (pol == 0 && (s & 1) == 1 && dt >= minPeriod) {
                // an ON→OFF transition that starts a new dip
                if (dt <= maxPeriod) {
                    run = run > 0 && Math.abs(dt - period) <= tol * period ? Math.min(run + 1, MAX_RUN) : 1;
                    period = (int) dt;
                } else {
                    run = 0;
                    period = 0;
                }
                last[idx] = tj;
            }
            inf[idx] = period << 8 | run << 1 | pol;
            ot[k] = tj;
            ox[k] = (short) x;
            oy[k] = (short) y;
            op[k] = ps[j];
            if (run < need) k++;
            else removed++;
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        drops.add("flicker", removed);
        return out;
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.longs(lastUs).ints(info);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        in.longs(lastUs);
        in.ints(info);
    }
}
