package io.aerkit.cli;

import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes every result of a chain into an output folder: each kind into its fixed file name
 * ({@code DIR/segments.csv}), or, when two stages emit the same kind, into
 * {@code DIR/<stage-label>/<file>}. Files of declared kinds are created even when no result comes,
 * so a consumer finds the header.
 */
final class ResultFiles implements AutoCloseable {
    private final List<BufferedWriter> writers = new ArrayList<>();
    private final List<Path> files = new ArrayList<>();

    ResultFiles(FilterChain chain, Path dir) throws IOException {
        Files.createDirectories(dir);
        for (ReplayParts.ResultFile rf : ReplayParts.resultFiles(chain)) {
            Path file = dir.resolve(rf.relativePath());
            Files.createDirectories(file.getParent());
            BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
            ResultKind<?> k = rf.kind();
            if (!k.header().isEmpty()) w.write(k.header() + "\n");
            writers.add(w);
            files.add(file);
            subscribe(rf.stage(), k, w);
        }
    }

    private static <R extends Result> void subscribe(FilterChain.Stage s, ResultKind<R> k, BufferedWriter w) {
        StringBuilder sb = new StringBuilder(256);
        s.filter().results().subscribe(k, r -> {
            sb.setLength(0);
            k.appendRows(r, sb);
            try {
                w.append(sb);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
    }

    /** The files written, in chain order. */
    List<Path> files() { return files; }

    @Override
    public void close() throws IOException {
        IOException first = null;
        for (BufferedWriter w : writers) {
            try { w.close(); } catch (IOException e) { if (first == null) first = e; }
        }
        if (first != null) throw first;
    }

    static Map<String, Object> describe(Path dir, List<Path> files) {
        Map<String, Object> m = new LinkedHashMap<>();
        for (Path f : files) m.put(dir.relativize(f).toString(), f.toFile().length());
        return m;
    }
}
