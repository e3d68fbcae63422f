package io.aerkit.pipeline;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.filters.PolarityFilter;
import io.aerkit.filters.RefractoryFilter;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class FilterChainTest {
    /** Records the order in which it sees events, frames and IMU samples. */
    static final class Recorder extends AbstractEventFilter {
        final List<String> log = new ArrayList<>();

        Recorder() { super("recorder", "records what it sees"); }

        @Override protected void onInitialize(SensorGeometry g) { }
        @Override public void reset() { log.clear(); }
        @Override public boolean wantsFrames() { return true; }
        @Override public boolean wantsImu() { return true; }
        @Override public void acceptFrame(Frame f) { log.add("F" + f.timestampUs()); }
        @Override public void acceptImu(ImuPacket imu, int i) { log.add("I" + imu.t(i)); }

        @Override
        public EventPacket filterPacket(EventPacket in) {
            for (int i = 0; i < in.size(); i++) log.add("E" + in.t(i));
            return in;
        }
    }

    @Test
    void interleavesFramesAndImuInTimeOrder() {
        Batch b = new Batch();
        for (long t = 0; t < 10; t++) b.events().add(t * 10, 1, 1, true);
        b.frames().add(Frame.of8Bit(20, 40, 1, 1, 1, 0, 0, new byte[1]));   // t = 30
        b.imu().add(55, 0, 0, 1, 0, 0, 0, 25);
        b.imu().add(200, 0, 0, 1, 0, 0, 0, 25);
        Recorder r = new Recorder();
        FilterChain chain = new FilterChain(List.of(r));
        chain.initialize(SensorGeometry.DVS128);
        chain.process(b, null);
        assertEquals(List.of("E0", "E10", "E20", "F30", "E30", "E40", "E50", "I55", "E60", "E70", "E80", "E90", "I200"), r.log);
    }

    @Test
    void countsAndDisabledStagesPassThrough() {
        RefractoryFilter refr = new RefractoryFilter();
        PolarityFilter pol = new PolarityFilter();
        FilterChain chain = new FilterChain(List.of(refr, pol));
        chain.initialize(SensorGeometry.DAVIS240);
        EventPacket s = FilterConformance.randomStream(SensorGeometry.DAVIS240, 10_000, 2);
        EventPacket out = chain.process(s);
        FilterChain.Stage a = chain.stages().get(0);
        FilterChain.Stage b = chain.stages().get(1);
        assertEquals(10_000, a.eventsIn());
        assertEquals(a.eventsOut(), b.eventsIn());
        assertEquals(out.size(), b.eventsOut());
        b.setEnabled(false);
        chain.reset();
        EventPacket out2 = chain.process(s);
        assertEquals(a.eventsOut(), out2.size());
        assertTrue(out2.size() > out.size());
    }

    @Test
    void chainSpecLabelsRepeatedFiltersAndAppliesSettings() {
        FilterRegistry reg = FilterRegistry.discover();
        FilterChain c = reg.chain("refractory,polarity,refractory", List.of("refractory-2.periodUs=5", "polarity.keep=OFF"));
        assertEquals(List.of("refractory", "polarity", "refractory-2"), c.stages().stream().map(FilterChain.Stage::label).toList());
        assertEquals("5", c.stages().get(2).filter().parameters().get("periodUs").valueAsString());
        assertEquals("1000", c.stages().get(0).filter().parameters().get("periodUs").valueAsString());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> reg.chain("nosuch", List.of()));
        assertTrue(e.getMessage().contains("nosuch") && e.getMessage().contains("refractory"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> reg.chain("ba", List.of("ba.windowUs")));
        assertTrue(e.getMessage().contains("filter.param=value"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> reg.chain("ba", List.of("roi.x=3")));
        assertTrue(e.getMessage().contains("no filter 'roi'"), e.getMessage());
    }
}
