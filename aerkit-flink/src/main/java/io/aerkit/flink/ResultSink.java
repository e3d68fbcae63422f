package io.aerkit.flink;

import org.apache.flink.api.connector.sink2.Sink;
import org.apache.flink.api.connector.sink2.StatefulSinkWriter;
import org.apache.flink.api.connector.sink2.SupportsWriterState;
import org.apache.flink.api.connector.sink2.WriterInitContext;
import org.apache.flink.core.io.SimpleVersionedSerializer;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.Writer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes each recording's result files into {@code OUT/<recording>/} with the names and content of
 * {@code aerkit run}: the result files as their rows arrive, summary.json last (written to a
 * temporary name and moved into place, so a folder with a summary.json is complete).
 *
 * <p>Exactly once, for recordings: at each checkpoint the writer records how long every open
 * result file is; restored from that checkpoint it cuts each file back to that length and removes
 * a summary.json written after it, and the chain operator and the source resume from the same
 * checkpoint, so the rows after it are written again exactly once. A recording that started after
 * the checkpoint is written from its beginning again (its files are truncated when opened).
 * Restore with the parallelism the checkpoint was taken with (as the job keeps a recording's rows
 * on one writer).
 */
public final class ResultSink implements Sink<Rows>, SupportsWriterState<Rows, ResultSink.FileLength> {
    private static final long serialVersionUID = 1L;

    private final String outRoot;

    public ResultSink(Path outRoot) {
        this.outRoot = outRoot.toString();
    }

    /** How long a result file was at a checkpoint. */
    public record FileLength(String recording, String file, long length) { }

    @Override
    public StatefulSinkWriter<Rows, FileLength> createWriter(WriterInitContext context) {
        return new FileWriter(Path.of(outRoot));
    }

    @Override
    public StatefulSinkWriter<Rows, FileLength> restoreWriter(WriterInitContext context, Collection<FileLength> recovered) throws IOException {
        FileWriter w = new FileWriter(Path.of(outRoot));
        w.restore(recovered);
        return w;
    }

    @Override
    public SimpleVersionedSerializer<FileLength> getWriterStateSerializer() { return new LengthSerializer(); }

    static final class FileWriter implements StatefulSinkWriter<Rows, FileLength> {
        private final Path root;
        /** recording → its open result files (relative path → writer), in the order they were opened */
        private final Map<String, Map<String, Writer>> open = new LinkedHashMap<>();

        FileWriter(Path root) {
            this.root = root;
        }

        /**
         * Cuts the files back to their checkpointed lengths and opens them for appending; when one
         * cannot be (gone, shorter), the files opened before it are closed again before the error
         * is thrown, so a failed restore (Flink retries it) leaks no file handle.
         */
        void restore(Collection<FileLength> recovered) throws IOException {
            try {
                reopen(recovered);
            } catch (IOException | RuntimeException e) {
                try {
                    close();
                } catch (IOException c) {
                    e.addSuppressed(c);
                }
                throw e;
            }
        }

        private void reopen(Collection<FileLength> recovered) throws IOException {
            for (FileLength f : recovered) {
                Path dir = root.resolve(f.recording());
                Files.deleteIfExists(dir.resolve("summary.json"));
                Path file = dir.resolve(f.file());
                if (!Files.exists(file)) {
                    throw new IOException(file + ": a result file the checkpoint holds " + f.length() + " bytes of is gone; the output folder was changed during the job");
                }
                try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
                    if (ch.size() < f.length()) {
                        throw new IOException(file + ": " + ch.size() + " bytes, shorter than the " + f.length() + " the checkpoint holds");
                    }
                    ch.truncate(f.length());
                }
                open.computeIfAbsent(f.recording(), k -> new LinkedHashMap<>()).put(f.file(), append(file));
            }
        }

        private static Writer append(Path file) throws IOException {
            return Files.newBufferedWriter(file, StandardCharsets.UTF_8, StandardOpenOption.WRITE, StandardOpenOption.APPEND);
        }

        @Override
        public void write(Rows r, Context context) throws IOException {
            Path dir = root.resolve(r.recording);
            switch (r.op) {
                case Rows.OPEN -> {
                    Map<String, Writer> files = open.computeIfAbsent(r.recording, k -> new LinkedHashMap<>());
                    if (files.isEmpty()) {
                        Files.createDirectories(dir);
                        Files.deleteIfExists(dir.resolve("summary.json"));
                    }
                    Path file = dir.resolve(r.file);
                    Files.createDirectories(file.getParent());
                    Writer old = files.remove(r.file);
                    if (old != null) old.close();
                    Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
                    w.write(r.text);
                    files.put(r.file, w);
                }
                case Rows.APPEND -> {
                    Map<String, Writer> files = open.get(r.recording);
                    Writer w = files == null ? null : files.get(r.file);
                    if (w == null) throw new IOException(dir.resolve(r.file) + ": rows for a result file this writer did not open");
                    w.write(r.text);
                }
                case Rows.SUMMARY -> {
                    Map<String, Writer> files = open.remove(r.recording);
                    IOException first = null;
                    if (files != null) {
                        for (Writer w : files.values()) {
                            try { w.close(); } catch (IOException e) { if (first == null) first = e; }
                        }
                    }
                    if (first != null) throw first;
                    Files.createDirectories(dir);
                    Path tmp = dir.resolve(".summary.json.tmp");
                    Files.writeString(tmp, r.text, StandardCharsets.UTF_8);
                    Files.move(tmp, dir.resolve(r.file), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                }
                default -> throw new IOException("unknown result op " + r.op);
            }
        }

        @Override
        public void flush(boolean endOfInput) throws IOException {
            for (Map<String, Writer> files : open.values()) for (Writer w : files.values()) w.flush();
        }

        @Override
        public List<FileLength> snapshotState(long checkpointId) throws IOException {
            flush(false);
            List<FileLength> r = new ArrayList<>();
            for (Map.Entry<String, Map<String, Writer>> e : open.entrySet()) {
                for (String f : e.getValue().keySet()) r.add(new FileLength(e.getKey(), f, Files.size(root.resolve(e.getKey()).resolve(f))));
            }
            return r;
        }

        @Override
        public void close() throws IOException {
            IOException first = null;
            for (Map<String, Writer> files : open.values()) {
                for (Writer w : files.values()) {
                    try { w.close(); } catch (IOException e) { if (first == null) first = e; }
                }
            }
            open.clear();
            if (first != null) throw first;
        }
    }

    static final class LengthSerializer implements SimpleVersionedSerializer<FileLength> {
        @Override
        public int getVersion() { return 1; }

        @Override
        public byte[] serialize(FileLength f) throws IOException {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            try (DataOutputStream o = new DataOutputStream(b)) {
                o.writeUTF(f.recording());
                o.writeUTF(f.file());
                o.writeLong(f.length());
            }
            return b.toByteArray();
        }

        @Override
        public FileLength deserialize(int version, byte[] data) throws IOException {
            if (version != 1) throw new IOException("result sink state of version " + version + ", this aerkit-flink reads version 1");
            try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(data))) {
                return new FileLength(in.readUTF(), in.readUTF(), in.readLong());
            }
        }
    }
}
