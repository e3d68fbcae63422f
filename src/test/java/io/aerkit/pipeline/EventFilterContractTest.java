package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.util.ArrayList;
import java.util.List;

/**
 * A reusable JUnit suite every filter passes: subclass it, give {@link #newFilter()} and, for an
 * algorithm that needs structure to do anything, a {@link #stream()} that exercises it.
 * {@link #perEvent()} false skips the packet-split invariance for filters whose algorithm is
 * defined per packet (document why in the subclass). Besides the checks on {@link #stream()}, it
 * runs the filter's example scene ({@link EventFilter#exampleScene()}) and changes every parameter
 * between packets on it, as {@link AllFiltersConformanceTest} does.
 */
public abstract class EventFilterContractTest {
    protected abstract EventFilter newFilter();

    protected SensorGeometry geometry() { return SensorGeometry.DAVIS240; }

    protected EventPacket stream() { return FilterConformance.randomStream(geometry(), 40_000, 42); }

    protected boolean perEvent() { return true; }

    private ConformanceStream conformanceStream() { return ConformanceStream.of("the test's stream", geometry(), stream()); }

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

    @Test
    void passesEventsUnchangedOrInsideSensor() {
        if (newFilter().changesEvents()) FilterConformance.changedEventsInsideSensor(this::newFilter, conformanceStream());
        else FilterConformance.passesEventsUnchanged(this::newFilter, conformanceStream());
    }

    @Test
    void resultsInTimeOrder() { FilterConformance.resultsInTimeOrder(this::newFilter, conformanceStream()); }

    @Test
    void outsideEventsCounted() { FilterConformance.outsideEventsCounted(this::newFilter, conformanceStream()); }

    @Test
    void stateSaveRestore() { StateConformance.stateSaveRestore(this::newFilter, conformanceStream()); }

    @Test
    void exampleSceneYieldsResults() { FilterConformance.exampleSceneYieldsResults(this::newFilter); }

    @TestFactory
    List<DynamicTest> parametersChangedBetweenPackets() {
        ConformanceStream scene = ConformanceStream.sceneFor(newFilter());
        List<DynamicTest> out = new ArrayList<>();
        for (Parameter p : StateConformance.parameters(this::newFilter)) {
            out.add(DynamicTest.dynamicTest(p.name() + ": changed between packets, then reset",
                    () -> StateConformance.parameterChangedThenReset(this::newFilter, scene, p.name())));
            if (!p.structural()) {
                out.add(DynamicTest.dynamicTest(p.name() + ": takes effect at the next packet",
                        () -> StateConformance.parameterTakesEffectAtNextPacket(this::newFilter, scene, p.name())));
            }
        }
        return out;
    }
}
