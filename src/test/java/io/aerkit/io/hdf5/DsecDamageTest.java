package io.aerkit.io.hdf5;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A DSEC file with a damaged data chunk yields every event before that chunk, the same as the
 * intact file's, then an error naming the file and the first index lost; a file cut short (these
 * keep their group structure at the end, so nothing is readable) is reported as truncated, with
 * its size and the end its superblock records.
 */
class DsecDamageTest {
    @ParameterizedTest
    @ValueSource(strings = {"gzip", "blosc_zstd"})
    void aDamagedChunkEndsTheEventsAtItsStart(String codec, @TempDir Path dir) throws Exception {
        Path src = TestData.file("conformance/datasets/dsec_layout_davis346_" + codec + ".h5");
        EventPacket intact = readAll(src);
        byte[] b = Files.readAllBytes(src);
        Arrays.fill(b, b.length * 2 / 5, b.length * 2 / 5 + 2000, (byte) 0);
        Path bad = dir.resolve("damaged.h5");
        Files.write(bad, b);
        EventPacket got = new EventPacket(1 << 16);
        RecordingFormatException e;
        try (RecordingReader r = Formats.open(bad)) {
            e = assertThrows(RecordingFormatException.class, () -> {
                Batch batch = new Batch();
                while (r.read(batch)) got.addAll(batch.events());
            });
        }
        assertTrue(got.size() > 0 && got.size() < intact.size(), "events before the damage: " + got.size() + " of " + intact.size());
        EventPacket prefix = intact.slice(0, got.size()).copy();
        assertArrayEquals(Arrays.copyOf(prefix.timestamps(), prefix.size()), Arrays.copyOf(got.timestamps(), got.size()));
        assertArrayEquals(Arrays.copyOf(prefix.xs(), prefix.size()), Arrays.copyOf(got.xs(), got.size()));
        assertArrayEquals(Arrays.copyOf(prefix.ys(), prefix.size()), Arrays.copyOf(got.ys(), got.size()));
        assertTrue(e.getMessage().contains("damaged.h5") && e.getMessage().contains("events from index " + got.size() + " of " + intact.size()),
                e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"gzip", "blosc_zstd"})
    void aCutFileIsReportedAsTruncated(String codec, @TempDir Path dir) throws Exception {
        Path src = TestData.file("conformance/datasets/dsec_layout_davis346_" + codec + ".h5");
        byte[] b = Files.readAllBytes(src);
        Path cut = dir.resolve("cut.h5");
        Files.write(cut, Arrays.copyOf(b, b.length / 2));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(cut).close());
        assertEquals(RecordingFormatException.Kind.TRUNCATED, e.kind(), e.getMessage());
        assertTrue(e.getMessage().contains("cut.h5") && e.getMessage().contains("truncated HDF5 file (cut at byte " + b.length / 2 + " of " + b.length),
                e.getMessage());
    }

    private static EventPacket readAll(Path p) throws Exception {
        EventPacket all = new EventPacket(1 << 16);
        try (RecordingReader r = Formats.open(p)) {
            Batch batch = new Batch();
            while (r.read(batch)) all.addAll(batch.events());
        }
        return all;
    }
}
