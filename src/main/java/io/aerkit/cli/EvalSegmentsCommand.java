package io.aerkit.cli;

import io.aerkit.eval.SegmentsEvaluator;
import io.aerkit.io.Json;
import io.aerkit.sim.GroundTruth;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code aerkit eval segments}: motion segmentation labels (labels.csv) against a generator's per-event labels. */
@Command(name = "segments", mixinStandardHelpOptions = true,
        description = {"Score motion segmentation (labels.csv of aerkit run --chain segment) against the generator's",
                "per-event labels: per window, the per-event IoU of the best cluster with each true object, and the",
                "detection rate (IoU >= 0.5). EMSGC's published figures use bounding boxes (EED) and masks (EV-IMO)."})
final class EvalSegmentsCommand implements Callable<Integer> {
    @Option(names = "--labels", required = true, description = "labels.csv (aerkit run --chain segment, segment first in the chain).")
    Path labelsFile;

    @Option(names = "--truth", required = true, description = "Ground-truth JSON with labels (aerkit simulate independent-object|scattered-blobs --truth).")
    Path truthFile;

    @Option(names = "--min-object-events", paramLabel = "N", defaultValue = "0",
            description = {"Score only the (window, object) pairs with at least N of the object's events in the window;",
                    "the smaller ones are counted (objects_below_min) and not scored. Default 0: every object."})
    int minObjectEvents;

    @Option(names = "--json", description = "Print one JSON object (with the per-window scores).")
    boolean json;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        if (minObjectEvents < 0) throw new IllegalArgumentException("--min-object-events must be 0 or more, got " + minObjectEvents);
        GroundTruth truth = GroundTruth.read(truthFile);
        if (!truth.hasLabels()) throw new IllegalArgumentException(truthFile + ": the scene '" + truth.scene() + "' has no per-event labels");
        SegmentsEvaluator.Labels labels = SegmentsEvaluator.Labels.read(labelsFile);
        SegmentsEvaluator ev;
        try {
            ev = SegmentsEvaluator.score(labels, truth::label, truth.labelCount(), minObjectEvents);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(labelsFile + " vs " + truthFile + ": " + e.getMessage(), e);
        }
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("truth", truthFile.toString());
        r.put("labels", labelsFile.toString());
        r.put("scene", truth.scene());
        r.putAll(ev.report());
        PrintWriter o = spec.commandLine().getOut();
        if (json) o.println(Json.write(r));
        else o.printf("%s vs %s (%s): %s%n", labelsFile, truthFile, truth.scene(), ev);
        return 0;
    }
}
