package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;

import static org.junit.jupiter.api.Assertions.assertThrows;

/** The conformance checks must catch broken filters, or they prove nothing. */
class FilterConformanceSelfTest {
    private static final SensorGeometry G = SensorGeometry.DVS128;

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

    @Test
    void catchesStateThatSurvivesReset() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        assertThrows(AssertionFailedError.class, () -> FilterConformance.resetRestoresInitialState(() -> new Broken(false), G, s));
    }

    @Test
    void catchesPacketDependence() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        assertThrows(AssertionFailedError.class, () -> FilterConformance.packetSplitInvariance(() -> new Broken(false), G, s));
    }

    @Test
    void catchesModifiedInput() {
        EventPacket s = FilterConformance.randomStream(G, 10_000, 1);
        assertThrows(AssertionFailedError.class, () -> FilterConformance.inputUnmodified(() -> new Broken(true), G, s));
    }
}
