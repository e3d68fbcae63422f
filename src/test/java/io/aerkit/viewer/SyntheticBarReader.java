package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.ReadOptions;

import java.nio.file.Path;
import java.util.SplittableRandom;

/**
 * A test source: a bar rotating about the sensor centre at {@code revPerSecond}, emitting ON events
 * on its leading edge and OFF on its trailing edge at {@code eventsPerSecond}, for
 * {@code durationUs}. Seeded, so every run produces the same events. Stands in for generator
 * recordings until the simulator branch provides files.
 */
final class SyntheticBarReader extends AbstractRecordingReader {
    private static final long CHUNK_US = 1000;
    private final SensorGeometry geometry;
    private final double eventsPerSecond;
    private final double revPerSecond;
    private final long durationUs;
    private final SplittableRandom random = new SplittableRandom(42);
    private long t;

    SyntheticBarReader(Path path, ReadOptions options, SensorGeometry g, double eventsPerSecond, double revPerSecond, long durationUs) {
        super(path, options);
        this.geometry = g;
        this.eventsPerSecond = eventsPerSecond;
        this.revPerSecond = revPerSecond;
        this.durationUs = durationUs;
    }

    /** Bar angle (radians) at time {@code us}. */
    double angleAt(long us) { return 2 * Math.PI * revPerSecond * us / 1e6; }

    /** Half the bar length in pixels. */
    double halfLength() { return 0.4 * Math.min(geometry.width(), geometry.height()); }

    @Override public String format() { return "SYNTHETIC"; }
    @Override public SensorGeometry geometry() { return geometry; }

    @Override
    protected boolean decodeNext(Batch chunk) {
        if (t >= durationUs) return false;
        int n = (int) Math.round(eventsPerSecond * CHUNK_US / 1e6);
        EventPacket ev = chunk.events();
        double cx = geometry.width() / 2.0;
        double cy = geometry.height() / 2.0;
        double half = halfLength();
        for (int i = 0; i < n; i++) {
            long ti = t + (long) i * CHUNK_US / n;
            double a = angleAt(ti);
            double s = (random.nextDouble() * 2 - 1) * half;
            boolean on = random.nextBoolean();
            double side = on ? 1.0 : -1.0;
            double x = cx + s * Math.cos(a) - side * Math.sin(a);
            double y = cy + s * Math.sin(a) + side * Math.cos(a);
            ev.add(ti, (int) Math.floor(x), (int) Math.floor(y), on);
        }
        t += CHUNK_US;
        return true;
    }

    @Override
    public void close() { }
}
