package io.aerkit.io.aedat4;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The AEDAT 4.0 files of shared/data against the values of shared/data/MANIFEST.md. */
class Aedat4ConformanceTest {
    static Path file(String rel) {
        assumeTrue(Recorded.dataPresent(), "skipped: ../shared/data is absent");
        return Recorded.DATA.resolve(rel);
    }

    static void check(Recorded r, String camera, int w, int h, int events, int on, long tFirst, long tLast,
                      int frames, int imu, int triggers) {
        assertEquals("AEDAT4.0", r.format());
        assertEquals(camera, r.geometry().camera());
        assertEquals(w, r.geometry().width());
        assertEquals(h, r.geometry().height());
        assertEquals(events, r.events().size());
        assertEquals(on, r.events().countOn());
        assertEquals(tFirst, r.events().firstTimestamp());
        assertEquals(tLast, r.events().lastTimestamp());
        assertEquals(frames, r.frames().size());
        assertEquals(imu, r.imu().size());
        assertEquals(triggers, r.triggers().size());
        assertEquals(0, r.dropped().values().stream().mapToLong(Long::longValue).sum(), () -> "dropped " + r.dropped());
    }

    @Test
    void aestreamDavis() throws IOException {
        Recorded r = Recorded.read(file("real/aestream_davis.aedat4"));
        check(r, "DAVIS346_00000104", 346, 260, 117667, 72363, 1633953690975950L, 1633953691105949L, 3, 130, 15);
        for (int i = 0; i < r.triggers().size(); i++) {
            int t = r.triggers().type(i);
            assertEquals(true, t >= 6 && t <= 9, "trigger type " + t);
        }
    }

    @Test
    void tonicSample() throws IOException {
        Recorded r = Recorded.read(file("real/tonic_sample.aedat4"));
        check(r, "DVXplorer_DXB00010", 320, 240, 111954, 55023, 1605537493718345L, 1605537494308262L, 0, 475, 0);
    }

    @ParameterizedTest
    @ValueSource(strings = {"none", "lz4", "lz4_high", "zstd", "zstd_high"})
    void dvpSynthAllCompressionsIdentical(String c) throws IOException {
        Recorded ref = Recorded.read(file("conformance/dvp_synth_davis346_none.aedat4"));
        assertEquals(5000, ref.events().size());
        assertEquals(5, ref.frames().size());
        assertEquals(15, ref.imu().size());
        assertEquals(5, ref.triggers().size());
        assertEquals(346, ref.geometry().width());
        assertEquals(260, ref.geometry().height());
        assertEquals(true, ref.events().firstTimestamp() >= 1700000000000000L);
        Recorded r = Recorded.read(file("conformance/dvp_synth_davis346_" + c + ".aedat4"));
        ref.assertSameContent(r);
    }

    @ParameterizedTest
    @ValueSource(strings = {"none", "lz4", "zstd"})
    void faery20kMatchesManifest(String c) throws Exception {
        Recorded r = Recorded.read(file("conformance/faery_davis346_20k_" + c + ".aedat4"));
        assertEquals(20000, r.events().size());
        assertEquals(12123, r.events().countOn());
        int[][] first = {{218, 15, 1}, {306, 76, 1}, {178, 73, 0}};
        long[] firstT = {1633953690975950L, 1633953690975950L, 1633953690975954L};
        for (int i = 0; i < 3; i++) {
            assertEquals(firstT[i], r.events().t(i));
            assertEquals(first[i][0], r.events().x(i));
            assertEquals(first[i][1], r.events().y(i));
            assertEquals(first[i][2] == 1, r.events().on(i));
        }
        int n = r.events().size() - 1;
        assertEquals(1633953690995151L, r.events().t(n));
        assertEquals(176, r.events().x(n));
        assertEquals(102, r.events().y(n));
        assertEquals(false, r.events().on(n));
        String sha = io.aerkit.io.TestData.packedSha256(r.events(), 0);
        String manifest = Files.readString(file("conformance/faery_davis346_20k_manifest.json"));
        assertEquals(true, manifest.contains("\"sha256_t_x_y_on_packed_le\": \"" + sha + "\""), "SHA-256 " + sha);
        assertEquals("ff4aecfa6bf1739380345ab48f3f923247e1e2f5c0eeab93681c39393c215daa", sha);
    }
}
