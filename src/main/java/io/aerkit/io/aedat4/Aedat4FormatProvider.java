package io.aerkit.io.aedat4;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** AEDAT 4.0 (DV, dv-processing): detected by its {@code #!AER-DAT4.0} magic; read and written. */
public final class Aedat4FormatProvider implements FormatProvider {
    public static final String NAME = "AEDAT4.0";

    @Override public String name() { return NAME; }
    @Override public List<String> extensions() { return List.of("aedat4"); }
    @Override public boolean canWrite() { return true; }

    @Override
    public int probe(Path path, byte[] head) {
        byte[] m = Aedat4Schema.MAGIC;
        int n = m.length - 2; // "#!AER-DAT4.0" without the line end
        if (head.length < n) return 0;
        for (int i = 0; i < n; i++) if (head[i] != m[i]) return 0;
        return 100;
    }

    @Override
    public java.util.List<String> optionKeys() { return java.util.List.of(PacketLanes.LANES_OPTION, PacketLanes.MAP_OPTION); }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new Aedat4Reader(path, options);
    }

    @Override
    public RecordingWriter openWriter(Path path, WriteOptions options) throws IOException {
        return new Aedat4Writer(path, options);
    }
}
