package io.aerkit.io.aedat2;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Path;

/**
 * AEDAT 1.0 (jAER's first format, 16-bit addresses): read only. The reader decides the record size
 * again from the whole header and the body, so a mislabelled probe still decodes correctly.
 */
public class Aedat1Format implements FormatProvider {
    @Override public String name() { return "AEDAT1.0"; }

    @Override
    public int probe(Path path, byte[] head) {
        return Aedat2Format.versionGuess(path, head) == 6 ? Aedat2Format.score(head) : 0;
    }

    @Override
    public java.util.List<String> extensions() { return java.util.List.of("dat"); }

    @Override
    public java.util.List<String> optionKeys() { return java.util.List.of("aedat2.flipX", "aedat2.flipY", "aedat2.swapXY", "aedat2.onBit", "aedat2.chip"); }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new Aedat2Reader(path, options, Aedat2Options.from(options.formatOptions()));
    }
}
