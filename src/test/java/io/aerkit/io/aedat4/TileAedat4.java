package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.nio.file.Path;

/**
 * Makes AEDAT 4.0 benchmark inputs: the events of a recording repeated {@code N} times, each copy
 * shifted to follow the previous one in time, written by aerkit in packets of 4096 events.
 * Not a test; {@code java -cp target/aerkit-all.jar:target/test-classes
 * io.aerkit.io.aedat4.TileAedat4 IN N COMPRESSION OUT [COMPRESSION OUT ...]}.
 */
public final class TileAedat4 {
    private TileAedat4() { }

    public static void main(String[] a) throws Exception {
        EventPacket all = new EventPacket(1 << 17);
        SensorGeometry g;
        try (RecordingReader r = Formats.open(Path.of(a[0]))) {
            g = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        }
        int times = Integer.parseInt(a[1]);
        long span = all.lastTimestamp() - all.firstTimestamp() + 1;
        for (int k = 2; k + 1 < a.length; k += 2) {
            try (RecordingWriter w = new Aedat4Writer(Path.of(a[k + 1]), new WriteOptions(g, a[k]))) {
                Batch b = new Batch();
                for (int copy = 0; copy < times; copy++) {
                    for (int i = 0; i < all.size(); i += 4096) {
                        b.clear();
                        for (int j = i, e = Math.min(all.size(), i + 4096); j < e; j++) {
                            b.events().add(all.t(j) + copy * span, all.x(j), all.y(j), all.on(j));
                        }
                        w.write(b);
                    }
                }
            }
        }
    }
}
