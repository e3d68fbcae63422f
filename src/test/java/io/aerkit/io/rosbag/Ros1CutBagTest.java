package io.aerkit.io.rosbag;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A ROS 1 bag cut short (a recording interrupted: no index, the last chunk cut) is read by scanning
 * its chunks: every event read is the source's, in order, every complete chunk's messages come out,
 * and the error names the file, the chunk's offset and the truncation. The same for a cut MCAP file.
 */
class Ros1CutBagTest {
    @TempDir Path dir;

    /**
     * A bz2 chunk's messages come out only once its bz2 blocks (900 kB of plain data) are whole, so an
     * early cut may give nothing; the cuts from {@code firstWithEvents} on lie past the first chunk.
     * The MCAP file's three chunks end at 49 %, 97 % and 100 % of it: messages come out chunk by chunk.
     */
    @ParameterizedTest
    @CsvSource({
        "rosbag1_davis346_none.bag, ROSBAG1, 0.3 0.7 0.85 0.97, 0.7",
        "rosbag1_davis346_bz2.bag, ROSBAG1, 0.3 0.7 0.85 0.97, 0.7",
        "rosbag1_davis346_lz4.bag, ROSBAG1, 0.3 0.7 0.85 0.97, 0.7",
        "rosbag2_davis346_mcap/rosbag2_davis346_mcap.mcap, ROSBAG2, 0.6 0.99, 0.6",
    })
    void aCutBagGivesItsCompleteMessagesThenATruncationError(String file, String format, String fractions, double firstWithEvents)
            throws Exception {
        Path src = TestData.file("conformance/datasets/" + file);
        EventPacket all;
        try (RecordingReader r = Formats.open(src)) {
            all = TestData.readAll(r);
        }
        byte[] bytes = Files.readAllBytes(src);
        int previous = 0;
        for (String f : fractions.split(" ")) {
            double frac = Double.parseDouble(f);
            int cut = (int) (bytes.length * frac);
            Path p = Files.write(dir.resolve("cut-" + src.getFileName()), Arrays.copyOf(bytes, cut));
            EventPacket got = new EventPacket();
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
                try (RecordingReader r = Formats.byName(format).openReader(p, ReadOptions.DEFAULT)) {
                    Batch b = new Batch();
                    while (r.read(b)) got.addAll(b.events());
                }
            });
            assertEquals(RecordingFormatException.Kind.TRUNCATED, e.kind(), e.getMessage());
            assertTrue(e.getMessage().startsWith(p.toString()), e.getMessage());
            assertTrue(e.getMessage().contains("truncated"), e.getMessage());
            assertTrue(e.offset() > 0 && e.offset() < cut, e.getMessage());
            // a prefix of the source's events, and no fewer the later the cut
            assertTrue(got.size() < all.size(), got.size() + " of " + all.size());
            assertTrue(got.contentEquals(all.slice(0, got.size())));
            assertTrue(got.size() >= previous, got.size() + " after " + previous);
            if (frac >= firstWithEvents) assertTrue(got.size() > 0, "nothing from a bag cut at " + frac);
            previous = got.size();
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"rosbag1_davis346_none.bag"})
    void anUncompressedChunkCutInsideGivesItsCompleteMessages(String file) throws Exception {
        Path src = TestData.file("conformance/datasets/" + file);
        byte[] bytes = Files.readAllBytes(src);
        // cut a little past the first chunk's start: the chunk's first messages are complete
        int cut = 4117 + 200_000;
        EventPacket got = new EventPacket();
        Path p = Files.write(dir.resolve("cut.bag"), Arrays.copyOf(bytes, cut));
        try (RecordingReader r = Formats.open(p)) {
            Batch b = new Batch();
            assertThrows(RecordingFormatException.class, () -> {
                while (r.read(b)) got.addAll(b.events());
            });
        }
        // 200 kB of 13-byte events: all but the last cut EventArray's come out
        assertTrue(got.size() > 5_000, "events " + got.size());
    }
}
