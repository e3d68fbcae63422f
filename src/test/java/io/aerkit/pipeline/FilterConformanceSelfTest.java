package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;

import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The conformance checks must catch broken filters, or they prove nothing. */
class FilterConformanceSelfTest {
    private static final SensorGeometry G = SensorGeometry.DVS128;
    private static final ConformanceStream S = ConformanceStream.of("random stream", G, FilterConformance.randomStream(G, 10_000, 1));

    /** Keeps a count across reset and across packets in a way that depends on packet boundaries. */
    static final class Broken extends AbstractEventFilter {
        private final boolean modifyInput;
        private long packets;

        Broken(boolean modifyInput) {
            super("broken", "a filter that breaks the contract");
            this.modifyInput = modifyInput;
        }

        @Override protected void onInitialize(SensorGeometry g) { }

        @Override public void reset() { }

        @Override
        public EventPacket filterPacket(EventPacket in) {
            packets++;
            if (modifyInput && in.size() > 0) in.xs()[in.offset()] ^= 1;
            EventPacket out = output(in.size());
            // passes the first event of every packet and, after the first packets, nothing: depends on cuts and on history
            if (in.size() > 0 && packets < 3) out.addFrom(in, 0);
            return out;
        }
    }

    /** The ways {@link Faulty} breaks the contract; {@code NONE} is a correct filter, as a control. */
    enum Fault { NONE, CHANGES_FIELD, RESULTS_OUT_OF_ORDER, RESULT_OUTSIDE_SPAN, NO_RESULTS, RESTORE_FORGETS_MAP,
        RESTORE_READS_TOO_LITTLE, STATE_WITHOUT_SENSOR, SKIPS_OUTSIDE_SILENTLY, OUTSIDE_CORRUPTS_STATE }

    record Mark(long timeUs) implements Result {
        @Override public void draw(OverlayCanvas c) { }
    }

    static final ResultKind<Mark> MARKS = new ResultKind<>("marks", "marks.csv", "t_us", Mark.class,
            (r, sb) -> sb.append(r.timeUs()).append('\n'));

    /**
     * A refractory filter (a pixel passes at most one event per {@code periodUs}) that publishes a
     * mark at every multiple of 1 ms of event time it passes, broken in one way.
     */
    static final class Faulty extends AbstractEventFilter {
        private final Parameter.LongParam periodUs = params.longParam("periodUs", 1000, 0, 60_000_000, "µs", "refractory period");
        private final Fault fault;
        private long[] last = new long[0];
        private int w;
        private int h;
        private long nextMarkUs = Long.MIN_VALUE;

        Faulty(Fault fault) {
            super("faulty", "a refractory filter with one fault");
            this.fault = fault;
            results.declare(MARKS);
        }

        @Override protected void onInitialize(SensorGeometry g) { w = g.width(); h = g.height(); last = new long[w * h]; reset(); }

        @Override public void reset() { Arrays.fill(last, Long.MIN_VALUE / 4); nextMarkUs = Long.MIN_VALUE; }

        @Override
        public void saveState(StateWriter out) {
            if (fault == Fault.STATE_WITHOUT_SENSOR) out.tag("faulty/1");
            else writeStateHeader(out, 1);
            out.longs(last).i64(nextMarkUs);
        }

        @Override
        public void restoreState(StateReader in) {
            if (fault == Fault.STATE_WITHOUT_SENSOR) {
                in.expectTag("faulty/1");
                last = in.longArray();
                nextMarkUs = in.i64();
                return;
            }
            readStateHeader(in, 1);
            if (fault == Fault.RESTORE_FORGETS_MAP) in.longs(new long[last.length]);
            else if (fault != Fault.RESTORE_READS_TOO_LITTLE) in.longs(last);
            if (fault != Fault.RESTORE_READS_TOO_LITTLE) nextMarkUs = in.i64();
        }

        @Override
        public EventPacket filterPacket(EventPacket in) {
            EventPacket out = output(in.size() + 1);
            long period = periodUs.get();
            for (int i = 0; i < in.size(); i++) {
                int x = in.x(i);
                int y = in.y(i);
                if (x < 0 || y < 0 || x >= w || y >= h) {
                    if (fault == Fault.OUTSIDE_CORRUPTS_STATE) last[Math.min(y & 0xFFFF, h - 1) * w + Math.min(x & 0xFFFF, w - 1)] = in.t(i);
                    if (fault != Fault.SKIPS_OUTSIDE_SILENTLY) drops.increment("outside_sensor");
                    continue;
                }
                long t = in.t(i);
                if (nextMarkUs == Long.MIN_VALUE) nextMarkUs = (t / 1000 + 1) * 1000;
                if (t >= nextMarkUs) {
                    mark(nextMarkUs);
                    nextMarkUs = (t / 1000 + 1) * 1000;
                }
                int k = y * w + x;
                if (t - last[k] >= period) {
                    last[k] = t;
                    if (fault == Fault.CHANGES_FIELD) out.add(t, x, y, !in.on(i));
                    else out.addFrom(in, i);
                }
            }
            return out;
        }

        private void mark(long t) {
            if (fault == Fault.NO_RESULTS) return;
            results.publish(MARKS, new Mark(fault == Fault.RESULT_OUTSIDE_SPAN ? t + 1_000_000 : t));
            if (fault == Fault.RESULTS_OUT_OF_ORDER) results.publish(MARKS, new Mark(t - 1));
        }
    }

    /** Passes events with x below {@code limit}; broken in how it takes a new value. */
    static final class Limit extends AbstractEventFilter {
        private final Parameter.IntParam limit = params.intParam("limit", 64, 0, 1000, "px", "events with x below this pass");
        private final boolean throwsOnChange;
        private int initial;
        private int cached;

