package io.aerkit.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** {@code aerkit run --chain-file}: the chain, flags and values from the file, then --set; and {@code view} argument errors. */
class ChainFileCliTest {
    private static final Path REAL = Path.of("../shared/data/real/dvs128_tmpdiff_2007_aedat1.dat");

    @Test
    void runUsesTheChainFileThenSet(@TempDir Path dir) throws Exception {
        assumeTrue(Files.isRegularFile(REAL), "skipped: ../shared/data is absent");
        Path chain = dir.resolve("chain.txt");
        Files.writeString(chain, "# test\n[refractory]\nenabled = true\nperiodUs = 5000\n\n[polarity]\nenabled = false\n");
        Path out = dir.resolve("out");
        CliTest.Out r = CliTest.cli("run", "-i", REAL.toString(), "--chain-file", chain.toString(), "--set", "refractory.periodUs=7000",
                "-o", out.toString());
        assertEquals(0, r.code(), r.err());
        String summary = Files.readString(out.resolve("summary.json"));
        assertTrue(summary.contains("\"periodUs\": \"7000\"") || summary.contains("\"periodUs\":\"7000\""), summary);
        assertTrue(summary.matches("(?s).*\"label\": ?\"polarity\",\\s*\"enabled\": ?false.*"), summary);
        // the input's events all reach refractory: 121,270 records in the manifest
        assertTrue(summary.matches("(?s).*\"label\": ?\"refractory\",\\s*\"enabled\": ?true,\\s*\"events_in\": ?121270.*"), summary);
    }

    @Test
    void badChainFileIsOneLineNamingFileAndLine(@TempDir Path dir) throws Exception {
        assumeTrue(Files.isRegularFile(REAL), "skipped: ../shared/data is absent");
        Path chain = dir.resolve("bad.txt");
        Files.writeString(chain, "[refractory]\nperiodUs = soon\n");
        CliTest.Out r = CliTest.cli("run", "-i", REAL.toString(), "--chain-file", chain.toString(), "-o", dir.resolve("o").toString());
        assertEquals(1, r.code());
        assertTrue(r.err().contains(chain + ", line 2: ") && r.err().contains("periodUs"), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
    }

    @Test
    void viewRejectsBadArgumentsBeforeOpeningAWindow() {
        CliTest.Out r = CliTest.cli("view", "--screenshot", "x.png");
        assertEquals(2, r.code(), "a usage error");
        assertTrue(r.err().contains("need a FILE"), r.err());
        r = CliTest.cli("view", "x.aedat4", "--chain", "a", "--chain-file", "c.txt");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("not both"), r.err());
        r = CliTest.cli("view", "no/such/file.aedat4");
        assertEquals(1, r.code());
        assertTrue(r.err().contains("no/such/file.aedat4: no such file"), r.err());
    }
}
