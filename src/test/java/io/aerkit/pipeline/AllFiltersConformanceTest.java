package io.aerkit.pipeline;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Runs the conformance checks over every filter found through ServiceLoader, including the test
 * plug-in registered from the test class path, so a new plug-in is checked without a new test.
 */
class AllFiltersConformanceTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    @Test
    void discoversBuiltInAndTestPlugins() {
        FilterRegistry r = FilterRegistry.discover();
        List<String> names = r.names();
        for (String n : List.of("refractory", "ba", "roi", "polarity", "every-other")) {
            assertTrue(names.contains(n), "registry lacks " + n + ": " + names);
        }
        assertTrue(r.problems().isEmpty(), "plug-in problems: " + r.problems());
    }

    @TestFactory
    List<DynamicContainer> everyRegisteredFilter() {
        EventPacket stream = FilterConformance.randomStream(G, 30_000, 7);
        List<DynamicContainer> out = new ArrayList<>();
        for (FilterRegistry.Entry e : FilterRegistry.discover().entries()) {
            Supplier<EventFilter> f = e::create;
            out.add(DynamicContainer.dynamicContainer(e.name(), List.of(
                    DynamicTest.dynamicTest("empty packet", () -> FilterConformance.emptyPacket(f, G)),
                    DynamicTest.dynamicTest("reset", () -> FilterConformance.resetRestoresInitialState(f, G, stream)),
                    DynamicTest.dynamicTest("input unmodified", () -> FilterConformance.inputUnmodified(f, G, stream)),
                    DynamicTest.dynamicTest("packet split invariance", () -> FilterConformance.packetSplitInvariance(f, G, stream)),
                    DynamicTest.dynamicTest("output sorted", () -> FilterConformance.outputSorted(f, G, stream)),
                    DynamicTest.dynamicTest("parameters described", () -> FilterConformance.describesParameters(f)))));
        }
        return out;
    }
}
