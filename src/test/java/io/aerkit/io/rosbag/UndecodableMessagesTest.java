package io.aerkit.io.rosbag;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * A rosbag2 topic in a serialisation aerkit does not decode is counted per topic, not skipped
 * silently: the conformance .db3 with its IMU topic relabelled as JSON reads all its events and
 * frames, no IMU sample, and reports every IMU message as undecodable.
 */
class UndecodableMessagesTest {
    @Test
    void aTopicInAnotherSerialisationIsCountedPerMessage(@TempDir Path dir) throws Exception {
        Path src = TestData.file("conformance/datasets/rosbag2_davis346_sqlite3/rosbag2_davis346_sqlite3.db3");
        Path db = dir.resolve("relabelled.db3");
        Files.copy(src, db);
        long imuRows;
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + db); Statement s = c.createStatement()) {
            s.executeUpdate("UPDATE topics SET serialization_format = 'json' WHERE name = '/dvs/imu'");
            try (ResultSet r = s.executeQuery("SELECT count(*) FROM messages m JOIN topics t ON m.topic_id = t.id WHERE t.name = '/dvs/imu'")) {
                r.next();
                imuRows = r.getLong(1);
            }
        }
        long imu = 0;
        long frames = 0;
        long events = 0;
        try (RecordingReader r = Formats.open(db)) {
            Batch b = new Batch();
            while (r.read(b)) {
                imu += b.imu().size();
                frames += b.frames().size();
                events += b.events().size();
            }
            assertEquals(imuRows, r.dropped().asMap().get("undecodable_message:/dvs/imu (json)"), "dropped " + r.dropped());
            assertEquals(imuRows, r.dropped().total(), "nothing else dropped: " + r.dropped());
        }
        assertEquals(0, imu);
        assertEquals(DatasetsConformanceTest.manifest().get("frames").asLong(), frames);
        assertEquals(DatasetsConformanceTest.manifest().get("events").asLong(), events);
    }
}
