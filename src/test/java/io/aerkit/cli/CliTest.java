package io.aerkit.cli;

import org.junit.jupiter.api.Test;

import java.io.PrintWriter;
import java.io.StringWriter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The CLI's contract: exit codes, one-line errors, plug-ins listed. */
class CliTest {
    /** Exit code, stdout and stderr of one CLI call. */
    record Out(int code, String out, String err) { }

    static Out cli(String... args) {
        StringWriter o = new StringWriter();
        StringWriter e = new StringWriter();
        int code = Main.execute(args, new PrintWriter(o), new PrintWriter(e));
        return new Out(code, o.toString(), e.toString());
    }

    @Test
    void versionAndHelp() {
        Out v = cli("--version");
        assertEquals(0, v.code());
        assertTrue(v.out().startsWith("aerkit "), v.out());
        Out h = cli("--help");
        assertEquals(0, h.code());
        for (String c : new String[]{"info", "run", "convert", "simulate", "eval", "bench", "view"}) {
            assertTrue(h.out().contains(c), "help lacks " + c);
        }
    }

    @Test
    void listFiltersShowsPluginsFromTheClassPath() {
        Out r = cli("run", "--list-filters");
        assertEquals(0, r.code());
        assertTrue(r.out().contains("every-other"), "the test plug-in is not listed:\n" + r.out());
        assertTrue(r.out().contains("refractory") && r.out().contains("periodUs"), r.out());
    }

