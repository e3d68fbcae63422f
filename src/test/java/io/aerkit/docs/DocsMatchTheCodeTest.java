package io.aerkit.docs;

import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.Parameter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * The names and defaults the docs list are the code's: the parameter tables of docs/elised.md
 * against the filters' descriptors, the built-in filters README.md lists against the service file,
 * and the scenes and their defaults in README.md, docs/simulator.md and docs/ground-truth.md against
 * {@link Scenes} and the simulator's parameters. A default changed in one place fails here until
 * the other follows. The docs are part of the repository, so a missing file is a failure.
 */
class DocsMatchTheCodeTest {
    private static Path root() {
        String base = System.getProperty("basedir");
        Path p = base != null ? Path.of(base) : Path.of("").toAbsolutePath();
        assertTrue(Files.isRegularFile(p.resolve("docs/elised.md")), "docs/ not found from " + p);
        return p;
    }

    private static String read(String rel) throws IOException {
        return Files.readString(root().resolve(rel), StandardCharsets.UTF_8);
    }

    /** The built-in filters, from the service file of src/main (not the test plug-ins). */
    private static Map<String, EventFilter> builtInFilters() throws Exception {
        Map<String, EventFilter> out = new LinkedHashMap<>();
        for (String line : Files.readAllLines(root().resolve("src/main/resources/META-INF/services/io.aerkit.pipeline.EventFilter"))) {
            String c = line.strip();
            if (c.isEmpty() || c.startsWith("#")) continue;
            EventFilter f = (EventFilter) Class.forName(c).getDeclaredConstructor().newInstance();
            out.put(f.name(), f);
        }
        return out;
    }

    /** Rows {name → cells} of the first table after {@code heading} whose header starts with "| name |". */
    private static Map<String, String[]> table(String doc, String heading) {
        int h = doc.indexOf(heading);
        assertTrue(h >= 0, "heading '" + heading + "' not found");
        int start = doc.indexOf("| name |", h);
        assertTrue(start >= 0, "no '| name |' table after '" + heading + "'");
        Map<String, String[]> rows = new LinkedHashMap<>();
        String[] lines = doc.substring(start).split("\n");
        for (int i = 2; i < lines.length && lines[i].startsWith("|"); i++) {
            String[] cells = lines[i].split("\\|", -1);
            String[] c = new String[cells.length - 2];
            for (int k = 1; k < cells.length - 1; k++) c[k - 1] = cells[k].strip();
            rows.put(c[0], c);
        }
        return rows;
    }

    /** Equal as numbers when both are numbers (22.5 = 22.50, 8000 = 8000.0), else as text. */
    private static boolean sameValue(String doc, String code) {
        try {
            return Double.parseDouble(doc) == Double.parseDouble(code);
        } catch (NumberFormatException e) {
            return doc.equals(code);
        }
    }

    private static void checkTable(EventFilter f, Map<String, String[]> rows, String where) {
        Set<String> code = new TreeSet<>();
        for (Parameter p : f.parameters().list()) {
            code.add(p.name());
            String[] row = rows.get(p.name());
            if (row == null) continue;
            assertTrue(sameValue(row[1], p.defaultAsString()),
                    where + ": " + p.name() + " default " + row[1] + " in the doc, " + p.defaultAsString() + " in the code");
            assertEquals(p.unit(), row[2].equals("events") && p.unit().isEmpty() ? "" : row[2],
                    where + ": unit of " + p.name());
        }
        assertEquals(code, new TreeSet<>(rows.keySet()), where + ": the doc's parameter names against " + f.name() + "'s");
    }

    @Test
    void elisedAndOrientationParameterTablesAreTheFiltersDefaults() throws Exception {
        String doc = read("docs/elised.md");
        Map<String, EventFilter> filters = builtInFilters();
        checkTable(filters.get("elised"), table(doc, "## Parameters"), "docs/elised.md ## Parameters");
        checkTable(filters.get("orientation"), table(doc, "### `orientation`"), "docs/elised.md ### `orientation`");
    }

