package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.EventFilterContractTest;
import io.aerkit.pipeline.FilterConformance;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** The conformance suite on translating bars, with a band that passes some events and drops others. */
class OrientationFilterContractTest extends EventFilterContractTest {
    private static EventPacket stream;

    @Override
    protected EventFilter newFilter() {
        return new OrientationFilter();
    }

    @Override
    protected synchronized EventPacket stream() {
        if (stream == null) stream = OrientationFilterTest.scene(40_000).events();
        return stream;
    }

    /** The stream makes the comparison meaningful: fields are published and the band selects. */
    @Test
    void streamProducesFieldsAndSelects() {
        FilterConformance.Run r = FilterConformance.run(newFilter(), geometry(), stream(), new int[]{4096}, true);
        assertTrue(r.results().split("\n").length > 1000, "too few orientation rows for a meaningful check");
        int passed = r.passed().size();
        assertTrue(passed > 0.1 * stream().size() && passed < 0.9 * stream().size(), "passed " + passed + " of " + stream().size());
    }
}