    @Test
    void missingInputIsOneLineNamingTheFile() {
        Out r = cli("run", "--input", "missing.aedat4", "--out", "target/cli-missing");
        assertNotEquals(0, r.code());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains("missing.aedat4"), r.err());
        assertFalse(r.err().contains("Exception"), r.err());
    }

    @Test
    void debugAddsTheStackTraceWhereverItStands(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) throws Exception {
        String empty = java.nio.file.Files.write(tmp.resolve("empty.aedat4"), new byte[0]).toString();
        Out plain = cli("info", empty);
        assertEquals(1, plain.code());
        assertEquals(1, plain.err().strip().lines().count(), plain.err());
        for (String[] args : new String[][] {{"info", empty, "--debug"}, {"--debug", "info", empty}}) {
            Out d = cli(args);
            assertEquals(1, d.code());
            assertTrue(d.err().contains("\tat io.aerkit.io.Formats.detect"), d.err());
        }
    }

    @Test
    void anOutputInAMissingFolderSaysSo(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) {
        Out r = cli("convert", "test-data/default.aedat4", tmp.resolve("no/such/folder/o.aedat4").toString());
        assertEquals(1, r.code());
        assertTrue(r.err().contains("does not exist") && r.err().contains("folder"), r.err());
    }

    @Test
    void formatsThatCannotBeWrittenAndMisplacedOptionsAreBadUsage(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) {
        String in = "test-data/default.aedat4";
        String[][] calls = {
            {"convert", in, tmp.resolve("x.aedat4").toString(), "--format", "EVT2"},
            {"convert", in, tmp.resolve("x.csv").toString(), "--compression", "ZSTD"},
            {"info", in, "-O", "aedat4.lanes=99"},
            {"info", in, "-O", "foo=bar"},
            {"info", in, "-O", "noequals"},
        };
        for (String[] c : calls) {
            Out r = cli(c);
            assertEquals(2, r.code(), String.join(" ", c) + ": " + r.err());
            assertFalse(r.err().contains("Exception"), r.err());
        }
    }

    @Test
    void anEcdFolderIsNotWrittenIntoAFolderThatHoldsFiles(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) throws Exception {
        java.nio.file.Path out = tmp.resolve("ecd");
        java.nio.file.Files.createDirectories(out);
        java.nio.file.Files.writeString(out.resolve("calib.txt"), "1 2 3 4\n");
        Out r = cli("convert", "test-data/default.aedat4", out.toString(), "--format", "ECD");
        assertEquals(1, r.code());
        assertTrue(r.err().contains("the folder is not empty"), r.err());
        assertEquals(java.util.List.of(out.resolve("calib.txt")), java.nio.file.Files.list(out).toList(), "nothing written or removed");
        Out fresh = cli("convert", "test-data/default.aedat4", tmp.resolve("fresh").toString(), "--format", "ECD");
        assertEquals(0, fresh.code(), fresh.err());
    }

    @Test
    void viewTakesFormatOptionsAndRefusesUnknownOnes() {
        Out r = cli("view", "test-data/default.aedat4", "-O", "aedat4.bogus=1", "--play-to-end");
        assertNotEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("aedat4.bogus") && r.err().contains("aedat4.lanes"), r.err());
    }

    @Test
    void badSettingIsOneLine() {
        Out r = cli("run", "--input", "pom.xml", "--chain", "refractory", "--set", "refractory.periodUs=-1", "--out", "target/cli-bad");
        assertNotEquals(0, r.code());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains("refractory.periodUs"), r.err());
    }

    @Test
    void repeatedKindsGoToOneFolderPerStageWithRecordingTimestamps(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) throws Exception {
        java.nio.file.Path rec = java.nio.file.Path.of("test-data/default.aedat4");
        Out r = cli("run", "--input", rec.toString(), "--chain", "every-other,every-other", "--set", "every-other-2.every=3",
                "--out", tmp.toString());
        assertEquals(0, r.code(), r.err());
        java.nio.file.Path a = tmp.resolve("every-other/counts.csv");
        java.nio.file.Path b = tmp.resolve("every-other-2/counts.csv");
        assertTrue(java.nio.file.Files.isRegularFile(a) && java.nio.file.Files.isRegularFile(b), "one folder per stage");
        assertFalse(java.nio.file.Files.exists(tmp.resolve("counts.csv")));
        java.util.List<String> rows = java.nio.file.Files.readAllLines(a);
        assertEquals("t_us,seen", rows.get(0));
        // the first stage passes every 2nd event of the recording: its first result is the 2nd event's own time
        long t2;
        try (io.aerkit.io.RecordingReader rd = io.aerkit.io.Formats.open(rec)) {
            io.aerkit.event.Batch batch = new io.aerkit.event.Batch();
            rd.read(batch);
            t2 = batch.events().t(1);
        }
        assertEquals(t2 + ",2", rows.get(1), "results carry the recording's own timestamps");
        long n = (Long) ((java.util.Map<?, ?>) io.aerkit.io.Json.parse(java.nio.file.Files.readString(tmp.resolve("summary.json")))).get("events");
        assertEquals(n / 2 + 1, rows.size(), "one row per passed event plus the header");
        assertEquals(n / 2 / 3 + 1, java.nio.file.Files.readAllLines(b).size());
    }

    @Test
    void convertReportsWhatTheTargetFormatCannotHold(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) {
        java.nio.file.Path real = java.nio.file.Path.of("../shared/data/real/aestream_davis.aedat4");
        org.junit.jupiter.api.Assumptions.assumeTrue(java.nio.file.Files.exists(real), "skipped: ../shared/data is absent");
        Out r = cli("convert", real.toString(), tmp.resolve("ecd").toString(), "--format", "ECD");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("15 triggers") && r.out().contains("ECD cannot hold") && r.out().contains("triggers=15"), r.out());
    }

    @Test
    void unknownOptionIsUsageError() {
        Out r = cli("run", "--bogus");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--bogus"), r.err());
    }

    /** An unknown filter, parameter or scene, or a value out of range: exit 2 with the library's message, one line. */
    @Test
    void unknownFiltersParametersAndScenesAreBadUsage(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp) {
        String out = tmp.resolve("out").toString();
        String rec = tmp.resolve("x.aedat4").toString();
        String scenes = "(known: rotating-bar, translating-bars, rotating-star, marker, independent-object, scattered-blobs, camera-rotation, stop-and-go-square, flicker-bars)";
        String[][] calls = {
            {"run", "--chain", "nosuch", "--out", out},
            {"aerkit run: no filter named 'nosuch' (known: "},
            {"run", "--set", "elised.bufferSize=-5", "--out", out},
            {"aerkit run: elised.bufferSize: invalid value '-5', allowed 16..4000000 events"},
            {"run", "--set", "elised.nosuch=1", "--out", out},
            {"aerkit run: elised has no parameter 'nosuch' (known: bufferSize, "},
            {"run", "--chain", "refractory", "--set", "elised.bufferSize=100", "--out", out},
            {"aerkit run: setting 'elised.bufferSize=100': no filter 'elised' in the chain (refractory)"},
            {"simulate", "nosuch", "--out", rec},
            {"aerkit simulate: unknown scene 'nosuch' " + scenes},
            {"simulate", "rotating-bar", "--out", rec, "--set", "speedDegPerS=abc"},
            {"aerkit simulate: rotating-bar.speedDegPerS: invalid value 'abc', allowed -20000..20000 °/s"},
            {"bench", "filter", "nosuch"},
            {"aerkit filter: no filter named 'nosuch' (known: "},
            {"bench", "simulate", "nosuch"},
            {"aerkit simulate: unknown scene 'nosuch' " + scenes},
            {"view", "test-data/default.aedat4", "--chain", "nosuch", "--play-to-end"},
            {"aerkit view: no filter named 'nosuch' (known: "},
        };
        for (int i = 0; i < calls.length; i += 2) {
            Out r = cli(calls[i]);
            String what = String.join(" ", calls[i]) + ": " + r.err();
            assertEquals(2, r.code(), what);
            assertEquals(1, r.err().strip().lines().count(), what);
            assertTrue(r.err().startsWith(calls[i + 1][0]), what);
        }
        assertFalse(java.nio.file.Files.exists(tmp.resolve("out")), "nothing written");
        assertFalse(java.nio.file.Files.exists(tmp.resolve("x.aedat4")), "nothing written");
    }
}
