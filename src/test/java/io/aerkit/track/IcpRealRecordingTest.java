package io.aerkit.track;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.aerkit.pipeline.FilterChain;
import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The real DAVIS346 recording of ../shared/data/real (aestream_davis.aedat4: 117,667 events over
 * 0.13 s, three frames): icp runs, finds features on the first frame, moves them with the events,
 * and no track jumps more than 3 px between two updates. Skipped (and said so) without the data.
 */
class IcpRealRecordingTest {
    @Test
    void aestreamDavis() throws Exception {
        Path file = TestData.file("real/aestream_davis.aedat4");
        IcpFilter icp = new IcpFilter();
        FilterChain chain = new FilterChain(List.of(icp));
        TrackCollector tracks = new TrackCollector();
        icp.results().subscribe(TrackUpdates.KIND, tracks);
        long firstFrame = Long.MIN_VALUE;
        int frames = 0;
        try (RecordingReader r = Formats.open(file)) {
            chain.initialize(r.geometry(), null);
            Batch b = new Batch();
            while (r.read(b)) {
                if (firstFrame == Long.MIN_VALUE && !b.frames().isEmpty()) firstFrame = b.frames().get(0).timestampUs();
                frames += b.frames().size();
                chain.process(b, p -> { });
            }
            chain.finish();
        }
        assertEquals(3, frames);
        int onFirst = 0;
        int moved = 0;
        double maxJump = 0;
        for (Map.Entry<Integer, List<double[]>> e : tracks.rows().entrySet()) {
            List<double[]> l = e.getValue();
            if (l.get(0)[0] == firstFrame) onFirst++;
            if (l.size() > 1) moved++;
            for (int k = 1; k < l.size(); k++) {
                maxJump = Math.max(maxJump, Math.hypot(l.get(k)[1] - l.get(k - 1)[1], l.get(k)[2] - l.get(k - 1)[2]));
            }
        }
        System.out.printf("icp on %s: %d features on the first frame, %d tracks, %d moved, largest jump %.3f px, lost %s%n",
                file, onFirst, tracks.rows().size(), moved, maxJump, icp.lostCounts());
        assertTrue(onFirst > 0, "no feature on the first frame");
        assertTrue(moved > 0, "no feature moved");
        assertTrue(maxJump <= 3, "a track jumps " + maxJump + " px between two updates");
    }
}
