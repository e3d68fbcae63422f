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
        byte[] keep = keepMask(n);
        byte[] ps = in.polarities();
        for (int i = 0, j = in.offset(); i < n; i++, j++) keep[i] = ps[j] == want ? (byte) 1 : (byte) 0;
        return select(in, keep);
    }
}
