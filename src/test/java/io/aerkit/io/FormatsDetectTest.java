package io.aerkit.io;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Files no reader takes: each kind gets its own message. */
class FormatsDetectTest {
    @TempDir Path dir;

    @Test
    void anEmptyFileIsNamedAsSuch() throws Exception {
        Path f = Files.write(dir.resolve("empty.aedat4"), new byte[0]);
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("empty file (0 bytes)"), e.getMessage());
    }

    @Test
    void anAedatVersionNoReaderTakesIsNamed() throws Exception {
        for (String v : new String[] {"5.0", "9.9", "2.5"}) {
            Path f = Files.write(dir.resolve("v.aedat"), ("#!AER-DAT" + v + "\r\n# a header line\r\n").getBytes(StandardCharsets.US_ASCII));
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
            assertTrue(e.getMessage().contains("AEDAT version '" + v + "' is not one aerkit reads"), e.getMessage());
            assertEquals(9, e.offset());
        }
    }

    @Test
    void aFileCutInsideItsFirstLineIsTruncated() throws Exception {
        Path f = Files.write(dir.resolve("m.aedat4"), "#!AER-DAT4.".getBytes(StandardCharsets.US_ASCII));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("truncated: the file ends inside its first line '#!AER-DAT4.'"), e.getMessage());
        Path g = Files.write(dir.resolve("m2.aedat"), "#!AER-DAT\r\n".getBytes(StandardCharsets.US_ASCII));
        e = assertThrows(RecordingFormatException.class, () -> Formats.open(g).close());
        assertTrue(e.getMessage().contains("'#!AER-DAT' without a version"), e.getMessage());
    }

    @Test
    void bytesOfNoKnownFormatGetTheGeneralMessage() throws Exception {
        Path f = Files.write(dir.resolve("x.raw"), new byte[] {1, 2, 3, 4, 5, 6, 7, 8});
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("not a recording format aerkit knows"), e.getMessage());
    }
}
