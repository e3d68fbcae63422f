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

/**
 * One recording to read: its path (as {@code aerkit run} names it in summary.json), its output
 * folder name (the split's id and the key of its records) and how many chunks of it were already
 * emitted (0 for a new split; after a restore, the reader skips that many).
 */
public final class RecordingSplit implements SourceSplit, java.io.Serializable {
    private static final long serialVersionUID = 1L;
    final String path;
    final String relativeName;
    final long emitted;

    public RecordingSplit(String path, String relativeName, long emitted) {
        this.path = path;
        this.relativeName = relativeName;
        this.emitted = emitted;
    }

    @Override
    public String splitId() { return relativeName; }

    @Override
    public String toString() { return relativeName + " (" + path + ", " + emitted + " chunks emitted)"; }

    /** The split and the enumerator's list of them as bytes, for Flink's checkpoints. */
    static final class Serializer implements SimpleVersionedSerializer<RecordingSplit> {
        @Override
        public int getVersion() { return 1; }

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
                return read(in);
            }
        }

        static void write(DataOutputStream o, RecordingSplit s) throws IOException {
            o.writeUTF(s.path);
            o.writeUTF(s.relativeName);
            o.writeLong(s.emitted);
        }

        static RecordingSplit read(DataInputStream in) throws IOException {
            return new RecordingSplit(in.readUTF(), in.readUTF(), in.readLong());
        }

        static void check(int version) throws IOException {
            if (version != 1) throw new IOException("recording split state of version " + version + ", this aerkit-flink reads version 1");
        }
    }

    static final class ListSerializer implements SimpleVersionedSerializer<List<RecordingSplit>> {
        @Override
        public int getVersion() { return 1; }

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
                for (int i = 0; i < n; i++) r.add(Serializer.read(in));
                return r;
            }
        }
    }
}
