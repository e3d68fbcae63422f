package io.aerkit.marker;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * No recording in ../shared/data/real shows a marker, so the aruco filter must report none on any of
 * them: with the default dictionary and with every OpenCV dictionary at once (the small ones, 4×4,
 * are the easiest to find in noise). Each file is read whole; packets are counted so the test cannot
 * pass by looking at nothing.
 */
class ArucoRealRecordingsTest {
    @Test
    void reportsNoMarkerOnAnyRealRecording() throws IOException {
        Path dir = TestData.file("real");
        List<Path> files;
        try (Stream<Path> s = Files.list(dir)) {
            files = s.filter(Files::isRegularFile).sorted().toList();
        }
        assertTrue(files.size() >= 5, "recordings in " + dir + ": " + files);
        long packetsWithEvents = 0;
        for (String dicts : List.of("DICT_ARUCO_MIP_36h12", String.join(",", MarkerDictionary.names()))) {
            for (Path f : files) {
                ArucoFilter a = MarkerRun.aruco(dicts);
                List<MarkerDetections> found = new ArrayList<>();
                long[] counts = new long[2];
                try (RecordingReader r = Formats.open(f)) {
                    a.initialize(r.geometry());
                    a.results().subscribe(MarkerDetections.KIND, found::add);
                    a.results().subscribe(MarkerPackets.KIND, p -> {
                        if (p.events() > 0) counts[0]++;
                        counts[1] += p.candidates();
                    });
                    Batch b = new Batch();
                    try {
                        while (r.read(b)) a.filterPacket(b.events());
                    } catch (RecordingFormatException e) {
                        // a truncated sample: every complete event before it was read, and is decoded
                        System.out.println("  " + e.getMessage());
                    }
                    a.finish();
                }
                System.out.printf("aruco on %s (%s): %d packets with events, %d candidates, %d detections%n", f.getFileName(),
                        dicts.contains(",") ? "every dictionary" : dicts, counts[0], counts[1], found.size());
                for (MarkerDetections d : found) for (MarkerDetections.Marker m : d.markers()) System.out.println("  at " + d.timeUs() + ": " + m.dictionary() + " #" + m.id() + " " + java.util.Arrays.toString(m.corners()));
                assertEquals(List.of(), found, f + ": markers reported where there are none");
                packetsWithEvents += counts[0];
            }
        }
        assertTrue(packetsWithEvents > 100, "packets looked at: " + packetsWithEvents);
    }
}
