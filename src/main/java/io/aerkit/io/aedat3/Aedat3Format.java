package io.aerkit.io.aedat3;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/** AEDAT 3.1 (cAER/libcaer): read only, detected by its {@code #!AER-DAT3.1} first line. */
public class Aedat3Format implements FormatProvider {
    private static final byte[] MAGIC = Aedat3Header.MAGIC.getBytes(StandardCharsets.US_ASCII);

    @Override public String name() { return "AEDAT3.1"; }

    @Override
    public int probe(Path path, byte[] head) {
        if (head.length < MAGIC.length) return 0;
        for (int i = 0; i < MAGIC.length; i++) if (head[i] != MAGIC[i]) return 0;
        return 100;
    }

    @Override
    public java.util.List<String> extensions() { return java.util.List.of("aedat"); }

    @Override
    public java.util.List<String> optionKeys() { return java.util.List.of("aedat3.size"); }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new Aedat3Reader(path, options);
    }
}
