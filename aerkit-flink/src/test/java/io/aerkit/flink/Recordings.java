package io.aerkit.flink;

import io.aerkit.cli.Main;
import io.aerkit.io.Json;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Generator recordings for the job, {@code aerkit run} in-process, and comparing output folders. */
final class Recordings {
    private Recordings() { }

    /** Runs the CLI in this JVM; fails with its output unless it exits 0. */
    static String aerkit(String... args) { return aerkitExits(0, args); }

    /** Runs the CLI in this JVM; fails with its output unless it exits {@code expected}. */
    static String aerkitExits(int expected, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.execute(args, new PrintWriter(out, true), new PrintWriter(err, true));
        assertEquals(expected, code, () -> "aerkit " + String.join(" ", args) + " exited " + code + ":\n" + out + err);
        return out.toString();
    }

    /** Simulated recordings (AEDAT 4.0, with their truth) in {@code dir}: a bar at two speeds, a star, translating bars in a sub-folder. */
    static Path generate(Path dir, double seconds) throws IOException {
        Files.createDirectories(dir.resolve("more"));
        String d = Double.toString(seconds);
        aerkit("simulate", "rotating-bar", "--out", dir.resolve("bar-slow.aedat4").toString(), "--truth", dir.resolve("bar-slow.json").toString(),
                "--duration", d, "--set", "speedDegPerS=180");
        aerkit("simulate", "rotating-bar", "--out", dir.resolve("bar-fast.aedat4").toString(), "--truth", dir.resolve("bar-fast.json").toString(),
                "--duration", d, "--set", "speedDegPerS=720");
        aerkit("simulate", "translating-bars", "--out", dir.resolve("more/bars.aedat4").toString(), "--truth", dir.resolve("more/bars.json").toString(),
                "--duration", d);
        return dir;
    }

    /** Every file under {@code dir}, relative path → bytes, except those {@code skip} names (relative paths). */
    static Map<String, byte[]> files(Path dir, List<String> skip) throws IOException {
        Map<String, byte[]> m = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : (Iterable<Path>) s.filter(Files::isRegularFile)::iterator) {
                String rel = dir.relativize(p).toString();
                if (!skip.contains(rel)) m.put(rel, Files.readAllBytes(p));
            }
        }
        return m;
    }

    /**
     * Asserts that the recording folders under {@code flink} hold exactly the files of those under
     * {@code run} (the batch's own summary.json at the top aside), byte for byte, except that in
     * each summary.json the members that depend on timing are left out of the comparison.
     */
    static void assertSameOutputs(Path run, Path flink) throws IOException {
        Map<String, byte[]> a = files(run, List.of("summary.json"));
        Map<String, byte[]> b = files(flink, List.of());
        assertEquals(new ArrayList<>(a.keySet()), new ArrayList<>(b.keySet()), "the same files");
        int summaries = 0;
        for (Map.Entry<String, byte[]> e : a.entrySet()) {
            String name = e.getKey();
            String x = new String(e.getValue(), java.nio.charset.StandardCharsets.UTF_8);
            String y = new String(b.get(name), java.nio.charset.StandardCharsets.UTF_8);
            if (Path.of(name).getFileName().toString().equals("summary.json")) {
                summaries++;
                assertEquals(Json.write(withoutTiming(x)), Json.write(withoutTiming(y)), name);
            } else {
                assertEquals(x, y, name);
            }
        }
        assertTrue(summaries > 0, "summaries compared");
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> withoutTiming(String summary) {
        Map<String, Object> s = (Map<String, Object>) Json.parse(summary);
        io.aerkit.cli.ReplayParts.TIMING_MEMBERS.forEach(s::remove);
        if (s.get("filters") instanceof List<?> l) {
            for (Object f : l) io.aerkit.cli.ReplayParts.STAGE_TIMING_MEMBERS.forEach(((Map<String, Object>) f)::remove);
        }
        return s;
    }
}
