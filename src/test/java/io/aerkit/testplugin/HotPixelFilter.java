package io.aerkit.testplugin;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/** Blocks pixels that fired more than maxEvents times, and reports how many it blocks every reportUs. */
public final class HotPixelFilter extends AbstractEventFilter {
    /** How many pixels are blocked at a time. */
    public record HotPixels(long timeUs, int blocked) implements Result {
        @Override public void draw(OverlayCanvas c) { c.text(2, 10, blocked + " hot pixels", 0xFFFF00); }
    }

    public static final ResultKind<HotPixels> HOT = new ResultKind<>("hot-pixels", "hot_pixels.csv",
            "t_us,blocked", HotPixels.class,
            (r, sb) -> sb.append(r.timeUs()).append(',').append(r.blocked()).append('\n'));

    private final IntParam maxEvents = params.intParam("maxEvents", 10_000, 1, Integer.MAX_VALUE, "",
            "A pixel with more events than this is blocked from then on");
    private final LongParam reportUs = params.longParam("reportUs", 10_000, 1, 60_000_000, "µs",
            "Event time between two reports");
    private int[] counts = new int[0];
    private int blocked;
    private long nextReportUs = Long.MIN_VALUE;

    public HotPixelFilter() {
        super("busy-pixel", "Blocks pixels that fire far more than the rest");
        results.declare(HOT);
    }

    @Override public String exampleScene() { return "rotating-bar"; }

    @Override protected void onInitialize(SensorGeometry g) { counts = new int[g.pixels()]; reset(); }

    @Override
    public void reset() {
        Arrays.fill(counts, 0);
        blocked = 0;
        nextReportUs = Long.MIN_VALUE;
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);              // "busy-pixel/1" and the sensor size
        out.ints(counts).i32(blocked).i64(nextReportUs);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);                // refuses another filter's state or another sensor
        in.ints(counts);                       // refuses an array of another length
        blocked = in.i32();
        nextReportUs = in.i64();
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        EventPacket out = output(in.size());
        int max = maxEvents.get();             // read once per packet: a change takes effect at the next one
        long period = reportUs.get();
        int w = geometry().width();
        int h = geometry().height();
        for (int i = 0; i < in.size(); i++) {
            int x = in.x(i);
            int y = in.y(i);
            if (x < 0 || y < 0 || x >= w || y >= h) {
                drops.increment("outside_sensor");
                continue;
            }
            long t = in.t(i);
            if (nextReportUs == Long.MIN_VALUE) nextReportUs = Math.floorDiv(t, period) * period + period;
            if (t >= nextReportUs) {
                results.publish(HOT, new HotPixels(nextReportUs, blocked));
                nextReportUs = Math.floorDiv(t, period) * period + period;
            }
            int c = ++counts[y * w + x];
            if (c <= max) out.addFrom(in, i);
            else if (c == max + 1) blocked++;
        }
        return out;
    }
}
