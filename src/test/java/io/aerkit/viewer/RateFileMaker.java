package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.nio.file.Path;
import java.util.SplittableRandom;

/**
 * Writes the recording used for the viewer's playback measurement (docs/performance.md): a
 * DAVIS346 stream at a fixed event rate, half a rotating bar and half events spread uniformly
 * over the sensor, as AEDAT 4.0. Not a test: run with
 * {@code java -cp target/test-classes:target/aerkit-all.jar io.aerkit.viewer.RateFileMaker OUT RATE SECONDS [COMPRESSION]}.
 */
public final class RateFileMaker {
    private RateFileMaker() { }

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args[0]);
        double rate = Double.parseDouble(args[1]);
        long durationUs = Math.round(Double.parseDouble(args[2]) * 1e6);
        String compression = args.length > 3 ? args[3] : "LZ4";
        SensorGeometry g = SensorGeometry.DAVIS346;
        SyntheticBarReader bar = new SyntheticBarReader(out, ReadOptions.byCount(1 << 16), g, rate / 2, 0.5, durationUs);
        SplittableRandom random = new SplittableRandom(7);
        Batch in = new Batch();
        Batch mixed = new Batch();
        try (RecordingWriter w = Formats.forOutput(out).openWriter(out, new WriteOptions(g, compression))) {
            while (bar.read(in)) {
                EventPacket e = in.events();
                EventPacket m = mixed.events();
                mixed.clear();
                // after each bar event, one uniform event at the same time keeps the stream sorted
                for (int i = 0; i < e.size(); i++) {
                    m.add(e.t(i), e.x(i), e.y(i), e.on(i));
                    m.add(e.t(i), random.nextInt(g.width()), random.nextInt(g.height()), random.nextBoolean());
                }
                w.write(mixed);
            }
        }
    }
}
