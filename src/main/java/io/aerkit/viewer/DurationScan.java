package io.aerkit.viewer;

import io.aerkit.event.Batch;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Path;
import java.util.function.BooleanSupplier;
import java.util.function.LongConsumer;

/**
 * Finds a recording's last timestamp with a reader of its own, for the timeline. It reads only
 * while playback does not need the CPU: on a two-core machine a second decoder would otherwise
 * take the core the prefetch thread needs, and Java thread priorities mean nothing on Linux, so
 * it backs off by hand. Until it is done the timeline grows with playback.
 */
final class DurationScan {
    private DurationScan() { }

    /**
     * Starts the scan on a daemon thread. {@code current} says whether the file is still the one
     * open (else the scan stops), {@code busy} whether to wait; {@code done} receives the last
     * timestamp (µs) unless the file was closed meanwhile.
     */
    static void start(Opener opener, Path file, BooleanSupplier current, BooleanSupplier busy, LongConsumer done) {
        Thread t = new Thread(() -> {
            long last = Long.MIN_VALUE;
            try (RecordingReader r = opener.open(file, ReadOptions.byCount(1 << 18))) {
                Batch b = new Batch();
                while (current.getAsBoolean() && r.read(b)) {
                    last = Math.max(last, b.lastTimestamp());
                    while (current.getAsBoolean() && busy.getAsBoolean()) Thread.sleep(50);
                }
            } catch (IOException | RuntimeException e) {
                // the playback reader reports damage; the timeline then ends at the last good data
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            if (current.getAsBoolean() && last != Long.MIN_VALUE) done.accept(last);
        }, "aerkit-duration-scan");
        t.setDaemon(true);
        t.start();
    }
}
