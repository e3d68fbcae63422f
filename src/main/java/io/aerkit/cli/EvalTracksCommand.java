package io.aerkit.cli;

import io.aerkit.eval.FeatureTrack;
import io.aerkit.eval.KltReference;
import io.aerkit.eval.TracksEvaluator;
import io.aerkit.eval.TracksFiles;
import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.io.Formats;
import io.aerkit.io.Json;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import io.aerkit.sim.GroundTruth;
import io.aerkit.track.IcpFilter;
import io.aerkit.track.TrackCollector;
import io.aerkit.track.TrackUpdates;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code aerkit eval tracks}: feature tracks (tracks.txt) against the true path of each starting
 * point (a generator's truth) or against KLT on the recording's frames ({@code --klt}); with
 * {@code --seeds} it first runs the icp tracker from given positions and times.
 */
@Command(name = "tracks", mixinStandardHelpOptions = true,
        description = {"Score feature tracks: tracking error (cut at 10 px), feature age relative to the time in view,",
                "and the CVPR 2023 benchmark's feature age over thresholds 1..31 px and expected feature age."})
final class EvalTracksCommand implements Callable<Integer> {
    @Option(names = "--tracks", description = {"tracks.txt (id t x y; aerkit run --chain icp). Its tracks_pose.csv beside it adds orientation errors.",
            "Repeatable: several files (e.g. D/icp/tracks.txt and D/emicp/tracks.txt of --chain icp,emicp) are scored against the same reference, one row each."})
    List<Path> tracksFiles = new ArrayList<>();

    @Option(names = "--poses", description = "tracks_pose.csv to take orientations from (default: the one beside --tracks, if any).")
    Path posesFile;

    @Option(names = "--truth", description = "Ground-truth JSON of a generator scene with motion (aerkit simulate --truth).")
    Path truthFile;

    @Option(names = "--klt", description = "Score against KLT on the frames of --events (OpenCV pyramidal LK, window 21) instead of --truth.")
    boolean klt;

    @Option(names = "--events", description = "The recording (for --seeds and --klt).")
    Path events;

    @Option(names = "--seeds", description = "Run icp on --events from these positions and times (lines id t x y; the first of each id) instead of its own detections, then score.")
    Path seedsFile;

    @Option(names = "--out", description = "With --seeds: write the tracks (tracks.txt, tracks_pose.csv) into this folder.")
    Path outDir;

    @Option(names = "--set", description = "With --seeds: an icp parameter, icp.param=value (repeatable).")
    List<String> settings = new ArrayList<>();

    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @Option(names = "--per-track", description = "List every track's figures (always in --json).")
    boolean perTrack;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        CommandLine cl = spec.commandLine();
        if ((truthFile == null) == !klt) throw new CommandLine.ParameterException(cl, "give either --truth or --klt");
        if (tracksFiles.isEmpty() == (seedsFile == null)) throw new CommandLine.ParameterException(cl, "give either --tracks or --seeds");
        if ((klt || seedsFile != null) && events == null) throw new CommandLine.ParameterException(cl, "--klt and --seeds need --events");
        if (tracksFiles.size() > 1) {
            if (posesFile != null) throw new CommandLine.ParameterException(cl, "--poses goes with one --tracks (with several, each file's tracks_pose.csv beside it is read)");
            return compare(cl);
        }
        Map<Integer, FeatureTrack> est;
        String source;
        if (seedsFile != null) {
            est = runSeeded();
            source = "icp from " + seedsFile + " on " + events;
        } else {
            est = readTracks(tracksFiles.get(0), posesFile);
            source = tracksFiles.get(0).toString();
        }
        Scored sc = score(est, source);
        TracksEvaluator ev = sc.ev;
        Map<String, Object> r = sc.report;
        if (seedReport != null) r.putAll(seedReport);
        KltReference ref = sc.klt;
        if (json || perTrack) r.put("per_track", sc.perTrack);
        PrintWriter o = cl.getOut();
        if (json) {
            o.println(Json.write(r));
            return 0;
        }
        o.printf(Locale.ROOT, "%s vs %s: %d tracks (%d without a reference)%n", source, klt ? "KLT on the frames of " + events : truthFile,
                ev.tracks(), (Integer) r.get("tracks_without_reference"));
        o.printf(Locale.ROOT, "  tracking error %.3f px (max %.3f, tracks cut at their first error above %.0f px), orientation error %s%n",
                ev.meanErrorPx(), ev.maxErrorPx(), TracksEvaluator.CUT_PX, orientation(ev));
        o.printf(Locale.ROOT, "  feature age relative to the time in view: mean %.4f, min %.4f; %d of %d tracks followed >= 99 %%%n",
                ev.meanRelativeAge(), ev.minRelativeAge(), ev.keptAtLeast99(), ev.tracks());
        o.printf(Locale.ROOT, "  CVPR 2023: feature age (thresholds 1..31 px) %.4f, expected feature age %.4f%n", ev.featureAge(),
                ev.expectedFeatureAge());
        if (ref != null) o.println("  " + kltLine(ref));
        if (seedReport != null) {
            o.printf(Locale.ROOT, "  seeds: %d given, %d started, %d without edges at their frame, %d after the last frame%s%n",
                    (Integer) seedReport.get("seeds"), (Integer) seedReport.get("seeds_started"), (Long) seedReport.get("seeds_without_edges"),
                    ((List<?>) seedReport.get("seeds_not_reached")).size(),
                    ((List<?>) seedReport.get("seeds_not_reached")).isEmpty() ? "" : " (ids " + seedReport.get("seeds_not_reached") + ")");
        }
        if (perTrack) {
            for (Object t : (List<?>) sc.perTrack) o.println("  " + t);
        }
        return 0;
    }

    private static String orientation(TracksEvaluator ev) {
        return Double.isNaN(ev.meanOrientationErrorDeg()) ? "n/a" : String.format(Locale.ROOT, "%.3f°", ev.meanOrientationErrorDeg());
    }

    private static String kltLine(KltReference ref) {
        return String.format(Locale.ROOT, "KLT on %d frames: median motion blur %.2f px (max %.2f)%s", ref.frames(), ref.medianBlurPx(),
                ref.maxBlurPx(), ref.reliable() ? "" : String.format(Locale.ROOT,
                        "; UNRELIABLE: the frames' blur exceeds %.1f px, KLT on them is no reference", KltReference.BLUR_LIMIT_PX));
    }

    /** A tracks file with the θ of its pose file (the given one, else the one beside it when present). */
    private static Map<Integer, FeatureTrack> readTracks(Path tracks, Path posesGiven) throws java.io.IOException {
        Map<Integer, FeatureTrack> est = TracksFiles.readTracks(tracks);
        Path poses = posesGiven != null ? posesGiven : tracks.resolveSibling(TrackUpdates.POSE_KIND.fileName());
        if (posesGiven != null || Files.isRegularFile(poses)) est = withTheta(est, TracksFiles.readPoses(poses), poses);
        return est;
    }

    /** Several tracks files against the same reference: one row each (one JSON object per file in "runs"). */
    private int compare(CommandLine cl) throws Exception {
        List<Map<String, Object>> runs = new ArrayList<>();
        List<Scored> scored = new ArrayList<>();
        for (Path p : tracksFiles) {
            Scored sc = score(readTracks(p, null), p.toString());
            if (json || perTrack) sc.report.put("per_track", sc.perTrack);
            runs.add(sc.report);
            scored.add(sc);
        }
        PrintWriter o = cl.getOut();
        if (json) {
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("reference", klt ? "klt" : "truth");
            r.put(klt ? "events" : "truth", (klt ? events : truthFile).toString());
            r.put("runs", runs);
            o.println(Json.write(r));
            return 0;
        }
        o.printf(Locale.ROOT, "%d tracks files vs %s (errors cut at %.0f px; age relative to the time in view)%n", tracksFiles.size(),
                klt ? "KLT on the frames of " + events : truthFile, TracksEvaluator.CUT_PX);
        int wName = "tracks file".length();
        for (Path p : tracksFiles) wName = Math.max(wName, p.toString().length());
        String fmt = "  %-" + wName + "s  %6s  %10s  %9s  %11s  %8s  %8s  %9s  %8s  %8s%n";
        o.printf(Locale.ROOT, fmt, "tracks file", "tracks", "error px", "max px", "orientation", "age mean", "age min", ">= 99 %",
                "CVPR age", "expected");
        for (int i = 0; i < scored.size(); i++) {
            TracksEvaluator ev = scored.get(i).ev;
            o.printf(Locale.ROOT, fmt, tracksFiles.get(i), ev.tracks(), String.format(Locale.ROOT, "%.3f", ev.meanErrorPx()),
                    String.format(Locale.ROOT, "%.3f", ev.maxErrorPx()), orientation(ev), String.format(Locale.ROOT, "%.4f", ev.meanRelativeAge()),
                    String.format(Locale.ROOT, "%.4f", ev.minRelativeAge()), ev.keptAtLeast99() + "/" + ev.tracks(),
                    String.format(Locale.ROOT, "%.4f", ev.featureAge()), String.format(Locale.ROOT, "%.4f", ev.expectedFeatureAge()));
        }
        for (Scored sc : scored) if (sc.klt != null) o.println("  " + sc.report.get("tracks_file") + ": " + kltLine(sc.klt));
        if (perTrack) {
            for (Scored sc : scored) {
                o.println("  " + sc.report.get("tracks_file") + ":");
                for (Object t : (List<?>) sc.perTrack) o.println("    " + t);
            }
        }
        return 0;
    }

    private record Scored(TracksEvaluator ev, Map<String, Object> report, Object perTrack, KltReference klt) { }

    /** Scores one set of tracks against the reference (--truth or --klt). */
    private Scored score(Map<Integer, FeatureTrack> est, String source) throws Exception {
        if (est.isEmpty()) throw new IllegalArgumentException(source + ": no tracks");
        TracksEvaluator ev = new TracksEvaluator();
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("tracks_file", source);
        KltReference ref = null;
        if (klt) {
            ref = new KltReference(est);
            try (RecordingReader reader = Formats.open(events)) {
                Batch b = new Batch();
                while (reader.read(b)) for (Frame f : b.frames()) ref.frame(f);
            }
            if (ref.frames() == 0) throw new IllegalArgumentException(events + ": has no APS frames; --klt needs frames to track on");
            Map<Integer, FeatureTrack> refs = ref.tracks();
            for (FeatureTrack e : est.values()) ev.add(e, refs.get(e.id()));
            r.put("reference", "klt");
            r.put("events", events.toString());
            r.put("frames", ref.frames());
            r.put("median_blur_px", ref.medianBlurPx());
            r.put("max_blur_px", ref.maxBlurPx());
            r.put("reference_reliable", ref.reliable());
        } else {
            GroundTruth truth = GroundTruth.read(truthFile);
            if (!truth.hasMotion()) throw new IllegalArgumentException(truthFile + ": the scene '" + truth.scene() + "' has no motion truth");
            for (FeatureTrack e : est.values()) {
                ev.add(e, TracksEvaluator.trueTrack(e.id(), e.firstUs(), e.x()[0], e.y()[0], truth, truth.geometry(), truth.durationUs(),
                        truth.sampleIntervalUs()));
            }
            r.put("reference", "truth");
            r.put("truth", truthFile.toString());
            r.put("scene", truth.scene());
            r.put("scene_parameters", truth.sceneParameters());
        }
        Map<String, Object> rep = ev.report();
        Object per = rep.remove("per_track");
        r.putAll(rep);
        return new Scored(ev, r, per, ref);
    }

    /** The tracks with θ from the pose file (rows at the same times). */
    private static Map<Integer, FeatureTrack> withTheta(Map<Integer, FeatureTrack> tracks, Map<Integer, FeatureTrack> poses, Path posesPath) {
        Map<Integer, FeatureTrack> out = new LinkedHashMap<>();
        for (FeatureTrack t : tracks.values()) {
            FeatureTrack p = poses.get(t.id());
            if (p == null || p.size() != t.size()) {
                throw new IllegalArgumentException(posesPath + ": feature " + t.id() + " has " + (p == null ? 0 : p.size())
                        + " rows, the tracks file " + t.size() + " (not the poses of the same run?)");
            }
            out.put(t.id(), new FeatureTrack(t.id(), t.tUs(), t.x(), t.y(), p.theta()));
        }
        return out;
    }

    /** With --seeds: how many were given, started, without edges, not reached by a frame (their ids). */
    private Map<String, Object> seedReport;

    /** Runs icp on --events from the seeds; writes the result files into --out when given. */
    private Map<Integer, FeatureTrack> runSeeded() throws Exception {
        List<IcpFilter.Seed> seeds = new ArrayList<>();
        for (FeatureTrack t : TracksFiles.readTracks(seedsFile).values()) seeds.add(new IcpFilter.Seed(t.id(), t.firstUs(), t.x()[0], t.y()[0]));
        if (seeds.isEmpty()) throw new IllegalArgumentException(seedsFile + ": no seeds");
        IcpFilter icp = new IcpFilter();
        icp.setSeeds(seeds);
        FilterChain chain = new FilterChain(List.of(icp));
        for (String s : settings) UsageException.check(() -> FilterRegistry.applySetting(chain, s));
        TrackCollector collector = new TrackCollector();
        icp.results().subscribe(TrackUpdates.KIND, collector);
        Map<String, Object> summary = outDir != null
                ? Replay.run(events, chain, outDir, io.aerkit.io.ReadOptions.DEFAULT)
                : null;
        if (summary == null) {
            long frames = 0;
            try (RecordingReader reader = Formats.open(events)) {
                chain.initialize(reader.geometry(), reader.calibration().orElse(null));
                Batch b = new Batch();
                long read = 0;
                try {
                    while (reader.read(b)) {
                        read += b.events().size();
                        frames += b.frames().size();
                        chain.process(b, p -> { });
                    }
                } catch (io.aerkit.io.RecordingFormatException e) {
                    if (!Replay.endsTheResult(e, read)) throw e; // a cut recording is scored on what was read, as with --out
                }
                chain.finish();
            }
            Replay.requireFrames(events.toString(), chain, frames);
        }
        // what became of each seed is reported: none goes missing without a word
        List<Integer> notReached = icp.seedsNotReached();
        long withoutEdges = icp.lostCounts().get("seed_without_edges");
        seedReport = new LinkedHashMap<>();
        seedReport.put("seeds", seeds.size());
        seedReport.put("seeds_started", (int) (seeds.size() - notReached.size() - withoutEdges));
        seedReport.put("seeds_without_edges", withoutEdges);
        seedReport.put("seeds_not_reached", notReached);
        Map<Integer, FeatureTrack> out = new LinkedHashMap<>();
        for (Map.Entry<Integer, List<double[]>> e : collector.rows().entrySet()) out.put(e.getKey(), TracksFiles.track(e.getKey(), e.getValue(), true));
        return out;
    }
}
