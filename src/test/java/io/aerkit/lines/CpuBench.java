package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterRegistry;

import java.lang.management.ManagementFactory;
import java.nio.file.Path;

/**
 * Throughput by thread CPU time as well as wall time (the shared machine is often overloaded).
 * Usage: {@code CpuBench FILTER FILE [param=value ...]}; {@code -Dpasses=N} (default 8) sets the
 * number of passes, e.g. many for counting instructions under valgrind (docs/performance.md,
 * ELiSeD, sixth look), where the timings mean nothing.
 */
final class CpuBench {
    public static void main(String[] a) throws Exception {
        EventFilter f = FilterRegistry.discover().create(a[0]);
        for (int i = 2; i < a.length; i++) {
            String[] kv = a[i].split("=");
            f.parameters().set(kv[0], kv[1]);
        }
        EventPacket all = new EventPacket(1 << 20);
        io.aerkit.event.SensorGeometry g;
        try (RecordingReader r = Formats.open(Path.of(a[1]))) {
            g = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        }
        f.initialize(g);
        var mx = ManagementFactory.getThreadMXBean();
        int passes = Integer.getInteger("passes", 8);
        for (int rep = 0; rep < passes; rep++) {
            f.reset();
            long w0 = System.nanoTime(), c0 = mx.getCurrentThreadCpuTime();
            for (int i = 0; i < all.size(); i += 65536) f.filterPacket(all.slice(i, Math.min(all.size(), i + 65536)));
            long w = System.nanoTime() - w0, c = mx.getCurrentThreadCpuTime() - c0;
            System.out.printf("%s: %.2f M ev/s wall, %.2f M ev/s cpu%n", a[0], all.size() / (w / 1e3), all.size() / (c / 1e3));
        }
    }
}
