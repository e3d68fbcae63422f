package io.aerkit.io.aedat3;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.aedat4.Aedat4Reader;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The content of real and conformance AEDAT4 files, encoded byte by byte into AEDAT 3.1 (tsOverflow
 * near 790,000 for Unix-µs time, wraps at every 2³¹ µs), must read back equal to the AEDAT4 reading.
 */
class Aedat3VersusAedat4Test {
    static final Path DATA = Path.of("../shared/data");
    @TempDir Path dir;

    static Batch all(RecordingReader r) throws IOException {
        Batch acc = new Batch();
        Batch b = new Batch();
        while (r.read(b)) {
            acc.events().addAll(b.events());
            acc.frames().addAll(b.frames());
            acc.imu().addAll(b.imu());
            acc.triggers().addAll(b.triggers());
        }
        return acc;
    }

    @ParameterizedTest
    @ValueSource(strings = {"real/aestream_davis.aedat4", "conformance/dvp_synth_davis346_lz4.aedat4"})
    void sameContentAsTheAedat4Reader(String file) throws IOException {
        assumeTrue(Files.isDirectory(DATA), "skipped: ../shared/data is absent");
        Batch a4;
        try (Aedat4Reader r = new Aedat4Reader(DATA.resolve(file), ReadOptions.byCount(1 << 16))) {
            a4 = all(r);
        }
        for (int i = 0; i < a4.triggers().size(); i++) {
            assumeTrue(a4.triggers().type(i) != 0, "a TIMESTAMP_RESET would restart 3.1 time");
        }
        compare(a4);
        compare(shiftedAcrossAnEpoch(a4));
    }

    /** The same content moved in time so that an overflow epoch (2³¹ µs) ends in its middle. */
    static Batch shiftedAcrossAnEpoch(Batch a) {
        long mid = a.events().t(a.events().size() / 2);
        for (Frame f : a.frames()) if (f.exposureStartUs() <= mid && mid <= f.exposureEndUs()) mid = f.exposureEndUs() + 1;
        long shift = (((mid >>> 31) + 1) << 31) - mid;
        Batch s = new Batch();
        for (int i = 0; i < a.events().size(); i++) s.events().add(a.events().t(i) + shift, a.events().x(i), a.events().y(i), a.events().on(i));
        for (int i = 0; i < a.triggers().size(); i++) s.triggers().add(a.triggers().t(i) + shift, a.triggers().type(i));
        for (int i = 0; i < a.imu().size(); i++) {
            var m = a.imu();
            s.imu().add(m.t(i) + shift, m.ax(i), m.ay(i), m.az(i), m.gx(i), m.gy(i), m.gz(i), m.temperature(i));
        }
        for (Frame f : a.frames()) {
            s.frames().add(Frame.of8Bit(f.exposureStartUs() + shift, f.exposureEndUs() + shift, f.width(), f.height(), 1, 0, 0, f.data8()));
        }
        assertTrue(s.events().firstTimestamp() >>> 31 < s.events().lastTimestamp() >>> 31);
        return s;
    }

    private void compare(Batch a4) throws IOException {
        Path f = new Aedat3Builder("DAVIS346B").fromBatch(a4, 4000).save(dir.resolve("c.aedat"));
        try (Aedat3Reader r = new Aedat3Reader(f, ReadOptions.byCount(3000))) {
            assertEquals(346, r.geometry().width());
            Batch a3 = all(r);
            assertTrue(a4.events().contentEquals(a3.events()), a4.events() + " vs " + a3.events());
            assertTrue(a4.triggers().contentEquals(a3.triggers()));
            assertTrue(a4.imu().size() > 0);
            for (int i = 0; i < a4.imu().size(); i++) {
                assertEquals(a4.imu().t(i), a3.imu().t(i));
                assertEquals(a4.imu().ax(i), a3.imu().ax(i));
                assertEquals(a4.imu().gz(i), a3.imu().gz(i));
                assertEquals(a4.imu().temperature(i), a3.imu().temperature(i));
            }
            assertEquals(a4.frames().size(), a3.frames().size());
            for (int i = 0; i < a4.frames().size(); i++) {
                Frame x = a4.frames().get(i), y = a3.frames().get(i);
                assertEquals(x.exposureStartUs(), y.exposureStartUs());
                assertEquals(x.exposureEndUs(), y.exposureEndUs());
                for (int py = 0; py < x.height(); py++) for (int px = 0; px < x.width(); px++) {
                    assertEquals(x.sample(px, py, 0), y.sample(px, py, 0) >> 8);
                }
            }
            assertEquals(0, r.dropped().total(), r.dropped().toString());
        }
    }
}