    @Test
    void hotpixelAndAntiflickerParameterTablesAreTheFiltersDefaults() throws Exception {
        String doc = read("docs/filters.md");
        Map<String, EventFilter> filters = builtInFilters();
        checkTable(filters.get("antiflicker"), table(doc, "## `antiflicker`"), "docs/filters.md ## `antiflicker`");
        checkTable(filters.get("hotpixel"), table(doc, "## `hotpixel`"), "docs/filters.md ## `hotpixel`");
    }

    @Test
    void arucoParameterTableIsTheFiltersDefaults() throws Exception {
        String doc = read("docs/markers.md");
        checkTable(builtInFilters().get("aruco"), table(doc, "### Parameters (`aruco`)"), "docs/markers.md ### Parameters (`aruco`)");
    }

    @Test
    void supportRegionsDefaultsInTheProseAreTheFilters() throws Exception {
        String doc = read("docs/elised.md");
        int h = doc.indexOf("### `support-regions`");
        int p = doc.indexOf("Parameters:", h);
        assertTrue(h >= 0 && p > h, "support-regions' parameter list not found");
        String list = doc.substring(p, doc.indexOf("\n\n", p));
        EventFilter f = builtInFilters().get("support-regions");
        Matcher m = Pattern.compile("`(\\w+)` \\(([0-9.]+)").matcher(list);
        Set<String> named = new TreeSet<>();
        Matcher n = Pattern.compile("`(\\w+)`").matcher(list);
        while (n.find()) if (!n.group(1).equals("aerkit") && !n.group(1).equals("paper") && !n.group(1).equals("elised")) named.add(n.group(1));
        int checked = 0;
        while (m.find()) {
            Parameter param = f.parameters().get(m.group(1));
            assertTrue(sameValue(m.group(2), param.defaultAsString()),
                    "support-regions " + m.group(1) + ": " + m.group(2) + " in docs/elised.md, " + param.defaultAsString() + " in the code");
            checked++;
        }
        assertTrue(checked >= 6, "defaults found in the list: " + checked);
        Set<String> code = new TreeSet<>();
        for (Parameter q : f.parameters().list()) code.add(q.name());
        assertEquals(code, named, "support-regions' parameters named in docs/elised.md");
    }

    @Test
    void readmeListsEveryBuiltInFilter() throws Exception {
        String readme = read("README.md");
        int h = readme.indexOf("## Filters");
        String section = readme.substring(h, readme.indexOf("\n## ", h + 1));
        Set<String> listed = new LinkedHashSet<>();
        Matcher m = Pattern.compile("(?m)^\\| `([a-z0-9-]+)` \\|").matcher(section);
        while (m.find()) listed.add(m.group(1));
        assertEquals(new TreeSet<>(builtInFilters().keySet()), new TreeSet<>(listed), "README.md ## Filters against the service file");
    }

    @Test
    void sceneNamesInTheDocsAreTheRegisteredScenes() throws IOException {
        Set<String> scenes = new TreeSet<>(Scenes.names());
        String readme = read("README.md");
        int h = readme.indexOf("## Synthetic scenes");
        String para = readme.substring(h, readme.indexOf("\n\n", readme.indexOf('\n', h) + 1));
        assertEquals(scenes, backticked(para), "README.md ## Synthetic scenes");
        String gt = read("docs/ground-truth.md");
        int r = gt.indexOf("| `scene` |");
        assertEquals(scenes, backticked(gt.substring(r, gt.indexOf('\n', r))), "docs/ground-truth.md, the `scene` member");
        assertEquals(scenes, new TreeSet<>(sceneRows(read("docs/simulator.md")).keySet()), "docs/simulator.md ## Scenes");
    }