        Limit(boolean throwsOnChange) {
            super("limit", throwsOnChange ? "throws when its parameter changes" : "reads its parameter only at reset");
            this.throwsOnChange = throwsOnChange;
        }

        @Override protected void onInitialize(SensorGeometry g) { initial = limit.get(); reset(); }

        @Override public void reset() { cached = limit.get(); }

        @Override public void saveState(StateWriter out) { writeStateHeader(out, 1); }

        @Override public void restoreState(StateReader in) { readStateHeader(in, 1); }

        @Override
        public EventPacket filterPacket(EventPacket in) {
            if (throwsOnChange && limit.get() != initial) throw new IllegalStateException("limit changed");
            int lim = throwsOnChange ? limit.get() : cached;
            byte[] keep = keepMask(in.size());
            for (int i = 0; i < in.size(); i++) keep[i] = in.x(i) >= 0 && in.x(i) < lim ? (byte) 1 : (byte) 0;
            return select(in, keep);
        }
    }

    private static void fails(Runnable check) {
        assertThrows(AssertionFailedError.class, check::run);
    }

    @Test
    void catchesStateThatSurvivesReset() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        fails(() -> FilterConformance.resetRestoresInitialState(() -> new Broken(false), G, s));
    }

    @Test
    void catchesPacketDependence() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        fails(() -> FilterConformance.packetSplitInvariance(() -> new Broken(false), G, s));
    }

    @Test
    void catchesModifiedInput() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        fails(() -> FilterConformance.inputUnmodified(() -> new Broken(true), G, s));
    }

    /** The control: the same filter without a fault passes every check the faults below fail. */
    @Test
    void aCorrectFilterPassesEveryCheck() {
        assertDoesNotThrow(() -> {
            FilterConformance.passesEventsUnchanged(() -> new Faulty(Fault.NONE), S);
            FilterConformance.resultsInTimeOrder(() -> new Faulty(Fault.NONE), S);
            FilterConformance.exampleSceneYieldsResults(() -> new Faulty(Fault.NONE));
            FilterConformance.outsideEventsCounted(() -> new Faulty(Fault.NONE), S);
            StateConformance.stateSaveRestore(() -> new Faulty(Fault.NONE), S);
            StateConformance.parameterChangedThenReset(() -> new Faulty(Fault.NONE), S, "periodUs");
            StateConformance.parameterTakesEffectAtNextPacket(() -> new Faulty(Fault.NONE), S, "periodUs");
        });
    }

    @Test
    void catchesAChangedEventField() {
        fails(() -> FilterConformance.passesEventsUnchanged(() -> new Faulty(Fault.CHANGES_FIELD), S));
    }

    @Test
    void catchesResultsOutOfOrderOrOutsideTheInputs() {
        fails(() -> FilterConformance.resultsInTimeOrder(() -> new Faulty(Fault.RESULTS_OUT_OF_ORDER), S));
        fails(() -> FilterConformance.resultsInTimeOrder(() -> new Faulty(Fault.RESULT_OUTSIDE_SPAN), S));
    }

    @Test
    void catchesAFilterWithResultKindsButNoResults() {
        fails(() -> FilterConformance.exampleSceneYieldsResults(() -> new Faulty(Fault.NO_RESULTS)));
    }

    @Test
    void catchesARestoreThatForgetsState() {
        AssertionFailedError e = assertThrows(AssertionFailedError.class,
                () -> StateConformance.stateSaveRestore(() -> new Faulty(Fault.RESTORE_FORGETS_MAP), S));
        assertTrue(e.getMessage().startsWith("faulty on random stream, cut point "), e.getMessage());
        e = assertThrows(AssertionFailedError.class,
                () -> StateConformance.stateSaveRestore(() -> new Faulty(Fault.RESTORE_READS_TOO_LITTLE), S));
        assertTrue(e.getMessage().contains("did not read all"), e.getMessage());
        e = assertThrows(AssertionFailedError.class,
                () -> StateConformance.stateSaveRestore(() -> new Faulty(Fault.STATE_WITHOUT_SENSOR), S));
        assertTrue(e.getMessage().contains("must not restore into an instance initialised for 240x180"), e.getMessage());
    }

    @Test
    void catchesAFilterThatCannotSaveItsState() {
        AssertionFailedError e = assertThrows(AssertionFailedError.class, () -> StateConformance.stateSaveRestore(() -> new Broken(false), S));
        assertTrue(e.getMessage().contains("broken on random stream, cut point 1 of 3") && e.getMessage().contains("cannot save its state"),
                e.getMessage());
    }

    @Test
    void catchesOutsideEventsSkippedSilentlyOrCorruptingState() {
        fails(() -> FilterConformance.outsideEventsCounted(() -> new Faulty(Fault.SKIPS_OUTSIDE_SILENTLY), S));
        fails(() -> FilterConformance.outsideEventsCounted(() -> new Faulty(Fault.OUTSIDE_CORRUPTS_STATE), S));
    }

    @Test
    void catchesAFilterThatThrowsOnAParameterChange() {
        fails(() -> StateConformance.parameterChangedThenReset(() -> new Limit(true), S, "limit"));
    }

    @Test
    void catchesAParameterThatDoesNotTakeEffectAtTheNextPacket() {
        assertDoesNotThrow(() -> StateConformance.parameterChangedThenReset(() -> new Limit(false), S, "limit"));
        fails(() -> StateConformance.parameterTakesEffectAtNextPacket(() -> new Limit(false), S, "limit"));
    }
}
