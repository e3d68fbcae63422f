package io.aerkit.cli;

import io.aerkit.io.Json;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

/** Reads back the summary.json files that {@code aerkit run} writes (for --resume). */
final class SummaryFiles {
    private SummaryFiles() { }

    /** The top-level object of a summary, or null when absent or unreadable (then the input is run again). */
    @SuppressWarnings("unchecked")
    static Map<String, Object> readFlat(Path file) {
        if (!Files.isRegularFile(file)) return null;
        try {
            Object o = Json.parse(Files.readString(file));
            return o instanceof Map ? (Map<String, Object>) o : null;
        } catch (IOException | IllegalArgumentException e) {
            return null;
        }
    }
}