    private static Set<String> backticked(String s) {
        Set<String> out = new TreeSet<>();
        Matcher m = Pattern.compile("`([a-z]+(?:-[a-z]+)*)`").matcher(s);
        while (m.find()) if (!m.group(1).equals("scene")) out.add(m.group(1));
        return out;
    }

    /** simulator.md's scene table: scene name → its "what" cell. */
    private static Map<String, String> sceneRows(String doc) {
        int h = doc.indexOf("## Scenes");
        int t = doc.indexOf("| scene |", h);
        Map<String, String> rows = new LinkedHashMap<>();
        String[] lines = doc.substring(t).split("\n");
        for (int i = 2; i < lines.length && lines[i].startsWith("|"); i++) {
            String[] c = lines[i].split("\\|", -1);
            rows.put(c[1].strip().replace("`", ""), c[2]);
        }
        return rows;
    }

    /**
     * Every "`param` (value" in simulator.md's scene table and prose, for a parameter of that scene
     * or of the simulator, is its default (ms read as 1000 µs for a ...Us parameter, kHz as 1000 Hz).
     */
    @Test
    void defaultsInSimulatorMdAreTheScenesAndTheSimulators() throws IOException {
        String doc = read("docs/simulator.md");
        Pattern p = Pattern.compile("`(\\w+)` \\(([0-9]++(?:\\.[0-9]++)?+)(?![\\u207B\\u2070-\\u2079\\u00B9\\u00B2\\u00B3])(?: ?(ms|kHz|µs|Hz|px|°/s))?");
        List<String> checked = new ArrayList<>();
        for (Map.Entry<String, String> row : sceneRows(doc).entrySet()) {
            Scene s = Scenes.create(row.getKey());
            Matcher m = p.matcher(row.getValue());
            while (m.find()) {
                Parameter param = s.parameters().get(m.group(1));
                checkDefault(param, m, "docs/simulator.md, " + row.getKey());
                checked.add(row.getKey() + "." + m.group(1));
            }
        }
        Simulator sim = new Simulator(Scenes.create("rotating-bar"));
        Set<String> simNames = new TreeSet<>();
        for (Parameter q : sim.parameters().list()) simNames.add(q.name());
        int prose = doc.indexOf("## Rendering");
        Matcher m = p.matcher(doc.substring(prose));
        while (m.find()) {
            if (!simNames.contains(m.group(1))) continue;
            checkDefault(sim.parameters().get(m.group(1)), m, "docs/simulator.md");
            checked.add("sim." + m.group(1));
        }
        // the thresholds are given as a pair: "(`threshold`, `thresholdSigma`) (0.2, 0.03)"
        Matcher pair = Pattern.compile("`threshold`, `thresholdSigma`\\) \\(([0-9.]+), ([0-9.]+)\\)").matcher(doc);
        assertTrue(pair.find(), "the thresholds' defaults in docs/simulator.md");
        assertTrue(sameValue(pair.group(1), sim.parameters().get("threshold").defaultAsString()), "threshold");
        assertTrue(sameValue(pair.group(2), sim.parameters().get("thresholdSigma").defaultAsString()), "thresholdSigma");
        System.out.println("docs/simulator.md defaults checked: " + checked);
        assertTrue(checked.size() >= 12, "defaults found and checked: " + checked);
    }

    private static void checkDefault(Parameter param, Matcher m, String where) {
        double v = Double.parseDouble(m.group(2));
        String unit = m.group(3);
        if ("ms".equals(unit) && param.name().endsWith("Us")) v *= 1000;
        if ("kHz".equals(unit) && param.name().endsWith("Hz")) v *= 1000;
        double code;
        try {
            code = Double.parseDouble(param.defaultAsString());
        } catch (NumberFormatException e) {
            fail(where + ": " + param.name() + " is not numeric: " + param.defaultAsString());
            return;
        }
        assertEquals(code, v, 1e-12, where + ": default of " + param.name() + " (" + m.group() + ")");
    }
}
