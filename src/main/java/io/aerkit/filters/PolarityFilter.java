package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.Parameter.ChoiceParam;

import java.util.List;

/** Polarity selection: passes ON events, OFF events, or both. */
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
    public EventPacket filterPacket(EventPacket in) {
        String k = keep.get();
        if (k.equals("BOTH")) return in;
        byte want = k.equals("ON") ? (byte) 1 : (byte) 0;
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
        int j = 0;
        for (int i = in.offset(), end = i + n; i < end; i++) {
            if (ps[i] == want) {
                ot[j] = t[i];
                ox[j] = xs[i];
                oy[j] = ys[i];
                op[j] = ps[i];
                j++;
            }
        }
        out.setSize(j);
        return out;
    }
}
