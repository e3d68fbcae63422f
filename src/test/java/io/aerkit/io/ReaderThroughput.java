package io.aerkit.io;

import io.aerkit.event.Batch;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;

/**
 * Stand-in for {@code aerkit bench read FILE} until that command is merged: decodes whole files
 * with the default read options, 3 warm-up runs, then prints the median of 7 runs (wall clock, and
 * the reading thread's CPU time, which is steadier when other processes share the 2 cores). Not a test; run
 * with {@code java -cp target/classes:target/test-classes io.aerkit.io.ReaderThroughput FILE...}.
 */
public final class ReaderThroughput {
    private ReaderThroughput() { }

    public static void main(String[] args) throws Exception {
        for (String f : args) {
            Path p = Path.of(f);
            double[] s = new double[7];
            double[] cpu = new double[7];
            java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
            long events = 0;
            for (int run = -3; run < s.length; run++) {
                long start = System.nanoTime();
                long cpuStart = mx.getCurrentThreadCpuTime();
                events = 0;
                try (RecordingReader r = Formats.open(p)) {
                    Batch b = new Batch();
                    while (r.read(b)) events += b.events().size();
                }
                if (run >= 0) {
                    s[run] = (System.nanoTime() - start) / 1e9;
                    cpu[run] = (mx.getCurrentThreadCpuTime() - cpuStart) / 1e9;
                }
            }
            Arrays.sort(s);
            Arrays.sort(cpu);
            System.out.printf(Locale.ROOT, "%s: %,d events, median %.4f s = %.1f M events/s (thread CPU time: %.1f M events/s)%n",
                    f, events, s[3], events / s[3] / 1e6, events / cpu[3] / 1e6);
        }
    }
}
