package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/**
 * Hot pixels: learns, over the first {@code learnUs} of the stream, the pixels that fire far above
 * their neighbours, then removes their events (counted in {@link #dropped()} as {@code hot_pixel}).
 * Chain it before any other filter, so the others never see them.
 *
 * <p>While learning it counts each pixel's events and passes everything. At the first event at or
 * after {@code learnUs} past the stream's first event it marks a pixel hot when it fired at least
 * {@code minEvents} times and more than {@code ratio} times (the median count of its in-sensor
 * 3×3 neighbours, plus one). The median, not the mean, so that two hot pixels side by side do not
 * hide each other, and a moving edge, which excites a pixel's neighbours as much as the pixel, is
 * never hot. After that each event costs one byte load. The learned set holds until {@link #reset}.
 */
public final class HotPixelFilter extends AbstractEventFilter {
    private final LongParam learnUs = params.longParam("learnUs", 500_000, 1, 3_600_000_000L, "µs",
            "Stream time over which the hot pixels are learned (everything passes meanwhile)");
    private final DoubleParam ratio = params.doubleParam("ratio", 10, 1, 1e9, "",
            "A pixel is hot when it fires more than this many times the median of its neighbours (plus one)");
    private final IntParam minEvents = params.intParam("minEvents", 20, 1, Integer.MAX_VALUE, "",
            "A hot pixel fired at least this many events while learning");

    private int[] counts = new int[0];
    private byte[] hot = new byte[0];
    private int width;
    private int height;
    private boolean started;
    private long startUs;
    private boolean learned;
    private int hotPixels;

    public HotPixelFilter() {
        super("hotpixel", "Learns the pixels firing far above their neighbours and removes their events (chain it first)");
    }

    @Override
    protected void onInitialize(SensorGeometry g) {
        width = g.width();
        height = g.height();
        counts = new int[g.pixels()];
        hot = new byte[g.pixels()];
        reset();
    }

    @Override
    public void reset() {
        Arrays.fill(counts, 0);
        Arrays.fill(hot, (byte) 0);
        started = false;
        startUs = 0;
        learned = false;
        hotPixels = 0;
    }

    /** How many pixels were found hot (0 while learning). */
    public int hotPixels() { return hotPixels; }

    /** True once the learning time has passed. */
    public boolean learned() { return learned; }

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
        long learn = learnUs.get();
        int w = width;
        int h = height;
        int outside = 0;
        int removed = 0;
        int k = 0;
        int j = in.offset();
        int end = j + n;
        if (!learned) {
            int[] c = counts;
            for (; j < end; j++) {
                int x = xs[j] & 0xFFFF;
                int y = ys[j] & 0xFFFF;
                if (x >= w || y >= h) { outside++; continue; }
                long tj = t[j];
                if (!started) { started = true; startUs = tj; }
                if (tj - startUs >= learn) { learn(); break; }
                c[y * w + x]++;
                ot[k] = tj; ox[k] = (short) x; oy[k] = (short) y; op[k] = ps[j];
                k++;
            }
        }
        byte[] hm = hot;
        // after learning: one fused pass (copy, advance when the pixel is not hot)
        for (; j < end; j++) {
            int x = xs[j] & 0xFFFF;
            int y = ys[j] & 0xFFFF;
            if (x >= w || y >= h) { outside++; continue; }
            ot[k] = t[j]; ox[k] = (short) x; oy[k] = (short) y; op[k] = ps[j];
            int keep = 1 - hm[y * w + x];
            k += keep;
            removed += 1 - keep;
        }
        out.setSize(k);
        drops.add("outside_sensor", outside);
        drops.add("hot_pixel", removed);
        return out;
    }

    /** Marks the hot pixels from the counts. */
    private void learn() {
        double r = ratio.get();
        int min = minEvents.get();
        int[] nb = new int[8];
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int c = counts[y * width + x];
                if (c < min) continue;
                int m = 0;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx;
                        int yy = y + dy;
                        if ((dx | dy) == 0 || xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
                        nb[m++] = counts[yy * width + xx];
                    }
                }
                Arrays.sort(nb, 0, m);
                double median = m == 0 ? 0 : (m % 2 == 1 ? nb[m / 2] : 0.5 * (nb[m / 2 - 1] + nb[m / 2]));
                if (c > r * (median + 1)) {
                    hot[y * width + x] = 1;
                    hotPixels++;
                }
            }
        }
        learned = true;
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.ints(counts).bytes(hot).bool(started).i64(startUs).bool(learned).i32(hotPixels);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        in.ints(counts);
        in.bytes(hot);
        started = in.bool();
        startUs = in.i64();
        learned = in.bool();
        hotPixels = in.i32();
    }
}
