package io.aerkit.io.rosbag;

import io.aerkit.io.RecordingFormatException;
import org.sqlite.SQLiteConfig;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.HashMap;
import java.util.Map;

/**
 * The .db3 storage of a ROS 2 bag (rosbag2's sqlite3 plug-in), through xerial's sqlite-jdbc:
 * {@code topics(id, name, type, serialization_format)} and {@code messages(id, topic_id, timestamp,
 * data)}, read in timestamp order, a run of rows per piece. Only CDR topics are decoded.
 */
final class SqliteBag implements MessageSource {
    private static final int ROWS_PER_PIECE = 256;

    private record Topic(String name, String type, String encoding) { }

    private final Path path;
    private final Connection db;
    private final Map<Long, Topic> topics = new HashMap<>();
    private PreparedStatement query;
    private ResultSet rows;
    private boolean done;
    private long row;

    SqliteBag(Path path) throws IOException {
        this.path = path;
        try {
            SQLiteConfig cfg = new SQLiteConfig();
            cfg.setReadOnly(true);
            db = cfg.createConnection("jdbc:sqlite:" + path.toAbsolutePath());
        } catch (SQLException e) {
            throw new RecordingFormatException(path, 0, "not a readable SQLite database: " + e.getMessage(), e);
        }
        try (Statement s = db.createStatement(); ResultSet r = s.executeQuery("SELECT id, name, type, serialization_format FROM topics")) {
            while (r.next()) topics.put(r.getLong(1), new Topic(r.getString(2), r.getString(3), String.valueOf(r.getString(4))));
        } catch (SQLException e) {
            close();
            throw new RecordingFormatException(path, 0, "a SQLite database without rosbag2's topics table: " + e.getMessage(), e);
        }
        rewind();
    }

    @Override
    public java.util.Set<String> types() {
        java.util.Set<String> t = new java.util.HashSet<>();
        for (Topic x : topics.values()) t.add(x.type);
        return t;
    }

    @Override
    public void rewind() throws IOException {
        try {
            if (rows != null) rows.close();
            if (query != null) query.close();
            query = db.prepareStatement("SELECT id, topic_id, data FROM messages ORDER BY timestamp, id");
            rows = query.executeQuery();
            done = false;
            row = 0;
        } catch (SQLException e) {
            throw new RecordingFormatException(path, 0, "a SQLite database without rosbag2's messages table: " + e.getMessage(), e);
        }
    }

    @Override
    public boolean next(Sink sink) throws IOException {
        if (done) return false;
        int n = 0;
        long id = -1;
        try {
            while (n < ROWS_PER_PIECE) {
                if (!rows.next()) {
                    done = true;
                    break;
                }
                row++;
                id = rows.getLong(1);
                Topic t = topics.get(rows.getLong(2));
                byte[] data = rows.getBytes(3);
                n++;
                if (t == null) throw new RecordingFormatException(path, -1, "message row id " + id + " names topic id " + rows.getLong(2) + ", which the topics table lacks");
                if (!t.encoding.equals("cdr") || data == null) {
                    sink.undecodable(t.name, t.type, data == null ? "no data" : t.encoding);
                    continue;
                }
                ByteBuffer b = ByteBuffer.wrap(data).order(ByteOrder.LITTLE_ENDIAN);
                try {
                    sink.message(t.name, t.type, b, 0, data.length, true);
                } catch (RosMsg.TooShort e) {
                    throw new RecordingFormatException(path, -1, "message row id " + id + " (" + t.name + ", " + t.type + "): " + e.getMessage());
                }
            }
        } catch (SQLException e) {
            done = true;
            throw new RecordingFormatException(path, -1, "reading the messages table after row id " + id + ": " + e.getMessage(), e);
        }
        return n > 0;
    }

    @Override
    public void close() throws IOException {
        try {
            if (rows != null) rows.close();
            if (query != null) query.close();
            db.close();
        } catch (SQLException e) {
            throw new IOException(path + ": closing the database: " + e.getMessage(), e);
        }
    }
}
