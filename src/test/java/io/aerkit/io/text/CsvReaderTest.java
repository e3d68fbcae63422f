package io.aerkit.io.text;

import io.aerkit.event.Batch;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The CSV layout's header, probing and line-numbered errors. */
class CsvReaderTest {
    @TempDir Path dir;

    @Test
    void headerGivesTheSensor() throws Exception {
        Path f = dir.resolve("e.txt");
        Files.writeString(f, "# aerkit CSV 1\n# width=640 height=480 camera=Prophesee Gen3\nt_us,x,y,p\n5,1,2,1\n7, 3, 4, 0\n");
        assertEquals("CSV", Formats.detect(f).name(), "detected from content, not the extension");
        try (RecordingReader r = Formats.open(f)) {
            assertEquals(640, r.geometry().width());
            assertEquals("Prophesee Gen3", r.geometry().camera());
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(2, b.events().size());
            assertEquals(7, b.events().t(1));
            assertEquals(4, b.events().y(1));
        }
    }

    @Test
    void errorsNameTheLine() throws Exception {
        Path f = dir.resolve("e.csv");
        Files.writeString(f, "t_us,x,y,p\n5,1,2,1\n6;1;2;1\n");
        try (RecordingReader r = Formats.open(f)) {
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(1, b.events().size());
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(b));
            assertTrue(e.getMessage().contains("e.csv: line 3: expected a time in µs, found '6;1;2;1'"), e.getMessage());
        }
    }

    @Test
    void corruptHeader() throws Exception {
        Path f = dir.resolve("h.csv");
        Files.writeString(f, "# aerkit CSV 1\n# width=abc height=3\nt_us,x,y,p\n");
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("line 2: 'width=abc' is not an integer size"), e.getMessage());
    }
}
