package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilterContractTest;
import io.aerkit.pipeline.FilterConformance;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertTrue;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

/** The conformance suite on a stream that makes ELiSeD build, merge, split and report segments. */
class ElisedFilterContractTest extends EventFilterContractTest {
    private static EventPacket stream;

    @Override
    protected EventFilter newFilter() { return new ElisedFilter(); }

    @Override
    protected synchronized EventPacket stream() {
        if (stream == null) {
            Scene scene = Scenes.create("rotating-bar");
            scene.parameters().set("speedDegPerS", "720");
            Simulator sim = new Simulator(scene);
            sim.parameters().set("frameRateHz", "0");
            sim.parameters().set("imuRateHz", "0");
            sim.parameters().set("noiseRateHz", "2");
            sim.start(null, 40_000);
            EventPacket all = new EventPacket(1 << 16);
            Batch b = new Batch();
            while (sim.next(b)) all.addAll(b.events());
            stream = all;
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
