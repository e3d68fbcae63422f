package io.aerkit.io.aedat4;

import java.io.IOException;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The interop tests' precondition: python3 imports dv_processing (.ci/run installs it). */
public final class DvProcessing {
    private DvProcessing() { }

    /** Skips the calling test (class) with a clear reason when python3 cannot import dv_processing. */
    public static void assumeInstalled() throws InterruptedException {
        boolean ok;
        try {
            Process p = new ProcessBuilder("python3", "-c", "import dv_processing").redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            ok = p.waitFor(60, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            ok = false;
        }
        assumeTrue(ok, "skipped: python3 cannot import dv_processing (pip install dv-processing)");
    }
}
