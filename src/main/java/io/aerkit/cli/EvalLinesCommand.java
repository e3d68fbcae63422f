package io.aerkit.cli;

import io.aerkit.io.Json;
import io.aerkit.eval.LinesEvaluator;
import io.aerkit.eval.MotionCoverage;
import io.aerkit.eval.SegmentSupport;
import io.aerkit.eval.SegmentsCsv;
import io.aerkit.eval.TruthEdges;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.pipeline.Result;
import io.aerkit.render.SliceRenderer;
import io.aerkit.sim.GroundTruth;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code aerkit eval lines}: line segments (segments.csv) against a generator's true edges. */
@Command(name = "lines", mixinStandardHelpOptions = true,
        description = {"Score line segments against true edges (--truth): offset, angle error, coverage, id changes, precision,",
                "and the coverage by how fast each edge moves across itself (an edge sliding along itself fires no events);",
                "and against the events of their recording (--events): support, its chance level, segments per snapshot.",
                "Optionally render segments over events at one time to a PNG."})
final class EvalLinesCommand implements Callable<Integer> {
    @Option(names = "--truth", description = "Ground-truth JSON (aerkit simulate --truth).")
    Path truthFile;

    @Option(names = "--segments", required = true, description = "segments.csv (aerkit run --chain elised).")
    Path segmentsFile;

    @Option(names = "--snapshot-us", defaultValue = "1000", description = "Snapshot period the segments were written with, µs (default: ${DEFAULT-VALUE}); a snapshot time without rows counts as no segments.")
    long snapshotUs;

    @Option(names = "--from-us", defaultValue = "0", description = "Score snapshots from this time on, µs (default: ${DEFAULT-VALUE}).")
    long fromUs;

    @Option(names = "--max-angle-deg", defaultValue = "10", description = "Largest angle between a segment and its edge (default: ${DEFAULT-VALUE}).")
    double maxAngleDeg;

    @Option(names = "--min-edge-px", defaultValue = "20", description = "Shortest visible edge scored (default: ${DEFAULT-VALUE}).")
    double minEdgePx;

    @Option(names = "--max-distance-px", description = "The gate: largest distance of a segment's centre from the edge's line for a match, "
            + "and of its endpoints (mean) for precision (default: ${DEFAULT-VALUE}, the library's LinesEvaluator.GATE_PX).")
    double maxDistancePx = LinesEvaluator.GATE_PX;

    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @Option(names = "--render-at", description = "Render segments over events at this time, µs (needs --events and --png).")
    Long renderAtUs;

    @Option(names = "--events", description = "Recording the segments came from: the support measure, and the events for --render-at.")
    Path events;

    @Option(names = "--png", description = "Output PNG (for --render-at).")
    Path png;

    @Option(names = "--window-us", defaultValue = "5000", description = "Events of this long before the render time are shown (default: ${DEFAULT-VALUE}).")
    long windowUs;

