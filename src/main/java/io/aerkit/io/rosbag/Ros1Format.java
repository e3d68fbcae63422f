package io.aerkit.io.rosbag;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** ROS 1 bags, format 2.0 (read only): detected by their first line {@code #ROSBAG V2.0}. */
public final class Ros1Format implements FormatProvider {
    @Override public String name() { return "ROSBAG1"; }
    @Override public List<String> extensions() { return List.of("bag"); }
    @Override public List<String> optionKeys() { return RosTopics.OPTION_KEYS; }

    @Override
    public int probe(Path path, byte[] head) {
        byte[] m = Ros1Bag.MAGIC;
        if (head.length >= m.length && java.util.Arrays.equals(head, 0, m.length, m, 0, m.length)) return 100;
        // "#ROSBAG V1.2" and other versions: claimed, so that the reader says which it is
        return head.length >= 8 && java.util.Arrays.equals(head, 0, 8, m, 0, 8) ? 50 : 0;
    }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new RosBagReader(path, options, name(), new Ros1Bag(path));
    }
}
