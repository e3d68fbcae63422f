package io.aerkit.io.rosbag;

import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;

import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

/**
 * The types a storage lists up front (a ROS 1 bag's index, the .db3 topics table), which spare the
 * open-time look for a CameraInfo in a bag that has none; a bag cut before its index lists none.
 */
class StorageTypesTest {
    private static final Set<String> ROS1 = Set.of("dvs_msgs/EventArray", "sensor_msgs/Image", "sensor_msgs/Imu", "sensor_msgs/CameraInfo");

    @Test
    void aRos1BagsIndexListsItsTypes() throws Exception {
        try (Ros1Bag b = new Ros1Bag(TestData.file("conformance/datasets/rosbag1_davis346_bz2.bag"))) {
            assertNull(b.types(), "before the bag header was read");
            b.next((t, ty, buf, off, len, cdr) -> { });
            assertEquals(ROS1, b.types());
        }
    }

    @Test
    void theDb3TopicsTableListsItsTypes() throws Exception {
        try (SqliteBag b = new SqliteBag(TestData.file("conformance/datasets/rosbag2_davis346_sqlite3/rosbag2_davis346_sqlite3.db3"))) {
            Set<String> want = new java.util.HashSet<>();
            for (String t : ROS1) want.add(t.replace("/", "/msg/"));
            assertEquals(want, b.types());
        }
    }

    @Test
    void aCutRos1BagListsNone(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
        byte[] all = java.nio.file.Files.readAllBytes(TestData.file("conformance/datasets/rosbag1_davis346_none.bag"));
        java.nio.file.Path p = java.nio.file.Files.write(dir.resolve("cut.bag"), java.util.Arrays.copyOf(all, all.length / 2));
        try (Ros1Bag b = new Ros1Bag(p)) {
            // the header's index_pos now lies past the end: the first chunk is cut too
            org.junit.jupiter.api.Assertions.assertThrows(io.aerkit.io.RecordingFormatException.class,
                    () -> b.next((t, ty, buf, off, len, cdr) -> { }));
            assertNull(b.types());
        }
    }
}
