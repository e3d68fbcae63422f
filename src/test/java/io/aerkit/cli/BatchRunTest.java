package io.aerkit.cli;

import io.aerkit.io.Json;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import java.util.Map;

import static io.aerkit.cli.CliTest.cli;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Batch replay over a directory of generator recordings (one of them truncated) and the real files
 * in ../shared/data, with two jobs: every good file has its outputs, the files cut short are results
 * with status truncated, the one with no complete event is reported failed, the exit code is
 * non-zero, and --resume then does no work.
 */
class BatchRunTest {
    private static final Path REAL = Path.of("../shared/data/real");

    @SuppressWarnings("unchecked")
    private static Map<String, Object> json(Path p) throws IOException {
        return (Map<String, Object>) Json.parse(Files.readString(p));
    }

    @Test
    void directoryWithACorruptFileAndResume(@TempDir Path tmp) throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(REAL), "skipped: ../shared/data is absent");
        Path in = tmp.resolve("in");
        Files.createDirectories(in.resolve("sub"));
        assertEquals(0, cli("simulate", "rotating-bar", "--duration", "0.2", "--out", in.resolve("bar.aedat4").toString()).code());
        assertEquals(0, cli("simulate", "translating-bars", "--duration", "0.2", "--out", in.resolve("sub/bars.aedat4").toString()).code());
        byte[] whole = Files.readAllBytes(in.resolve("bar.aedat4"));
        Files.write(in.resolve("broken.aedat4"), java.util.Arrays.copyOf(whole, whole.length / 2));
        Files.writeString(in.resolve("notes.txt"), "not a recording\n");
        Path out = tmp.resolve("out");

        CliTest.Out r = cli("run", in.toString(), REAL.toString(), "--jobs", "2", "--chain", "ba,refractory", "--out", out.toString(), "-q");
        assertEquals(1, r.code(), "a failed input makes the exit code non-zero\n" + r.out() + r.err());
        Map<String, Object> all = json(out.resolve("summary.json"));
        List<Map<String, Object>> results = (List<Map<String, Object>>) (List<?>) all.get("results");
        int ok = 0;
        int truncated = 0;
        for (Map<String, Object> f : results) {
            Path input = Path.of((String) f.get("input"));
            Path dir = out.resolve((String) f.get("output_dir"));
            Map<String, Object> s = json(dir.resolve("summary.json"));
            String name = input.getFileName().toString();
            // the DVS128 header-only file has 4 complete records and 6 stray bytes, the DAVIS240C one
            // 3 records that are no events (and 4 stray bytes)
            if (name.equals("broken.aedat4") || name.equals("mibblez_dvs128_aedat2_header_only.aedat")) {
                assertEquals("truncated", f.get("status"), name + ": " + f.get("error"));
                Map<String, Object> t = (Map<String, Object>) s.get("truncation");
                assertEquals(s.get("events"), t.get("events_read"), name);
                if (!name.equals("broken.aedat4")) assertEquals(4L, t.get("events_read"), name);
                assertTrue((Long) s.get("events") > 0 && f.get("error") == null, name);
                truncated++;
            } else if (name.contains("header_only")) {
                assertEquals("failed", f.get("status"), name);
                assertTrue(((String) f.get("error")).contains(name), "the error names the file: " + f.get("error"));
            } else {
                assertEquals("ok", f.get("status"), name + ": " + f.get("error"));
                assertTrue(Files.isRegularFile(dir.resolve("summary.json")));
                CliTest.Out info = cli("info", input.toString(), "--json");
                Map<String, Object> expected = (Map<String, Object>) Json.parse(info.out().strip());
                assertEquals(expected.get("events"), s.get("events"), name);
                ok++;
            }
        }
        assertTrue(r.out().contains("not a recording, skipped: ") && r.out().contains("notes.txt"), r.out());
        assertEquals(2 + 10, ok, "the two generator files and ten good real files");
        assertTrue(Files.isDirectory(out.resolve("sub/bars.aedat4")), "output folders follow the relative path");
        assertEquals(2, truncated);
        assertEquals(1, ((Number) all.get("failed")).intValue());
        assertEquals(2, ((Number) all.get("truncated")).intValue());
        assertTrue(r.out().contains(", 1 failed, 2 truncated, "), r.out());

        // --resume: nothing is processed again
        Path marker = out.resolve("bar.aedat4/summary.json");
        FileTime before = Files.getLastModifiedTime(marker);
        CliTest.Out again = cli("run", in.toString(), REAL.toString(), "--jobs", "2", "--chain", "ba,refractory", "--out", out.toString(), "-q", "--resume");
        assertEquals(1, again.code(), "the failed input is still failed");
        assertEquals(before, Files.getLastModifiedTime(marker), "resume re-ran a complete input");
        for (Map<String, Object> f : (List<Map<String, Object>>) (List<?>) json(out.resolve("summary.json")).get("results")) {
            assertTrue(((String) f.get("status")).startsWith("skipped"), f.get("input") + " was run again: " + f.get("status"));
        }

        // --resume with a changed parameter: the outputs no longer fit, so every input runs again
        CliTest.Out changed = cli("run", in.toString(), REAL.toString(), "--jobs", "2", "--chain", "ba,refractory", "--out", out.toString(), "-q",
                "--resume", "--set", "refractory.periodUs=2000");
        assertEquals(1, changed.code());
        for (Map<String, Object> f : (List<Map<String, Object>>) (List<?>) json(out.resolve("summary.json")).get("results")) {
            assertFalse(((String) f.get("status")).startsWith("skipped"), f.get("input") + " was skipped after the chain changed");
        }
        assertNotEquals(before, Files.getLastModifiedTime(marker), "bar.aedat4 was not run again");
    }
}
