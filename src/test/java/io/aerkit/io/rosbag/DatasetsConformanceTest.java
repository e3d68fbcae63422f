package io.aerkit.io.rosbag;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.aerkit.io.aedat4.Recorded;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The files of ../shared/data/conformance/datasets against datasets/manifest.json (the SHA-256 over
 * the packed events, counts, time range, camera info) and against the source they were made from,
 * real/aestream_davis.aedat4: the same 3 frames, and the same 130 IMU samples once converted back
 * from rad/s and m/s² (g = 9.81) to °/s and g.
 */
class DatasetsConformanceTest {
    /** Everything one reader returns, kept whole (the files are small). */
    record Content(EventPacket events, List<Frame> frames, ImuPacket imu) {
        static Content of(Recorded r) { return new Content(r.events(), r.frames(), r.imu()); }
    }

    static Content readAll(Path p) throws IOException { return Content.of(Recorded.read(p)); }

    static JsonNode manifest() throws IOException {
        return new ObjectMapper().readTree(TestData.file("conformance/datasets/manifest.json").toFile());
    }

    @ParameterizedTest
    @CsvSource({
        // file, format, whether the layout carries frames, IMU and camera info (DSEC's has only events)
        "rosbag1_davis346_none.bag, ROSBAG1, true",
        "rosbag1_davis346_bz2.bag, ROSBAG1, true",
        "rosbag1_davis346_lz4.bag, ROSBAG1, true",
        "rosbag2_davis346_sqlite3, ROSBAG2, true",
        "rosbag2_davis346_mcap, ROSBAG2, true",
        "rosbag2_davis346_sqlite3/rosbag2_davis346_sqlite3.db3, ROSBAG2, true",
        "rosbag2_davis346_mcap/rosbag2_davis346_mcap.mcap, ROSBAG2, true",
        "dsec_layout_davis346_gzip.h5, HDF5, false",
        "dsec_layout_davis346_blosc_zstd.h5, HDF5, false",
    })
    void readsToTheManifestsEventsFramesImuAndCameraInfo(String file, String format, boolean all) throws Exception {
        JsonNode m = manifest();
        Path p = TestData.file("conformance/datasets/" + file);
        Content c;
        try (RecordingReader r = Formats.open(p)) {
            assertEquals(format, r.format());
            assertEquals(m.get("width").asInt(), r.geometry().width());
            assertEquals(m.get("height").asInt(), r.geometry().height());
            while (r.read(new Batch())) { }
            assertEquals(0, r.dropped().total(), "dropped " + r.dropped());
            assertEquals(0, r.adjusted().total(), "adjusted " + r.adjusted());
            if (all) assertCameraInfo(m.get("camera_info"), r.calibration().orElseThrow());
            else assertTrue(r.calibration().isEmpty());
        }
        c = readAll(p);
        EventPacket e = c.events();
        assertEquals(m.get("events").asLong(), e.size(), "events");
        assertEquals(m.get("on").asLong(), e.countOn(), "ON events");
        assertEquals(m.get("t_first_us").asLong(), e.firstTimestamp());
        assertEquals(m.get("t_last_us").asLong(), e.lastTimestamp());
        assertEquals(m.get("event_digest_sha256").asText(), TestData.packedSha256(e, 0));
        assertEquals(all ? m.get("frames").asInt() : 0, c.frames().size());
        assertEquals(all ? m.get("imu").asInt() : 0, c.imu().size());
        if (all) assertSameFramesAndImu(c);
    }

    @ParameterizedTest
    @CsvSource({
        "rosbag1_evt3_packets.bag, ROSBAG1",
        "rosbag2_evt3_packets_mcap, ROSBAG2",
    })
    void evt3PacketsReadToTheEventsOfTheRawFile(String file, String format) throws Exception {
        EventPacket want;
        try (RecordingReader r = Formats.open(TestData.file("real/expelliarmus_evt3_sample.raw"))) {
            want = TestData.readAll(r);
        }
        assertEquals(219596, want.size());
        try (RecordingReader r = Formats.open(TestData.file("conformance/datasets/" + file))) {
            assertEquals(format, r.format());
            assertEquals(1280, r.geometry().width());
            assertEquals(720, r.geometry().height());
            EventPacket got = TestData.readAll(r);
            assertEquals(want.size(), got.size());
            assertEquals(TestData.packedSha256(want, 0), TestData.packedSha256(got, 0));
            assertTrue(got.contentEquals(want));
            assertEquals(0, r.dropped().total(), "dropped " + r.dropped());
        }
    }

    static void assertCameraInfo(JsonNode ci, CameraCalibration cal) {
        assertEquals(ci.get("fx").asDouble(), cal.fx());
        assertEquals(ci.get("fy").asDouble(), cal.fy());
        assertEquals(ci.get("cx").asDouble(), cal.cx());
        assertEquals(ci.get("cy").asDouble(), cal.cy());
        assertEquals("plumb_bob", ci.get("distortion_model").asText());
        assertEquals(CameraCalibration.Distortion.RADTAN, cal.distortion());
        double[] d = new double[ci.get("D").size()];
        for (int i = 0; i < d.length; i++) d[i] = ci.get("D").get(i).asDouble();
        assertArrayEquals(d, cal.coefficients());
        assertEquals(346, cal.width());
        assertEquals(260, cal.height());
    }

    /** Frames (time and pixels) and IMU (time, accelerometer in g, gyroscope in °/s) as in the AEDAT 4.0 source. */
    static void assertSameFramesAndImu(Content c) throws IOException {
        Content src = readAll(TestData.file("real/aestream_davis.aedat4"));
        assertEquals(src.frames().size(), c.frames().size());
        for (int i = 0; i < src.frames().size(); i++) {
            Frame a = src.frames().get(i), b = c.frames().get(i);
            // a sensor_msgs/Image stamp is the exposure start (rpg_dvs_ros); the exposure end is not carried
            assertEquals(a.exposureStartUs(), b.timestampUs(), "frame " + i + " time");
            assertEquals(a.width(), b.width());
            assertEquals(a.height(), b.height());
            assertTrue(Arrays.equals(a.data8(), b.data8()), "frame " + i + " pixels");
        }
        ImuPacket a = src.imu(), b = c.imu();
        assertEquals(a.size(), b.size());
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.t(i), b.t(i), "IMU " + i + " time");
            for (int col : new int[] {ImuPacket.AX, ImuPacket.AY, ImuPacket.AZ, ImuPacket.GX, ImuPacket.GY, ImuPacket.GZ}) {
                float want = a.get(col, i), got = b.get(col, i);
                // float32 source → float64 SI units → float32: at most one float step apart
                assertEquals(want, got, Math.ulp(want), "IMU " + i + " column " + col);
            }
        }
    }
}
