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
    private static final int MAX_RUN = 127;
    private static final long TOL_ONE = 1 << 16;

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
        Arrays.fill(lastUs, TimestampMapFilter.NEVER);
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
        long tolQ = (long) Math.floor(tol * TOL_ONE);      // the jitter in fixed point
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
            long dt = tj - last[idx];
            int run = dt > maxGap ? 0 : (s >>> 1) & MAX_RUN;  // past the gap the pixel stopped blinking, or never did
            int period = s >>> 8;
            // an ON→OFF transition that starts a new dip updates the run; computed without branches,
            // since on textured or noisy pixels the polarity alternates unpredictably
            boolean transition = (s & ~pol & 1) != 0 & dt >= minPeriod;
            long d = Math.min(dt, maxPeriod + 1);             // bounded, so the products below cannot overflow
            boolean inBand = d <= maxPeriod;
            boolean agrees = run > 0 & Math.abs(d - period) * TOL_ONE <= tolQ * period;
            int bandRun = agrees ? Math.min(run + 1, MAX_RUN) : 1;
            int newRun = inBand ? bandRun : 0;
            int newPeriod = inBand ? (int) d : 0;
            run = transition ? newRun : run;
            period = transition ? newPeriod : period;
            last[idx] = transition ? tj : last[idx];
            inf[idx] = period << 8 | run << 1 | pol;
            ot[k] = tj;
            ox[k] = (short) x;
            oy[k] = (short) y;
            op[k] = ps[j];
            int keep = run < need ? 1 : 0;               // no branch: on a lamp's border pass and removal alternate
            k += keep;
            removed += 1 - keep;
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
