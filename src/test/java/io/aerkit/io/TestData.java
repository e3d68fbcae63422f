package io.aerkit.io;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import net.jqwik.api.lifecycle.LifecycleContext;
import net.jqwik.api.lifecycle.SkipExecutionHook;
import org.junit.jupiter.api.Assumptions;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Access to ../shared/data for reader tests, and whole-file summaries. */
public final class TestData {
    public static final Path ROOT = Path.of("..", "shared", "data");

    private TestData() { }

    /** The file under ../shared/data, or a skipped test when the data is absent. */
    public static Path file(String relative) {
        Assumptions.assumeTrue(Files.isDirectory(ROOT), "skipped: ../shared/data is absent");
        Path p = ROOT.resolve(relative);
        Assumptions.assumeTrue(Files.exists(p), "skipped: " + p + " is absent");
        return p;
    }

    /** Count, ON count, first/last time and coordinate maxima of everything a reader returns. */
    public record Summary(long events, long on, long tFirst, long tLast, int xMax, int yMax, long triggers) { }

    public static Summary summarize(RecordingReader r) throws IOException {
        Batch b = new Batch();
        long n = 0, on = 0, first = Long.MIN_VALUE, last = Long.MIN_VALUE, trig = 0;
        int xMax = -1, yMax = -1;
        while (r.read(b)) {
            EventPacket e = b.events();
            if (!e.isEmpty()) {
                if (first == Long.MIN_VALUE) first = e.firstTimestamp();
                last = e.lastTimestamp();
            }
            n += e.size();
            on += e.countOn();
            for (int i = 0; i < e.size(); i++) {
                xMax = Math.max(xMax, e.x(i));
                yMax = Math.max(yMax, e.y(i));
            }
            trig += b.triggers().size();
        }
        return new Summary(n, on, first, last, xMax, yMax, trig);
    }

    /**
     * SHA-256 (hex) of events packed little-endian as (t int64 µs, x int16, y int16, p uint8, 1 =
     * ON) in stream order, {@code tOffsetUs} added to each time: the digest of faery's 20k manifest
     * and of conformance/datasets/manifest.json.
     */
    public static String packedSha256(EventPacket e, long tOffsetUs) {
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(13 * e.size()).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < e.size(); i++) {
            b.putLong(e.t(i) + tOffsetUs).putShort((short) e.x(i)).putShort((short) e.y(i)).put((byte) (e.on(i) ? 1 : 0));
        }
        try {
            return java.util.HexFormat.of().formatHex(java.security.MessageDigest.getInstance("SHA-256").digest(b.array()));
        } catch (java.security.NoSuchAlgorithmException x) {
            throw new AssertionError(x);
        }
    }

    /** Every event of a recording in one packet (for small files). */
    public static EventPacket readAll(RecordingReader r) throws IOException {
        EventPacket all = new EventPacket();
        Batch b = new Batch();
        while (r.read(b)) all.addAll(b.events());
        return all;
    }

    /**
     * jqwik's way to skip a property (not each of its tries, which jqwik would count as
     * rejections) when ../shared/data is absent, with the reason reported as JUnit's assumptions
     * report theirs: {@code @AddLifecycleHook(TestData.SkipWithoutSharedData.class)}.
     */
    public static final class SkipWithoutSharedData implements SkipExecutionHook {
        @Override
        public SkipResult shouldBeSkipped(LifecycleContext context) {
            return Files.isDirectory(ROOT) ? SkipResult.doNotSkip() : SkipResult.skip("skipped: ../shared/data is absent");
        }
    }
}
