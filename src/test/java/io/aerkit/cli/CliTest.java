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
    void badSettingIsOneLine() {
        Out r = cli("run", "--input", "pom.xml", "--chain", "refractory", "--set", "refractory.periodUs=-1", "--out", "target/cli-bad");
        assertNotEquals(0, r.code());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains("refractory.periodUs"), r.err());
    }

    @Test
    void unknownOptionIsUsageError() {
        Out r = cli("run", "--bogus");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--bogus"), r.err());
    }
}
