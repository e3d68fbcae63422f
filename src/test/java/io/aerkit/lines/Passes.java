package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterRegistry;

import java.nio.file.Path;

/**
 * Runs a filter over a recording held in memory N times, as the filter bench does, and prints
 * nothing else: for counting instructions per event under valgrind (docs/performance.md, ELiSeD),
 * where timing means nothing. Usage: {@code Passes FILTER FILE N [param=value ...]}.
 */
final class Passes {
    public static void main(String[] a) throws Exception {
        EventFilter f = FilterRegistry.discover().create(a[0]);
        for (int i = 3; i < a.length; i++) {
            String[] kv = a[i].split("=", 2);
            f.parameters().set(kv[0], kv[1]);
        }
        EventPacket all = new EventPacket(1 << 20);
        SensorGeometry g;
        try (RecordingReader r = Formats.open(Path.of(a[1]))) {
            g = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        }
        f.initialize(g);
        int passes = Integer.parseInt(a[2]);
        for (int rep = 0; rep < passes; rep++) {
            f.reset();
            for (int i = 0; i < all.size(); i += 65536) f.filterPacket(all.slice(i, Math.min(all.size(), i + 65536)));
        }
        System.out.println(all.size() + " events x " + passes + " passes");
    }
}
