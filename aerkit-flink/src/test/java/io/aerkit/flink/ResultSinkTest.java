package io.aerkit.flink;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The result sink's restore: files cut back to the checkpoint; a restore that fails part-way leaves no file open. */
class ResultSinkTest {
    @TempDir
    Path tmp;

    /** How many of this JVM's open file descriptors point at {@code file} (Linux: /proc/self/fd). */
    private static long openHandles(Path file) throws IOException {
        Path fds = Path.of("/proc/self/fd");
        if (!Files.isDirectory(fds)) throw new IllegalStateException("this test counts open files in /proc/self/fd, which this system lacks");
        Path real = file.toRealPath();
        long n = 0;
        try (Stream<Path> s = Files.list(fds)) {
            for (Path fd : (Iterable<Path>) s::iterator) {
                try {
                    if (Files.readSymbolicLink(fd).equals(real)) n++;
                } catch (IOException gone) {
                    // the descriptor of the listing itself, closed meanwhile
                }
            }
        }
        return n;
    }

    @Test
    void aRestoreCutsFilesBackToTheCheckpointedLength() throws Exception {
        Path a = Files.createDirectories(tmp.resolve("rec")).resolve("segments.csv");
        Files.writeString(a, "header\nrow1\nrow2 after the checkpoint\n");
        Files.writeString(tmp.resolve("rec/summary.json"), "{}\n");
        ResultSink.FileWriter w = new ResultSink.FileWriter(tmp);
        w.restore(List.of(new ResultSink.FileLength("rec", "segments.csv", 12)));
        w.write(new Rows("rec", Rows.APPEND, "segments.csv", "row2\n"), null);
        w.close();
        assertEquals("header\nrow1\nrow2\n", Files.readString(a));
        assertTrue(Files.notExists(tmp.resolve("rec/summary.json")), "a summary written after the checkpoint is removed");
    }

    @Test
    void aRestoreThatFailsPartWayClosesTheFilesItOpened() throws Exception {
        Path dir = Files.createDirectories(tmp.resolve("rec"));
        Path a = dir.resolve("segments.csv");
        Files.writeString(a, "header\nrow\n");
        long before = openHandles(a);
        ResultSink.FileWriter w = new ResultSink.FileWriter(tmp);
        IOException e = assertThrows(IOException.class, () -> w.restore(List.of(
                new ResultSink.FileLength("rec", "segments.csv", 7),
                new ResultSink.FileLength("rec", "tracks.txt", 5))));
        assertTrue(e.getMessage().contains("tracks.txt") && e.getMessage().contains("gone"), e.getMessage());
        assertEquals(before, openHandles(a), "segments.csv, opened before tracks.txt was found missing, is closed again");
        assertEquals("header\n", Files.readString(a));
    }
}
