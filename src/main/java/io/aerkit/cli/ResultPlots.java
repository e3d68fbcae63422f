package io.aerkit.cli;

import io.aerkit.eval.SegmentLengthHistogram;
import io.aerkit.lines.SegmentSnapshot;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.ResultKind;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.style.markers.SeriesMarkers;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Plots for results people would rather look at than read, drawn with XChart: for each stage that
 * emits line segments, the histogram of segment lengths (one PNG per input, and in a batch one
 * overlaid series per input, so recordings of one scene at different speeds compare at a glance).
 * The histogram data also go into summary.json, so a batch report (or --resume) can redraw them.
 */
final class ResultPlots {
    static final double BIN_PX = 2;
    static final double MAX_PX = 200;

    private final Map<String, SegmentLengthHistogram> segmentHistograms = new LinkedHashMap<>();

    ResultPlots(FilterChain chain) {
        for (FilterChain.Stage s : chain.stages()) {
            for (ResultKind<?> k : s.filter().results().kinds()) {
                if (k == SegmentSnapshot.KIND) {
                    SegmentLengthHistogram h = new SegmentLengthHistogram(BIN_PX, MAX_PX);
                    segmentHistograms.put(s.label(), h);
                    s.filter().results().subscribe(SegmentSnapshot.KIND, h::add);
                }
            }
        }
    }

    boolean isEmpty() { return segmentHistograms.isEmpty(); }

    /** The data for summary.json: stage label → {bin_px, fractions, segments}. */
    Map<String, Object> data() {
        Map<String, Object> m = new LinkedHashMap<>();
        for (Map.Entry<String, SegmentLengthHistogram> e : segmentHistograms.entrySet()) {
            SegmentLengthHistogram h = e.getValue();
            List<Double> f = new ArrayList<>();
            for (int b = 0; b < h.bins(); b++) f.add(h.fraction(b));
            Map<String, Object> d = new LinkedHashMap<>();
            d.put("bin_px", BIN_PX);
            d.put("segments", h.total());
            d.put("mean_px", h.total() > 0 ? h.meanPx() : null);
            d.put("fractions", f);
            m.put(e.getKey(), d);
        }
        return m;
    }

    /** Writes DIR/plots/segment_lengths_<stage>.png for this input; returns the files written. */
    List<String> write(Path dir, String inputName) throws IOException {
        List<String> files = new ArrayList<>();
        for (Map.Entry<String, Object> e : data().entrySet()) {
            Path f = dir.resolve("plots").resolve("segment_lengths_" + e.getKey() + ".png");
            plotHistograms(Map.of(inputName, e.getValue()), "Segment lengths (" + e.getKey() + ")", f);
            files.add(dir.relativize(f).toString());
        }
        return files;
    }

    /** One series per entry: name → {bin_px, fractions} as in {@link #data()}. */
    @SuppressWarnings("unchecked")
    static void plotHistograms(Map<String, Object> series, String title, Path file) throws IOException {
        XYChart chart = new XYChartBuilder().width(800).height(500).title(title)
                .xAxisTitle("segment length (px)").yAxisTitle("fraction of segments").build();
        chart.getStyler().setMarkerSize(0);
        for (Map.Entry<String, Object> e : series.entrySet()) {
            Map<String, Object> d = (Map<String, Object>) e.getValue();
            double bin = ((Number) d.get("bin_px")).doubleValue();
            List<?> fr = (List<?>) d.get("fractions");
            double[] xs = new double[fr.size()];
            double[] ys = new double[fr.size()];
            for (int i = 0; i < fr.size(); i++) {
                xs[i] = (i + 0.5) * bin;
                ys[i] = ((Number) fr.get(i)).doubleValue();
            }
            chart.addSeries(e.getKey(), xs, ys).setMarker(SeriesMarkers.NONE);
        }
        Files.createDirectories(file.toAbsolutePath().getParent());
        BitmapEncoder.saveBitmap(chart, file.toString(), BitmapEncoder.BitmapFormat.PNG);
    }
}
