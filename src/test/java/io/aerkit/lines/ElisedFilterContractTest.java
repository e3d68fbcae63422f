package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilterContractTest;
import io.aerkit.pipeline.FilterConformance;
import java.util.Map;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** The conformance suite on a stream that makes ELiSeD build, merge, split and report segments. */
class ElisedFilterContractTest extends EventFilterContractTest {
    private static EventPacket stream;

    @Override
    protected EventFilter newFilter() { return new ElisedFilter(); }

    @Override
    protected synchronized EventPacket stream() {
        if (stream == null) {
            stream = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of("noiseRateHz", "2"), 40_000)
                    .events();
        }
        return stream;
    }

    private static ElisedFilter paper() {
        ElisedFilter f = new ElisedFilter();
        f.parameters().set("fit", "plain");
        f.parameters().set("clustering", "paper");
        f.parameters().set("sobelSize", "5");
        f.parameters().set("widthToSplitPx", "15");
        return f;
    }

    /** The paper variant (plain fit, paper clustering, 5×5 Sobel) passes the same contract. */
    @Test
    void paperVariantConforms() {
        SensorGeometry g = geometry();
        FilterConformance.resetRestoresInitialState(ElisedFilterContractTest::paper, g, stream());
        FilterConformance.inputUnmodified(ElisedFilterContractTest::paper, g, stream());
        FilterConformance.packetSplitInvariance(ElisedFilterContractTest::paper, g, stream());
    }

    /** The stream is rich enough that the suite compares real output: segments are reported. */
    @Test
    void streamProducesSegments() {
        FilterConformance.Run r = FilterConformance.run(newFilter(), geometry(), stream(), new int[]{4096}, true);
        assertTrue(r.results().split("\n").length > 100, "too few segment rows for a meaningful check");
    }
}
