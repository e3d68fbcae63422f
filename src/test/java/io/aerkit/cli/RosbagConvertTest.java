package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@code aerkit convert} of the ROS 1 conformance bag to AEDAT 4.0 gives the events, frames and
 * IMU samples of the AEDAT 4.0 file the bag was made from (real/aestream_davis.aedat4): events
 * exactly; frames' pixels exactly and their time the exposure start (a sensor_msgs/Image stamp,
 * which is all the bag keeps); IMU times exactly and accelerometer and gyroscope within one float
 * step (they went through rad/s and m/s² in float64). The bag has no IMU temperature.
 */
class RosbagConvertTest {
    @TempDir Path dir;

    @Test
    void theRos1BagConvertsToTheOriginalAedat4Content() throws Exception {
        Path bag = TestData.file("conformance/datasets/rosbag1_davis346_none.bag");
        Path out = dir.resolve("from-bag.aedat4");
        CliTest.Out c = CliTest.cli("convert", bag.toString(), out.toString());
        assertEquals(0, c.code(), c.err());
        Batch got = ConvertMatrixTest.readAll(out);
        Batch orig = ConvertMatrixTest.readAll(TestData.file("real/aestream_davis.aedat4"));
        assertEquals(117667, got.events().size());
        assertTrue(got.events().contentEquals(orig.events()), "events");
        assertEquals(3, got.frames().size());
        for (int i = 0; i < 3; i++) {
            Frame a = orig.frames().get(i), b = got.frames().get(i);
            assertEquals(a.exposureStartUs(), b.timestampUs(), "frame " + i);
            assertTrue(Arrays.equals(a.data8(), b.data8()), "frame " + i + " pixels");
        }
        ImuPacket a = orig.imu(), b = got.imu();
        assertEquals(130, b.size());
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.t(i), b.t(i));
            for (int col : new int[] {ImuPacket.AX, ImuPacket.AY, ImuPacket.AZ, ImuPacket.GX, ImuPacket.GY, ImuPacket.GZ}) {
                assertEquals(a.get(col, i), b.get(col, i), Math.ulp(a.get(col, i)), "IMU " + i + " column " + col);
            }
        }
    }

    /** A bag's CameraInfo is the recording's calibration: undistort runs on it without --calib; DSEC's layout has none. */
    @Test
    void theCameraInfoIsHandedToTheFilters() throws Exception {
        Path bag = TestData.file("conformance/datasets/rosbag2_davis346_sqlite3");
        CliTest.Out ok = CliTest.cli("run", bag.toString(), "-c", "undistort", "-o", dir.resolve("u").toString());
        assertEquals(0, ok.code(), ok.err());
        Path h5 = TestData.file("conformance/datasets/dsec_layout_davis346_gzip.h5");
        CliTest.Out no = CliTest.cli("run", h5.toString(), "-c", "undistort", "-o", dir.resolve("v").toString());
        assertTrue(no.code() != 0, no.out());
        assertTrue((no.err() + no.out()).contains("undistort needs a camera calibration"), no.err());
        CliTest.Out info = CliTest.cli("info", bag.toString());
        assertEquals(0, info.code(), info.err());
        assertTrue(info.out().contains("fx=250.0000 fy=250.0000 cx=173.0000 cy=130.0000, radtan k1=-0.100000"), info.out());
    }

    @ParameterizedTest
    @CsvSource({
        "conformance/datasets/rosbag1_davis346_lz4.bag, AEDAT2.0, m.aedat",
        "conformance/datasets/rosbag2_davis346_mcap, ECD, m-ecd",
        "conformance/datasets/dsec_layout_davis346_blosc_zstd.h5, CSV, m.csv",
        "conformance/datasets/rosbag2_davis346_sqlite3, AEDAT4.0, m.aedat4",
    })
    void theDatasetsConvertToEveryWriterWithTheirEvents(String file, String format, String name) throws Exception {
        Path src = TestData.file(file);
        Path out = dir.resolve(name);
        CliTest.Out c = CliTest.cli("convert", src.toString(), out.toString(), "--format", format);
        assertEquals(0, c.code(), c.err());
        Batch back = ConvertMatrixTest.readAll(out);
        Batch orig = ConvertMatrixTest.readAll(TestData.file("real/aestream_davis.aedat4"));
        assertTrue(back.events().contentEquals(orig.events()), format + " events");
    }
}
