package io.aerkit.cli;

import io.aerkit.eval.MarkersCsv;
import io.aerkit.eval.MarkersEvaluator;
import io.aerkit.io.Json;
import io.aerkit.sim.GroundTruth;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code aerkit eval markers}: decoded markers (markers.csv, packets.csv) against a generator's marker truth. */
@Command(name = "markers", mixinStandardHelpOptions = true,
        description = {"Score decoded square markers against the generator's marker truth: pass and packet detection",
                "rates while the marker is fully visible, false ids, corner error (px)."})
final class EvalMarkersCommand implements Callable<Integer> {
    @Option(names = "--markers", required = true, description = "markers.csv (aerkit run --chain aruco or aruco-frames).")
    Path markersFile;

    @Option(names = "--packets", required = true, description = "packets.csv of the same run.")
    Path packetsFile;

    @Option(names = "--truth", required = true, description = "Ground-truth JSON of a marker scene (aerkit simulate marker --truth).")
    Path truthFile;

    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        GroundTruth truth = GroundTruth.read(truthFile);
        if (!truth.hasMarker()) throw new IllegalArgumentException(truthFile + ": the scene '" + truth.scene() + "' has no marker truth");
        List<io.aerkit.marker.MarkerPackets> packets = MarkersCsv.readPackets(packetsFile);
        List<io.aerkit.marker.MarkerDetections> detections = MarkersCsv.readMarkers(markersFile);
        MarkersEvaluator ev;
        try {
            ev = MarkersEvaluator.score(packets, detections, truth);
        } catch (IllegalArgumentException e) {
            // the two files do not belong together: say which ones
            throw new IllegalArgumentException(markersFile + " vs " + packetsFile + ": " + e.getMessage(), e);
        }
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("truth", truthFile.toString());
        r.put("markers", markersFile.toString());
        r.put("packets_file", packetsFile.toString());
        r.put("dictionary", truth.dictionary());
        r.put("id", (long) truth.markerId());
        r.put("scene_parameters", truth.sceneParameters());
        r.putAll(ev.report());
        PrintWriter o = spec.commandLine().getOut();
        if (json) {
            o.println(Json.write(r));
        } else {
            o.printf(Locale.ROOT, "%s vs %s (%s #%d): %s%n", markersFile, truthFile, truth.dictionary(), truth.markerId(), ev);
        }
        return 0;
    }
}
