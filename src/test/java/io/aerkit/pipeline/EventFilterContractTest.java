package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

/**
 * A reusable JUnit suite every filter passes: subclass it, give {@link #newFilter()} and, for an
 * algorithm that needs structure to do anything, a {@link #stream()} that exercises it.
 * {@link #perEvent()} false skips the packet-split invariance for filters whose algorithm is
 * defined per packet (document why in the subclass).
 */
public abstract class EventFilterContractTest {
    protected abstract EventFilter newFilter();

    protected SensorGeometry geometry() { return SensorGeometry.DAVIS240; }

    protected EventPacket stream() { return FilterConformance.randomStream(geometry(), 40_000, 42); }

    protected boolean perEvent() { return true; }

    @Test
    void emptyPacket() { FilterConformance.emptyPacket(this::newFilter, geometry()); }

    @Test
    void resetRestoresInitialState() { FilterConformance.resetRestoresInitialState(this::newFilter, geometry(), stream()); }

    @Test
    void inputUnmodified() { FilterConformance.inputUnmodified(this::newFilter, geometry(), stream()); }

    @Test
    void packetSplitInvariance() {
        if (perEvent()) FilterConformance.packetSplitInvariance(this::newFilter, geometry(), stream());
    }

    @Test
    void outputSorted() { FilterConformance.outputSorted(this::newFilter, geometry(), stream()); }

    @Test
    void describesParameters() { FilterConformance.describesParameters(this::newFilter); }
}
