package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.List;

/**
 * Polarity selection: passes ON events, OFF events, or both. Events outside the sensor are dropped
 * and counted as "outside_sensor". No state beyond the sensor size.
 */
public final class PolarityFilter extends AbstractEventFilter {
    private final ChoiceParam keep = params.choiceParam("keep", "ON", List.of("ON", "OFF", "BOTH"),
            "Which polarity passes");

    public PolarityFilter() {
        super("polarity", "Passes only ON or only OFF events");
    }

    @Override
    protected void onInitialize(SensorGeometry g) { }

    @Override
    public void reset() { }

    @Override
    public void saveState(StateWriter out) { writeStateHeader(out, 1); }

    @Override
    public void restoreState(StateReader in) { readStateHeader(in, 1); }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        String k = keep.get();
        boolean both = k.equals("BOTH");
        byte want = k.equals("ON") ? (byte) 1 : (byte) 0;
        int w = geometry().width();
        int h = geometry().height();
        int n = in.size();
        byte[] keep = keepMask(n);
        short[] xs = in.xs();
        short[] ys = in.ys();
        byte[] ps = in.polarities();
        int outside = 0;
        for (int i = 0, j = in.offset(); i < n; i++, j++) {
            if ((xs[j] & 0xFFFF) >= w || (ys[j] & 0xFFFF) >= h) {
                outside++;
                keep[i] = 0;
            } else {
                keep[i] = both || ps[j] == want ? (byte) 1 : (byte) 0;
            }
        }
        drops.add("outside_sensor", outside);
        return outside == 0 && both ? in : select(in, keep);
    }
}
