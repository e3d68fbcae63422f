package io.aerkit.io.rosbag;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import org.snakeyaml.engine.v2.api.Load;
import org.snakeyaml.engine.v2.api.LoadSettings;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * ROS 2 bags (read only): a folder with {@code metadata.yaml} and its storage files (sqlite3 .db3
 * or .mcap, CDR messages), or one storage file given directly. Detected by the folder's
 * metadata.yaml ({@code rosbag2_bagfile_information}), a SQLite file whose schema has rosbag2's
 * {@code topics} and {@code messages} tables, or MCAP's magic with the {@code ros2} profile.
 */
public final class Ros2Format implements FormatProvider {
    private static final byte[] SQLITE = "SQLite format 3\0".getBytes(StandardCharsets.US_ASCII);

    @Override public String name() { return "ROSBAG2"; }
    @Override public List<String> extensions() { return List.of("db3", "mcap"); }
    @Override public List<String> optionKeys() { return RosTopics.OPTION_KEYS; }

    @Override
    public int probe(Path path, byte[] head) {
        if (Files.isDirectory(path)) {
            Path m = path.resolve("metadata.yaml");
            try {
                return Files.isRegularFile(m) && Files.readString(m, StandardCharsets.UTF_8).contains("rosbag2_bagfile_information") ? 100 : 0;
            } catch (IOException | RuntimeException e) {
                return 0;
            }
        }
        if (startsWith(head, SQLITE)) {
            String s = new String(head, StandardCharsets.ISO_8859_1);
            return s.contains("CREATE TABLE topics") && s.contains("CREATE TABLE messages") ? 100 : 0;
        }
        if (startsWith(head, McapBag.MAGIC)) {
            // the Header record (opcode 1) starts with its profile string
            String s = new String(head, 0, Math.min(head.length, 64), StandardCharsets.ISO_8859_1);
            return s.contains("ros2") ? 100 : 0;
        }
        return 0;
    }

    private static boolean startsWith(byte[] head, byte[] magic) {
        return head.length >= magic.length && java.util.Arrays.equals(head, 0, magic.length, magic, 0, magic.length);
    }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        List<Path> files = Files.isDirectory(path) ? storageFiles(path) : List.of(path);
        List<MessageSource> sources = new ArrayList<>();
        try {
            for (Path f : files) sources.add(open(f));
        } catch (IOException | RuntimeException e) {
            for (MessageSource s : sources) s.close();
            throw e;
        }
        MessageSource src = sources.size() == 1 ? sources.get(0) : new Sequence(sources);
        return new RosBagReader(path, options, name(), src);
    }

    private static MessageSource open(Path f) throws IOException {
        byte[] head = new byte[16];
        int n;
        try (var in = Files.newInputStream(f)) {
            n = in.readNBytes(head, 0, head.length);
        }
        if (n >= 8 && startsWith(head, McapBag.MAGIC)) return new McapBag(f);
        if (n >= 16 && startsWith(head, SQLITE)) return new SqliteBag(f);
        throw new RecordingFormatException(f, 0, "a ROS 2 bag's storage file that is neither MCAP nor SQLite");
    }

    /** The storage files metadata.yaml lists (relative_file_paths), in order. */
    @SuppressWarnings("unchecked")
    static List<Path> storageFiles(Path dir) throws IOException {
        Path meta = dir.resolve("metadata.yaml");
        Object doc;
        try {
            doc = new Load(LoadSettings.builder().build()).loadFromString(Files.readString(meta, StandardCharsets.UTF_8));
        } catch (RuntimeException e) {
            throw new RecordingFormatException(meta, -1, "metadata.yaml is not YAML: " + e.getMessage(), e);
        }
        if (!(doc instanceof Map<?, ?> top) || !(top.get("rosbag2_bagfile_information") instanceof Map<?, ?> info)) {
            throw new RecordingFormatException(meta, -1, "metadata.yaml has no rosbag2_bagfile_information");
        }
        Object rel = info.get("relative_file_paths");
        if (!(rel instanceof List<?> l) || l.isEmpty()) throw new RecordingFormatException(meta, -1, "metadata.yaml lists no relative_file_paths");
        List<Path> out = new ArrayList<>();
        for (Object o : (List<Object>) l) {
            Path f = dir.resolve(String.valueOf(o)).normalize();
            if (!f.startsWith(dir.normalize())) throw new RecordingFormatException(meta, -1, "storage file '" + o + "' lies outside the bag's folder");
            if (!Files.isRegularFile(f)) throw new RecordingFormatException(meta, -1, "storage file '" + o + "' is missing");
            out.add(f);
        }
        return out;
    }

    /** The storage files of a split bag one after the other. */
    private static final class Sequence implements MessageSource {
        private final List<MessageSource> parts;
        private int at;

        Sequence(List<MessageSource> parts) { this.parts = parts; }

        @Override
        public boolean next(Sink sink) throws IOException {
            while (at < parts.size()) {
                if (parts.get(at).next(sink)) return true;
                at++;
            }
            return false;
        }

        @Override
        public void rewind() throws IOException {
            for (MessageSource s : parts) s.rewind();
            at = 0;
        }

        @Override
        public void close() throws IOException {
            IOException first = null;
            for (MessageSource s : parts) {
                try {
                    s.close();
                } catch (IOException e) {
                    if (first == null) first = e;
                }
            }
            if (first != null) throw first;
        }
    }
}
