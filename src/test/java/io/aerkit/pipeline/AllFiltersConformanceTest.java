package io.aerkit.pipeline;

import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Supplier;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Runs the conformance checks over every filter found through ServiceLoader, including the test
 * plug-in registered from the test class path, so a new plug-in is checked without a new test.
 * Each filter is run on a seeded random stream and on a generator scene with frames and IMU (the
 * one it names in {@code exampleScene()}, else {@link ConformanceStream#DEFAULT_SCENE}); every
 * parameter is changed between packets.
 */
class AllFiltersConformanceTest {
    private static final SensorGeometry G = SensorGeometry.DAVIS240;

    /** Every filter aerkit ships, and the test plug-in: a new built-in must be added here. */
    private static final Set<String> BUILT_IN = Set.of("refractory", "ba", "roi", "polarity", "elised", "orientation",
            "support-regions", "undistort", "antiflicker", "hotpixel", "icp", "emicp", "aruco", "aruco-frames", "segment", "every-other");

    @Test
    void discoversBuiltInAndTestPlugins() {
        FilterRegistry r = FilterRegistry.discover();
        List<String> names = r.names();
        for (String n : BUILT_IN) assertTrue(names.contains(n), "registry lacks " + n + ": " + names);
        Set<String> ours = new TreeSet<>();
        for (FilterRegistry.Entry e : r.entries()) if (e.type().getName().startsWith("io.aerkit.")) ours.add(e.name());
        assertEquals(new TreeSet<>(BUILT_IN), ours, "the filters in io.aerkit packages: list a new built-in in BUILT_IN");
        assertTrue(r.problems().isEmpty(), "plug-in problems: " + r.problems());
    }

    @TestFactory
    List<DynamicContainer> everyRegisteredFilter() {
        ConformanceStream random = ConformanceStream.of("random stream", G, FilterConformance.randomStream(G, 30_000, 7));
        List<DynamicContainer> out = new ArrayList<>();
        for (FilterRegistry.Entry e : FilterRegistry.discover().entries()) {
            Supplier<EventFilter> f = e::create;
            ConformanceStream scene = ConformanceStream.sceneFor(f.get());
            List<DynamicNode> params = new ArrayList<>();
            for (Parameter p : StateConformance.parameters(f)) {
                params.add(DynamicTest.dynamicTest(p.name() + ": changed between packets, then reset",
                        () -> StateConformance.parameterChangedThenReset(f, scene, p.name())));
                if (!p.structural()) {
                    params.add(DynamicTest.dynamicTest(p.name() + ": takes effect at the next packet",
                            () -> StateConformance.parameterTakesEffectAtNextPacket(f, scene, p.name())));
                }
            }
            boolean changes = e.create().changesEvents();
            out.add(DynamicContainer.dynamicContainer(e.name(), List.of(
                    DynamicContainer.dynamicContainer("random stream", List.of(
                            DynamicTest.dynamicTest("empty packet", () -> FilterConformance.emptyPacket(f, G)),
                            DynamicTest.dynamicTest("reset", () -> FilterConformance.resetRestoresInitialState(f, random)),
                            DynamicTest.dynamicTest("input unmodified", () -> FilterConformance.inputUnmodified(f, random)),
                            DynamicTest.dynamicTest("packet split invariance", () -> FilterConformance.packetSplitInvariance(f, random)),
                            DynamicTest.dynamicTest("output sorted", () -> FilterConformance.outputSorted(f, G, random.events())),
                            eventsCheck(f, changes, random),
                            DynamicTest.dynamicTest("results in time order", () -> FilterConformance.resultsInTimeOrder(f, random)),
                            DynamicTest.dynamicTest("outside events counted", () -> FilterConformance.outsideEventsCounted(f, random)),
                            DynamicTest.dynamicTest("state save and restore", () -> StateConformance.stateSaveRestore(f, random)))),
                    DynamicContainer.dynamicContainer(scene.name(), List.of(
                            DynamicTest.dynamicTest("yields events and results", () -> FilterConformance.exampleSceneYieldsResults(f)),
                            DynamicTest.dynamicTest("reset", () -> FilterConformance.resetRestoresInitialState(f, scene)),
                            DynamicTest.dynamicTest("input unmodified", () -> FilterConformance.inputUnmodified(f, scene)),
                            DynamicTest.dynamicTest("packet split invariance", () -> FilterConformance.packetSplitInvariance(f, scene)),
                            eventsCheck(f, changes, scene),
                            DynamicTest.dynamicTest("results in time order", () -> FilterConformance.resultsInTimeOrder(f, scene)),
                            DynamicTest.dynamicTest("outside events counted", () -> FilterConformance.outsideEventsCounted(f, scene)),
                            DynamicTest.dynamicTest("state save and restore", () -> StateConformance.stateSaveRestore(f, scene)))),
                    DynamicContainer.dynamicContainer("parameters", params),
                    DynamicTest.dynamicTest("parameters described", () -> FilterConformance.describesParameters(f)))));
        }
        return out;
    }

    /** Filters that pass events unchanged are checked for a subsequence; those that change events, for events inside the sensor. */
    private static DynamicTest eventsCheck(Supplier<EventFilter> f, boolean changes, ConformanceStream s) {
        return changes
                ? DynamicTest.dynamicTest("changed events inside the sensor", () -> FilterConformance.changedEventsInsideSensor(f, s))
                : DynamicTest.dynamicTest("passes events unchanged", () -> FilterConformance.passesEventsUnchanged(f, s));
    }
}
