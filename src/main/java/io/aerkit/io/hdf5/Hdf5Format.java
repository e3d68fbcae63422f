package io.aerkit.io.hdf5;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** HDF5 event files in the DSEC layout (read only), detected by the HDF5 signature. */
public final class Hdf5Format implements FormatProvider {
    static final byte[] SIGNATURE = {(byte) 0x89, 'H', 'D', 'F', '\r', '\n', 0x1A, '\n'};

    @Override public String name() { return "HDF5"; }
    @Override public List<String> extensions() { return List.of("h5", "hdf5"); }
    @Override public List<String> optionKeys() { return List.of("hdf5.size"); }

    @Override
    public int probe(Path path, byte[] head) {
        // the superblock is at 0, or after a user block of 512, 1024, 2048, ... bytes
        for (int at = 0; at + SIGNATURE.length <= head.length; at = at == 0 ? 512 : at * 2) {
            if (java.util.Arrays.equals(head, at, at + SIGNATURE.length, SIGNATURE, 0, SIGNATURE.length)) return 100;
        }
        return 0;
    }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new DsecReader(path, options);
    }
}
