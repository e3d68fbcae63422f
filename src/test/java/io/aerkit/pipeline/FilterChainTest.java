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
    private static FilterChain checkpointChain() {
        FilterChain c = FilterRegistry.discover().chain("refractory,ba,polarity,roi,every-other",
                List.of("every-other.every=3", "roi.x=20", "refractory.periodUs=300"));
        c.stages().get(2).setEnabled(false);
        c.initialize(SensorGeometry.DAVIS240);
        return c;
    }

    /** Runs packets [from, to) of 1000 events through the chain and appends what it passes. */
    private static void feed(FilterChain c, EventPacket s, int from, int to, EventPacket passed) {
        for (int i = from; i < to; i += 1000) passed.addAll(c.process(s.slice(i, Math.min(to, i + 1000))));
    }

    @Test
    void chainStateRestoresEveryStageExactly() {
        SensorGeometry g = SensorGeometry.DAVIS240;
        EventPacket s = FilterConformance.randomStream(g, 20_000, 5).copy();
        // outside events, so the stages' drop counts are part of what is restored
        EventPacket withOutside = new EventPacket(s.size() + 20);
        for (int i = 0; i < s.size(); i++) {
            if (i % 1000 == 500) withOutside.add(s.t(i), 300, 5, true);
            withOutside.addFrom(s, i);
        }
        s = withOutside;
        FilterChain whole = checkpointChain();
        EventPacket expected = new EventPacket(1024);
        feed(whole, s, 0, s.size(), expected);

        FilterChain first = checkpointChain();
        EventPacket got = new EventPacket(1024);
        feed(first, s, 0, 9000, got);
        StateWriter w = new StateWriter();
        first.saveState(w);
        FilterChain second = checkpointChain();
        second.stages().get(2).setEnabled(true);
        second.restoreState(new StateReader(w.toByteArray(), "chain"));
        assertEquals(false, second.stages().get(2).enabled(), "the enabled flag is part of the state");
        feed(second, s, 9000, s.size(), got);

        assertTrue(expected.contentEquals(got), "checkpointed chain passes other events than the uninterrupted one");
        for (int k = 0; k < whole.size(); k++) {
            FilterChain.Stage a = whole.stages().get(k);
            FilterChain.Stage b = second.stages().get(k);
            assertEquals(a.eventsIn(), b.eventsIn(), a.label() + " events in");
            assertEquals(a.eventsOut(), b.eventsOut(), a.label() + " events out");
            assertEquals(a.filter().dropped().asMap(), b.filter().dropped().asMap(), a.label() + " drops");
        }
        assertEquals(20, whole.stages().get(0).filter().dropped().get("outside_sensor"));
    }

    @Test
    void chainStateRefusesAnotherChainOrSensor() {
        FilterChain c = checkpointChain();
        c.process(FilterConformance.randomStream(SensorGeometry.DAVIS240, 2000, 1));
        StateWriter w = new StateWriter();
        c.saveState(w);
        byte[] state = w.toByteArray();
        FilterChain other = FilterRegistry.discover().chain("refractory,ba,polarity,every-other,roi", List.of());
        other.initialize(SensorGeometry.DAVIS240);
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> other.restoreState(new StateReader(state, "chain")));
        assertTrue(e.getMessage().contains("stage 4 is roi (roi), this chain has every-other"), e.getMessage());
        FilterChain shorter = FilterRegistry.discover().chain("refractory", List.of());
        shorter.initialize(SensorGeometry.DAVIS240);
        e = assertThrows(IllegalStateException.class, () -> shorter.restoreState(new StateReader(state, "chain")));
        assertTrue(e.getMessage().contains("5 stages, this chain 1"), e.getMessage());
        FilterChain small = checkpointChain();
        small.initialize(SensorGeometry.DVS128);
        e = assertThrows(IllegalStateException.class, () -> small.restoreState(new StateReader(state, "chain")));
        assertTrue(e.getMessage().contains("240x180") && e.getMessage().contains("128x128"), e.getMessage());
    }

    /**
     * The chain hands its calibration to every stage, also to one added later; a filter that implements
     * only initialize(geometry), as plug-ins written before calibrations did, is initialised as before.
     */
    @Test
    void theCalibrationReachesEveryStage() {
        io.aerkit.camera.CameraCalibration c = io.aerkit.camera.CameraCalibration.of(200, 200, 119.5, 89.5,
                io.aerkit.camera.CameraCalibration.Distortion.RADTAN, new double[]{-0.2}, 240, 180, "test");
        Recorder early = new Recorder();
        List<SensorGeometry> seen = new ArrayList<>();
        EventFilter old = new EventFilter() {
            public String name() { return "old"; }
            public String description() { return "a plug-in with the original contract"; }
            public Parameters parameters() { return new Parameters("old"); }
            public Results results() { return new Results(); }
            public void initialize(SensorGeometry g) { seen.add(g); }
            public EventPacket filterPacket(EventPacket in) { return in; }
            public void reset() { }
        };
        FilterChain chain = new FilterChain(List.of(early, old));
        chain.initialize(SensorGeometry.DAVIS240, c);
        Recorder late = new Recorder();
        chain.add(late);
        assertEquals(c, early.calibration().orElseThrow());
        assertEquals(c, late.calibration().orElseThrow());
        assertEquals(List.of(SensorGeometry.DAVIS240), seen);
        chain.initialize(SensorGeometry.DAVIS240);
        assertTrue(early.calibration().isEmpty(), "initialise without one: none");
    }
}
