package io.aerkit.flink;

import org.apache.flink.api.connector.source.SourceSplit;
import org.apache.flink.core.io.SimpleVersionedSerializer;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * One recording to read: its path (as {@code aerkit run} names it in summary.json), its output
 * folder name (the split's id, and its records' recording), how many chunks of it were already
 * emitted (0 for a new split; after a restore, the reader skips that many) and, for a live stream,
 * what its reader had dropped up to the last chunk emitted (after a restore the new connection's
 * drops are added to them, so summary.json's counts are the whole stream's).
 */
public final class RecordingSplit implements SourceSplit, java.io.Serializable {
    private static final long serialVersionUID = 1L;
    final String path;
    final String relativeName;
    final long emitted;
    /** reason → count, as {@link io.aerkit.event.DropCounts#asMap()}; empty for a new split */
    final Map<String, Long> drops;

    public RecordingSplit(String path, String relativeName, long emitted) {
        this(path, relativeName, emitted, Map.of());
    }

    public RecordingSplit(String path, String relativeName, long emitted, Map<String, Long> drops) {
        this.path = path;
        this.relativeName = relativeName;
        this.emitted = emitted;
        this.drops = Map.copyOf(drops);
    }

    @Override
    public String splitId() { return relativeName; }

    @Override
    public String toString() { return relativeName + " (" + path + ", " + emitted + " chunks emitted" + (drops.isEmpty() ? "" : ", dropped " + drops) + ")"; }

    /** The split and the enumerator's list of them as bytes, for Flink's checkpoints. */
    static final class Serializer implements SimpleVersionedSerializer<RecordingSplit> {
        /** 2: with the drop counts; 1 (without them) is still read */
        static final int VERSION = 2;

        @Override
        public int getVersion() { return VERSION; }

        @Override
        public byte[] serialize(RecordingSplit s) throws IOException {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            try (DataOutputStream o = new DataOutputStream(b)) {
                write(o, s);
            }
            return b.toByteArray();
        }

        @Override
        public RecordingSplit deserialize(int version, byte[] data) throws IOException {
            check(version);
            try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(data))) {
                return read(in, version);
            }
        }

        static void write(DataOutputStream o, RecordingSplit s) throws IOException {
            o.writeUTF(s.path);
            o.writeUTF(s.relativeName);
            o.writeLong(s.emitted);
            Map<String, Long> d = new TreeMap<>(s.drops);
            o.writeInt(d.size());
            for (Map.Entry<String, Long> e : d.entrySet()) {
                o.writeUTF(e.getKey());
                o.writeLong(e.getValue());
            }
        }

        static RecordingSplit read(DataInputStream in, int version) throws IOException {
            String path = in.readUTF();
            String name = in.readUTF();
            long emitted = in.readLong();
            if (version < 2) return new RecordingSplit(path, name, emitted);
            int n = in.readInt();
            if (n < 0) throw new IOException("recording split state of " + name + ": " + n + " drop counts");
            Map<String, Long> d = new TreeMap<>();
            for (int i = 0; i < n; i++) d.put(in.readUTF(), in.readLong());
            return new RecordingSplit(path, name, emitted, d);
        }

        static void check(int version) throws IOException {
            if (version < 1 || version > VERSION) {
                throw new IOException("recording split state of version " + version + ", this aerkit-flink reads versions 1 to " + VERSION);
            }
        }
    }

    static final class ListSerializer implements SimpleVersionedSerializer<List<RecordingSplit>> {
        @Override
        public int getVersion() { return Serializer.VERSION; }

        @Override
        public byte[] serialize(List<RecordingSplit> splits) throws IOException {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            try (DataOutputStream o = new DataOutputStream(b)) {
                o.writeInt(splits.size());
                for (RecordingSplit s : splits) Serializer.write(o, s);
            }
            return b.toByteArray();
        }

        @Override
        public List<RecordingSplit> deserialize(int version, byte[] data) throws IOException {
            Serializer.check(version);
            try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(data))) {
                int n = in.readInt();
                List<RecordingSplit> r = new ArrayList<>(n);
                for (int i = 0; i < n; i++) r.add(Serializer.read(in, version));
                return r;
            }
        }
    }
}
