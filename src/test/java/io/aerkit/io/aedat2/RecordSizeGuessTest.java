package io.aerkit.io.aedat2;

import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.*;

/**
 * Files without the version line (older jAER wrote none), without any descriptive line, or with no
 * header at all: the reader must still tell 6-byte from 8-byte records, checked on the real files
 * with their header lines removed in a temporary copy.
 */
class RecordSizeGuessTest {
    @TempDir Path dir;

    @ParameterizedTest
    @CsvSource({
        "dvs128_tmpdiff_2007_aedat1.dat,      AEDAT1.0, 121270, 49059",
        "dvs128_grasp_2007_aedat1.dat,        AEDAT1.0, 48100,  18729",
        "dvs128_moving_dark_box_aedat2.aedat, AEDAT2.0, 489834, 246923",
    })
    void unversionedRealFilesDecodeAsTheirVersion(String file, String format, long events, long on) throws IOException {
        byte[] all = Files.readAllBytes(Aedat2RealFilesTest.real(file));
        byte[] body = Arrays.copyOfRange(all, 216, all.length);
        String[] variants = {
            "# This is a raw AE data file - do not edit\r\n# Data format is int"
                    + (format.equals("AEDAT1.0") ? "16" : "32") + " address, int32 timestamp\r\n",
            "# recorded by an old tool\r\n",
            "",
        };
        for (String header : variants) {
            byte[] h = header.getBytes(StandardCharsets.US_ASCII);
            byte[] f = new byte[h.length + body.length];
            System.arraycopy(h, 0, f, 0, h.length);
            System.arraycopy(body, 0, f, h.length, body.length);
            Path p = Files.write(dir.resolve("u.dat"), f);
            if (!header.isEmpty()) assertEquals(format, Formats.detect(p).name(), header);
            try (Aedat2Reader r = new Aedat2Reader(p, ReadOptions.DEFAULT)) {
                assertEquals(format, r.format(), header);
                assertEquals(h.length, r.header().bytes());
                Aedat2RealFilesTest.Summary s = Aedat2RealFilesTest.summarize(r);
                assertEquals(events, s.events());
                assertEquals(on, s.on());
                assertEquals(0, r.dropped().total());
            }
        }
    }
}