    @Option(names = "--scale", defaultValue = "4", description = "Render scale, screen pixels per sensor pixel (default: ${DEFAULT-VALUE}).")
    int scale;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        if (snapshotUs <= 0) throw new CommandLine.ParameterException(spec.commandLine(), "--snapshot-us must be > 0");
        if (truthFile == null && events == null)
            throw new CommandLine.ParameterException(spec.commandLine(), "give --truth, --events or both");
        List<SegmentSnapshot> snaps = SegmentsCsv.read(segmentsFile);
        int unaligned = 0;
        for (SegmentSnapshot s : snaps) if (s.timeUs() % snapshotUs != 0) unaligned++;
        if (unaligned > 0) {
            throw new IllegalArgumentException(segmentsFile + ": " + unaligned + " snapshot times are not multiples of --snapshot-us " + snapshotUs);
        }
        Map<String, Object> r = new LinkedHashMap<>();
        if (truthFile != null) r.putAll(scoreTruth(snaps));
        else r.put("segments", segmentsFile.toString());
        if (events != null) {
            r.put("events", events.toString());
            r.putAll(support(snaps));
        }
        if (renderAtUs != null) {
            if (truthFile == null) throw new CommandLine.ParameterException(spec.commandLine(), "--render-at needs --truth");
            GroundTruth t = GroundTruth.read(truthFile);
            r.put("png", render(t, t.geometry(), snaps).toString());
        }
        PrintWriter o = spec.commandLine().getOut();
        if (json) {
            o.println(Json.write(r));
            return 0;
        }
        if (truthFile != null) {
            o.printf(Locale.ROOT, "%s vs %s (%s): %d snapshots, %d edges%n", segmentsFile, truthFile, r.get("scene"), (Long) r.get("snapshots"), (Long) r.get("edges"));
            o.printf(Locale.ROOT, "  mean offset %.3f px, angle error %.3f°, coverage %.2f %%, id changes %d (%.2f per edge)%n",
                    (Double) r.get("mean_offset_px"), (Double) r.get("mean_angle_error_deg"), 100 * (Double) r.get("coverage"),
                    (Long) r.get("id_changes"), (Double) r.get("id_changes_per_edge"));
            o.printf(Locale.ROOT, "  precision %s of %d segments of at least %.0f px (gate %.1f px)%n", fmt(r.get("precision")),
                    (Long) r.get("precision_segments"), LinesEvaluator.PRECISION_MIN_LENGTH_PX, maxDistancePx);
            @SuppressWarnings("unchecked")
            Map<String, Object> mc = (Map<String, Object>) r.get("coverage_by_motion");
            o.printf(Locale.ROOT, "  coverage of the edges moving across themselves at %.0f px/s or more, or paused after they did: %s of %d edge-snapshots%n",
                    MotionCoverage.MOVING_PX_PER_S, fmt(mc.get("moving_or_seen_coverage")), (Long) mc.get("moving_or_seen_edges"));
        }
        if (events != null) {
            o.printf(Locale.ROOT, "%s vs the events of %s: support %s (chance %s), %.1f segments per snapshot, %d snapshots every %d ms or %d events%n",
                    segmentsFile, events, fmt(r.get("support")), fmt(r.get("support_chance")), (Double) r.get("segments_per_snapshot"),
                    (Long) r.get("support_snapshots"), SegmentSupport.PERIOD_US / 1000, SegmentSupport.PERIOD_EVENTS);
        }
        if (r.containsKey("png")) o.println("  wrote " + r.get("png"));
        return 0;
    }

    private static String fmt(Object v) {
        return v == null ? "n/a" : String.format(Locale.ROOT, "%.3f", (Double) v);
    }

    /** The support measure: the segments (every snapshot time of the grid, rows or none) against the recording's events. */
    private Map<String, Object> support(List<SegmentSnapshot> snaps) throws Exception {
        Map<Long, SegmentSnapshot> byTime = new HashMap<>();
        for (SegmentSnapshot s : snaps) byTime.put(s.timeUs(), s);
        try (RecordingReader reader = Formats.open(events)) {
            SensorGeometry g = reader.geometry();
            SegmentSupport m = new SegmentSupport(g.width(), g.height());
            Batch b = new Batch();
            long next = Long.MIN_VALUE;
            while (reader.read(b)) {
                EventPacket e = b.events();
                if (e.isEmpty()) continue;
                // the snapshot times the filter used: multiples of the period after the first event
                if (next == Long.MIN_VALUE) next = (Math.floorDiv(e.firstTimestamp(), snapshotUs) + 1) * snapshotUs;
                for (; next <= e.lastTimestamp(); next += snapshotUs) {
                    SegmentSnapshot s = byTime.get(next);
                    m.addSnapshot(s != null ? s : new SegmentSnapshot(next, 0, new long[0], new double[0], new int[0], new long[0]));
                }
                m.addEvents(e);
            }
            m.finish();
            return m.report();
        }
    }

    /** The scores against the truth. */
    private Map<String, Object> scoreTruth(List<SegmentSnapshot> snaps) throws Exception {
        GroundTruth truth = GroundTruth.read(truthFile);
        if (!truth.hasEdges()) throw new IllegalArgumentException(truthFile + ": the scene '" + truth.scene() + "' has no edge truth");
        SensorGeometry g = truth.geometry();
        Map<Long, SegmentSnapshot> byTime = new HashMap<>();
        for (SegmentSnapshot s : snaps) byTime.put(s.timeUs(), s);
        LinesEvaluator ev = new LinesEvaluator(maxAngleDeg, minEdgePx, maxDistancePx);
        MotionCoverage motion = new MotionCoverage(truth, truth.sampleTimeUs(0), truth.durationUs(), maxAngleDeg, minEdgePx, maxDistancePx);
        long first = Math.max(snapshotUs, Math.floorDiv(fromUs + snapshotUs - 1, snapshotUs) * snapshotUs);
        for (long t = first; t < truth.durationUs(); t += snapshotUs) {
            SegmentSnapshot s = byTime.get(t);
            if (s == null) s = new SegmentSnapshot(t, 0, new long[0], new double[0], new int[0], new long[0]);
            ev.add(s, truth, g);
            motion.add(s, g);
        }
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("truth", truthFile.toString());
        r.put("segments", segmentsFile.toString());
        r.put("scene", truth.scene());
        r.put("scene_parameters", truth.sceneParameters());
        r.putAll(ev.report());
        r.put("coverage_by_motion", motion.report());
        return r;
    }

    private Path render(GroundTruth truth, SensorGeometry g, List<SegmentSnapshot> snaps) throws Exception {
        if (events == null || png == null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--render-at needs --events and --png");
        }
        long t = renderAtUs;
        SliceRenderer sr = new SliceRenderer(g);
        try (RecordingReader reader = Formats.open(events)) {
            if (reader.geometry().width() != g.width() || reader.geometry().height() != g.height()) {
                throw new IllegalArgumentException(events + ": sensor " + reader.geometry().width() + "x" + reader.geometry().height()
                        + " differs from the truth's " + g.width() + "x" + g.height());
            }
            Batch b = new Batch();
            while (reader.read(b)) {
                EventPacket e = b.events();
                if (e.isEmpty()) continue;
                sr.add(e.sliceByTime(Long.MIN_VALUE, t + 1));
                if (e.lastTimestamp() > t) break;
            }
        }
        List<Result> overlay = new ArrayList<>();
        overlay.add(new TruthEdges(t, truth.edgesAt(t)));
        SegmentSnapshot latest = null;
        for (SegmentSnapshot s : snaps) if (s.timeUs() <= t) latest = s;
        if (latest != null) overlay.add(latest);
        SliceRenderer.writePng(sr.render(t, windowUs, scale, overlay), png);
        return png;
    }
}
