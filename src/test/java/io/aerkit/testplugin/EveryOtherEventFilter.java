package io.aerkit.testplugin;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * A plug-in that lives only on the test class path (registered in
 * src/test/resources/META-INF/services), to show that ServiceLoader finds filters outside aerkit's
 * own jar. Passes every n-th event and reports a count result every n events.
 */
public final class EveryOtherEventFilter extends AbstractEventFilter {
    /** A running count of events seen. */
    public record Count(long timeUs, long seen) implements Result {
        @Override
        public void draw(OverlayCanvas c) { c.text(2, 10, "seen " + seen, 0xFFFFFF); }
    }

    public static final ResultKind<Count> COUNTS = new ResultKind<>("counts", "counts.csv", "t_us,seen", Count.class,
            (r, sb) -> sb.append(r.timeUs()).append(',').append(r.seen()).append('\n'));

    private final IntParam every = params.intParam("every", 2, 1, 1000, "", "Pass one event in this many");
    private long seen;

    public EveryOtherEventFilter() {
        super("every-other", "Test plug-in: passes one event in n and counts them");
        results.declare(COUNTS);
    }

    @Override
    protected void onInitialize(SensorGeometry g) { seen = 0; }

    @Override
    public void reset() { seen = 0; }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        EventPacket out = output(in.size());
        int n = every.get();
        for (int i = 0; i < in.size(); i++) {
            seen++;
            if (seen % n == 0) {
                out.addFrom(in, i);
                results.publish(COUNTS, new Count(in.t(i), seen));
            }
        }
        return out;
    }
}
