package io.aerkit.lines;

import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.Parameter;
import org.junit.jupiter.api.Test;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * ELiSeD's defaults are written once, in {@link ElisedConfig}: the detector starts from them, the
 * filters' descriptors declare them, and the parameter tables of docs/elised.md state them (each
 * table lists every parameter of its filter, with the descriptor's default).
 */
class ElisedConfigTest {
    @Test
    void detectorStartsFromTheConfig() {
        ElisedConfig c = new ElisedConfig();
        ElisedDetector d = new ElisedDetector(10, 10, c.bufferSize);
        assertEquals(c.bufferSize, d.bufferSize());
        ElisedConfig other = new ElisedConfig();
        other.bufferSize = 123;
        assertEquals(123, new ElisedDetector(10, 10, other).bufferSize());
    }

    @Test
    void bufferFollowsTheSensorSize() {
        ElisedConfig c = new ElisedConfig();
        // up to 256,000 pixels the paper's 8000 events; beyond, one event per 32 pixels
        assertEquals(8000, new ElisedDetector(128, 128, c).bufferSize());
        assertEquals(8000, new ElisedDetector(346, 260, c).bufferSize());
        assertEquals(9600, new ElisedDetector(640, 480, c).bufferSize());
        assertEquals(1280 * 720 / 32, new ElisedDetector(1280, 720, c).bufferSize());
        c.pixelsPerBufferedEvent = 0;
        assertEquals(8000, new ElisedDetector(1280, 720, c).bufferSize());
        // the filter, with its defaults, and with the rule off
        ElisedFilter f = new ElisedFilter();
        f.initialize(io.aerkit.event.SensorGeometry.of(1280, 720));
        assertEquals(28_800, f.detector().bufferSize());
        f.parameters().set("pixelsPerBufferedEvent", "0");
        f.reset();
        assertEquals(8000, f.detector().bufferSize());
        f.parameters().set("bufferSize", "40000");
        f.reset();
        assertEquals(40_000, f.detector().bufferSize());
    }

    @Test
    void descriptorsDeclareTheConfigsDefaults() {
        ElisedConfig c = new ElisedConfig();
        Map<String, String> elised = defaults(new ElisedFilter());
        assertEquals(Integer.toString(c.bufferSize), elised.get("bufferSize"));
        assertEquals(Integer.toString(c.pixelsPerBufferedEvent), elised.get("pixelsPerBufferedEvent"));
        assertEquals(c.toleranceDeg, Double.parseDouble(elised.get("toleranceDeg")));
        assertEquals(Integer.toString(c.sobelSize), elised.get("sobelSize"));
        assertEquals(Long.toString(c.maxAgeUs), elised.get("maxAgeUs"));
        assertEquals(Integer.toString(c.minNeighbours), elised.get("minNeighbours"));
        assertEquals(Integer.toString(c.minSupport), elised.get("minSupport"));
        assertEquals(c.widthToSplitPx, Double.parseDouble(elised.get("widthToSplitPx")));
        assertEquals(c.guardedMerges ? "aerkit" : "paper", elised.get("clustering"));
        assertEquals(c.compensated ? "compensated" : "plain", elised.get("fit"));
        assertEquals(c.mergeDistancePx, Double.parseDouble(elised.get("mergeDistancePx")));
        assertEquals(c.mergeGapPx, Double.parseDouble(elised.get("mergeGapPx")));
        assertEquals(Long.toString(c.snapshotUs), elised.get("snapshotUs"));
        ElisedConfig s = ElisedConfig.supportRegions();
        Map<String, String> regions = defaults(new SupportRegionsFilter());
        assertEquals(s.widthToSplitPx, Double.parseDouble(regions.get("widthToSplitPx")));
        assertEquals(Long.toString(s.snapshotUs), regions.get("snapshotUs"));
        Map<String, String> orientation = defaults(new OrientationFilter());
        assertEquals(Integer.toString(c.sobelSize), orientation.get("sobelSize"));
        assertEquals(Long.toString(c.maxAgeUs), orientation.get("maxAgeUs"));
    }

    @Test
    void docsStateTheDescriptorsDefaults() throws Exception {
        String doc = Files.readString(Path.of("docs/elised.md"));
        // elised: the table under "## Parameters"
        checkTable(doc, "## Parameters", new ElisedFilter());
        // orientation: the table after its heading
        checkTable(doc, "### `orientation`", new OrientationFilter());
        // support-regions: "`name` (default" in its paragraph
        int at = doc.indexOf("### `support-regions`");
        String para = doc.substring(doc.indexOf("Parameters:", at), doc.indexOf("\n\n", doc.indexOf("Parameters:", at)));
        Map<String, String> want = defaults(new SupportRegionsFilter());
        Matcher m = Pattern.compile("`(\\w+)` \\(`?([\\w.]+)").matcher(para);
        Map<String, String> stated = new LinkedHashMap<>();
        while (m.find()) stated.put(m.group(1), m.group(2));
        assertEquals(new TreeSet<>(want.keySet()), new TreeSet<>(stated.keySet()), "support-regions parameters in docs/elised.md");
        for (String k : want.keySet()) assertSame(want.get(k), stated.get(k), "support-regions." + k);
    }

    private static void checkTable(String doc, String heading, EventFilter f) {
        int at = doc.indexOf(heading);
        if (at < 0) throw new AssertionError("docs/elised.md has no heading " + heading);
        int start = doc.indexOf("| name | default |", at);
        List<String> rows = new ArrayList<>();
        for (String line : doc.substring(start).split("\n")) {
            if (!line.startsWith("|")) break;
            rows.add(line);
        }
        Map<String, String> stated = new LinkedHashMap<>();
        for (String r : rows.subList(2, rows.size())) {
            String[] c = r.split("\\|");
            stated.put(c[1].trim(), c[2].trim());
        }
        Map<String, String> want = defaults(f);
        assertEquals(new TreeSet<>(want.keySet()), new TreeSet<>(stated.keySet()), f.name() + " parameters in docs/elised.md");
        for (String k : want.keySet()) assertSame(want.get(k), stated.get(k), f.name() + "." + k);
    }

    /** Equal as numbers when both are numbers, else as text. */
    private static void assertSame(String want, String stated, String what) {
        try {
            assertEquals(Double.parseDouble(want), Double.parseDouble(stated), what + " default in docs/elised.md");
        } catch (NumberFormatException e) {
            assertEquals(want, stated, what + " default in docs/elised.md");
        }
    }

    private static Map<String, String> defaults(EventFilter f) {
        Map<String, String> m = new LinkedHashMap<>();
        for (Parameter p : f.parameters().list()) m.put(p.name(), p.defaultAsString());
        return m;
    }
}
