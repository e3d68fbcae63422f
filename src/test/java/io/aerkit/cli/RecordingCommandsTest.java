package io.aerkit.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** {@code aerkit info}, {@code convert} and {@code bench read} on a real AEDAT 4.0 recording. */
class RecordingCommandsTest {
    static final Path DAVIS = Path.of("..", "shared", "data", "real", "aestream_davis.aedat4");
    @TempDir Path tmp;

    record Run(int code, String out, String err) { }

    static Run run(String... args) {
        StringWriter o = new StringWriter();
        StringWriter e = new StringWriter();
        int code = Main.execute(args, new PrintWriter(o), new PrintWriter(e));
        return new Run(code, o.toString(), e.toString());
    }

    static final String DAVIS_JSON = "{\"format\":\"AEDAT4.0\",\"camera\":\"DAVIS346_00000104\",\"width\":346,\"height\":260,"
            + "\"events\":117667,\"on_events\":72363,\"frames\":3,\"imu\":130,\"triggers\":15,"
            + "\"t_first_us\":1633953690975950,\"t_last_us\":1633953691105949,\"dropped\":{}}";

    @Test
    void infoJsonIsExactlyOneObjectWithTheManifestValues() {
        assumeTrue(Files.exists(DAVIS), "skipped: ../shared/data is absent");
        Run r = run("info", DAVIS.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        assertEquals(DAVIS_JSON, r.out().trim());
        Run text = run("info", DAVIS.toString());
        assertEquals(0, text.code(), text.err());
        assertTrue(text.out().contains("events:    117,667 (72,363 ON, 45,304 OFF)"), text.out());
    }

    @Test
    void convertToEveryCompressionKeepsTheContent() {
        assumeTrue(Files.exists(DAVIS), "skipped: ../shared/data is absent");
        for (String c : ConvertCommand.COMPRESSIONS) {
            Path out = tmp.resolve("c_" + c + ".aedat4");
            Run r = run("convert", DAVIS.toString(), out.toString(), "--compression", c);
            assertEquals(0, r.code(), r.err());
            Run info = run("info", out.toString(), "--json");
            assertEquals(DAVIS_JSON, info.out().trim(), c);
        }
        Path named = tmp.resolve("noext.bin");
        assertEquals(0, run("convert", DAVIS.toString(), named.toString(), "--format", "AEDAT4.0").code());
        assertEquals(DAVIS_JSON, run("info", named.toString(), "--json").out().trim());
    }

    @Test
    void convertRejectsBadOptions() {
        assumeTrue(Files.exists(DAVIS), "skipped: ../shared/data is absent");
        Run bad = run("convert", DAVIS.toString(), tmp.resolve("x.aedat4").toString(), "--compression", "GZIP");
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("--compression must be one of NONE, LZ4, LZ4_HIGH, ZSTD, ZSTD_HIGH"), bad.err());
        Run noext = run("convert", DAVIS.toString(), tmp.resolve("x.unknown").toString());
        assertEquals(2, noext.code());
        assertTrue(noext.err().contains("cannot tell the output format"), noext.err());
    }

    @Test
    void infoOnADamagedFileSummarisesThenFails() throws Exception {
        assumeTrue(Files.exists(DAVIS), "skipped: ../shared/data is absent");
        byte[] b = Files.readAllBytes(DAVIS);
        Path cut = tmp.resolve("cut.aedat4");
        Files.write(cut, java.util.Arrays.copyOf(b, b.length / 2));
        Run r = run("info", cut.toString(), "--json");
        assertEquals(1, r.code());
        assertTrue(r.out().startsWith("{\"format\":\"AEDAT4.0\""), r.out());
        assertTrue(r.err().contains(cut + ": byte ") && r.err().contains("truncated file?"), r.err());
    }

    @Test
    void benchReadPrintsTheFourKeys() {
        assumeTrue(Files.exists(DAVIS), "skipped: ../shared/data is absent");
        Run r = run("bench", "read", DAVIS.toString(), "--json", "--warmup", "0", "--warmup-seconds", "0", "--runs", "1");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().trim().matches("\\{\"file\":\"[^\"]+\",\"events\":117667,\"seconds\":[0-9.e-]+,\"mev_per_s\":[0-9.e-]+}"), r.out());
        Run best = run("bench", "read", DAVIS.toString(), "--json", "--best", "--warmup", "0", "--warmup-seconds", "0", "--runs", "2");
        assertEquals(0, best.code(), best.err());
        assertTrue(best.out().trim().matches("\\{\"file\":\"[^\"]+\",\"events\":117667,\"seconds\":[0-9.e-]+,\"mev_per_s\":[0-9.e-]+,\"best_mev_per_s\":[0-9.e-]+}"), best.out());
    }
}
