package io.aerkit.cli;

import io.aerkit.io.Json;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/** The final table and the overall summary.json of a batch replay. */
final class BatchReport {
    private BatchReport() { }

    /**
     * Prints the table, writes {@code out/summary.json}, returns the exit code: 1 when any input
     * failed, or with {@code strict} when any was truncated; else 0.
     */
    static int write(List<BatchRunner.Outcome> outcomes, List<Path> skipped, Path out, PrintWriter o, int jobs, boolean strict) throws IOException {
        int failed = 0;
        int truncated = 0;
        long events = 0;
        double wall = 0;
        List<Object> files = new ArrayList<>();
        o.printf(Locale.ROOT, "%-48s %-14s %14s %9s  %s%n", "input", "status", "events", "seconds", "outputs / error");
        for (BatchRunner.Outcome oc : outcomes) {
            Map<String, Object> s = oc.summary();
            long ev = s != null && s.get("events") instanceof Number nn ? nn.longValue() : 0;
            boolean bad = oc.status().equals("failed") || oc.status().equals("skipped-failed");
            boolean cut = oc.status().equals("truncated") || oc.status().equals("skipped-truncated");
            if (bad) failed++;
            if (cut) truncated++;
            if (oc.status().equals("ok") || oc.status().equals("truncated")) {
                events += ev;
                wall += oc.seconds();
            }
            Object outs = s != null ? s.get("outputs") : null;
            String detail = bad ? oc.error() : outs instanceof Map<?, ?> m ? String.join(", ", m.keySet().stream().map(Object::toString).toList()) : "";
            if (cut && s != null && s.get("truncation") instanceof Map<?, ?> t) {
                detail = (detail.isEmpty() ? "" : detail + "; ") + Replay.truncationText(t);
            }
            o.printf(Locale.ROOT, "%-48s %-14s %,14d %9.3f  %s%n", oc.input().relativeName(), oc.status(), ev, oc.seconds(), detail);
            Map<String, Object> f = new LinkedHashMap<>();
            f.put("input", oc.input().path().toString());
            f.put("output_dir", out.relativize(oc.outDir()).toString());
            f.put("status", oc.status());
            f.put("events", ev);
            f.put("wall_seconds", oc.seconds());
            f.put("outputs", outs);
            f.put("error", oc.error());
            if (s != null && s.get("truncation") != null) f.put("truncation", s.get("truncation"));
            if (s != null && s.get("note") != null) f.put("note", s.get("note"));
            files.add(f);
        }
        for (Path p : skipped) o.println("not a recording, skipped: " + p);
        List<String> plots = overlayPlots(outcomes, out);
        Map<String, Object> s = new LinkedHashMap<>();
        s.put("files", outcomes.size());
        s.put("failed", failed);
        s.put("truncated", truncated);
        s.put("jobs", jobs);
        s.put("events", events);
        s.put("processing_seconds", wall);
        s.put("not_recordings", skipped.stream().map(Path::toString).toList());
        s.put("plots", plots);
        s.put("results", files);
        Files.createDirectories(out);
        Files.writeString(out.resolve("summary.json"), Json.write(s) + "\n");
        o.printf(Locale.ROOT, "%d files, %d failed, %d truncated, %,d events; summary in %s%n", outcomes.size(), failed, truncated, events,
                out.resolve("summary.json"));
        return failed > 0 || strict && truncated > 0 ? 1 : 0;
    }

    /** One overlaid segment-length histogram per stage label, a series per input (e.g. per speed). */
    @SuppressWarnings("unchecked")
    private static List<String> overlayPlots(List<BatchRunner.Outcome> outcomes, Path out) throws IOException {
        Map<String, Map<String, Object>> byStage = new LinkedHashMap<>();
        for (BatchRunner.Outcome oc : outcomes) {
            if (oc.summary() == null || !(oc.summary().get("segment_length_histograms") instanceof Map<?, ?> m)) continue;
            for (Map.Entry<?, ?> e : m.entrySet()) {
                byStage.computeIfAbsent((String) e.getKey(), k -> new LinkedHashMap<>()).put(oc.input().relativeName(), e.getValue());
            }
        }
        List<String> files = new ArrayList<>();
        for (Map.Entry<String, Map<String, Object>> e : byStage.entrySet()) {
            Path f = out.resolve("plots").resolve("segment_lengths_" + e.getKey() + ".png");
            ResultPlots.plotHistograms(e.getValue(), "Segment lengths per input (" + e.getKey() + ")", f);
            files.add(out.relativize(f).toString());
        }
        return files;
    }
}
