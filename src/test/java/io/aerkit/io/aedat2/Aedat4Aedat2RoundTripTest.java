package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.aedat4.Aedat4Reader;
import io.aerkit.io.aedat4.Aedat4Writer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** AEDAT 4.0 ↔ AEDAT 2.0 on the real and conformance files: events and triggers exactly. */
class Aedat4Aedat2RoundTripTest {
    static final Path DATA = Path.of("../shared/data");
    @TempDir Path dir;

    static Path data(String rel) {
        assumeTrue(Files.isDirectory(DATA), "skipped: ../shared/data is absent");
        return DATA.resolve(rel);
    }

    static Batch all(RecordingReader r) throws IOException {
        Batch acc = new Batch();
        Batch b = new Batch();
        while (r.read(b)) append(acc, b);
        return acc;
    }

    static void append(Batch acc, Batch b) {
        acc.events().addAll(b.events());
        acc.frames().addAll(b.frames());
        acc.imu().addAll(b.imu());
        acc.triggers().addAll(b.triggers());
    }

    static void copy(RecordingReader r, io.aerkit.io.RecordingWriter w) throws IOException {
        Batch b = new Batch();
        while (r.read(b)) w.write(b);
    }

    @ParameterizedTest
    @ValueSource(strings = {"real/aestream_davis.aedat4", "real/tonic_sample.aedat4", "conformance/dvp_synth_davis346_zstd.aedat4"})
    void aedat4ToAedat2KeepsEventsAndTriggersExactly(String file) throws IOException {
        Path in = data(file);
        Batch a4;
        Path out = dir.resolve("out.aedat");
        try (Aedat4Reader r = new Aedat4Reader(in, ReadOptions.byCount(10_000));
             Aedat2Writer w = new Aedat2Writer(out, WriteOptions.of(r.geometry()), Aedat2Options.DEFAULT, null)) {
            copy(r, w);
            assertEquals(0, w.skipped().get("outside_sensor"));
        }
        String camera;
        try (Aedat4Reader r = new Aedat4Reader(in, ReadOptions.byCount(10_000))) {
            a4 = all(r);
            camera = r.geometry().camera();
        }
        try (Aedat2Reader r = new Aedat2Reader(out, ReadOptions.byCount(7_000))) {
            assertEquals(camera, r.geometry().camera());
            Batch a2 = all(r);
            assertTrue(a4.events().contentEquals(a2.events()), a4.events() + " vs " + a2.events());
            assertTrue(a4.triggers().contentEquals(a2.triggers()));
            assertEquals(0, r.dropped().total(), r.dropped().toString());
            // frames and IMU in the DAVIS layout: exposure kept, pixels and IMU values quantised
            assertEquals(a4.frames().size(), a2.frames().size());
            for (int i = 0; i < a4.frames().size(); i++) {
                Frame f4 = a4.frames().get(i);
                Frame f2 = a2.frames().get(i);
                assertEquals(f4.exposureStartUs(), f2.exposureStartUs());
                assertEquals(f4.exposureEndUs(), f2.exposureEndUs());
                for (int y = 0; y < f4.height(); y += 7) for (int x = 0; x < f4.width(); x += 5) {
                    assertEquals(f4.sample(x, y, 0), f2.sample(x, y, 0) >> 8);
                }
            }
            assertEquals(a4.imu().size(), a2.imu().size());
            for (int i = 0; i < a4.imu().size(); i++) {
                assertEquals(a4.imu().t(i), a2.imu().t(i));
                assertEquals(a4.imu().az(i), a2.imu().az(i), 1 / 8192f);
                assertEquals(a4.imu().gx(i), a2.imu().gx(i), 1 / 65.5f);
            }
        }
    }

    @Test
    void aedat2ToAedat4AndBackIsLossless() throws IOException {
        Path in = data("real/dvs128_moving_dark_box_aedat2.aedat");
        Path a4 = dir.resolve("box.aedat4");
        Path back = dir.resolve("back.aedat");
        Batch orig;
        try (Aedat2Reader r = new Aedat2Reader(in, ReadOptions.byCount(1 << 16))) {
            orig = all(r);
        }
        try (Aedat2Reader r = new Aedat2Reader(in, ReadOptions.byCount(1 << 16));
             Aedat4Writer w = new Aedat4Writer(a4, new WriteOptions(r.geometry(), "LZ4"))) {
            copy(r, w);
        }
        try (Aedat4Reader r = new Aedat4Reader(a4, ReadOptions.byCount(1 << 16))) {
            Batch b = all(r);
            assertEquals(489_834, b.events().size());
            assertTrue(orig.events().contentEquals(b.events()));
        }
        try (Aedat4Reader r = new Aedat4Reader(a4, ReadOptions.byCount(1 << 16));
             Aedat2Writer w = new Aedat2Writer(back, WriteOptions.of(r.geometry()), Aedat2Options.DEFAULT, null)) {
            copy(r, w);
        }
        try (Aedat2Reader r = new Aedat2Reader(back, ReadOptions.byCount(1 << 16))) {
            assertEquals(JaerChip.DVS128, r.chip());
            assertTrue(orig.events().contentEquals(all(r).events()));
        }
    }
}
