package io.aerkit.cli;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.Formats;

import java.io.IOException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.PathMatcher;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

/**
 * Turns the inputs a user gives to {@code aerkit run} (files, directories searched recursively,
 * globs such as {@code data/**&#47;*.aedat4}) into recordings, each with the relative path its output
 * folder is named after. In directories, files no reader recognises are skipped and listed; a
 * directory that is itself a recording (an Event Camera Dataset folder) is not descended into.
 */
final class InputExpander {
    /** One recording to replay and the name of its output folder (its path relative to the argument's root). */
    record Input(Path path, String relativeName) { }

    private final List<Input> inputs = new ArrayList<>();
    private final List<Path> skipped = new ArrayList<>();

    List<Input> inputs() { return inputs; }

    /** Files in directories that no reader recognised. */
    List<Path> skipped() { return skipped; }

    void add(String arg) throws IOException {
        if (arg.contains("*") || arg.contains("?") || arg.contains("[") || arg.contains("{")) {
            addGlob(arg);
            return;
        }
        Path p = Path.of(arg);
        if (!Files.exists(p)) throw new NoSuchFileException(arg);
        if (Files.isDirectory(p) && !isRecording(p)) {
            addTree(p, p);
        } else {
            inputs.add(new Input(p, p.getFileName().toString()));
        }
    }

    private void addGlob(String glob) throws IOException {
        // the root is the longest leading part without wildcards
        String[] parts = glob.split("/", -1);
        StringBuilder root = new StringBuilder();
        int i = 0;
        for (; i < parts.length - 1; i++) {
            if (parts[i].matches(".*[*?\\[{].*")) break;
            root.append(parts[i]).append('/');
        }
        Path base = root.length() == 0 ? Path.of(".") : Path.of(root.toString());
        String rest = String.join("/", java.util.Arrays.copyOfRange(parts, i, parts.length));
        PathMatcher m = FileSystems.getDefault().getPathMatcher("glob:" + rest);
        int before = inputs.size();
        if (Files.isDirectory(base)) {
            try (Stream<Path> s = Files.walk(base)) {
                for (Path p : (Iterable<Path>) s.sorted()::iterator) {
                    if (!p.equals(base) && m.matches(base.relativize(p)) && (Files.isRegularFile(p) || isRecording(p))) {
                        inputs.add(new Input(p, base.relativize(p).toString()));
                    }
                }
            }
        }
        if (inputs.size() == before) throw new NoSuchFileException(glob, null, "no file matches");
    }

    private void addTree(Path root, Path dir) throws IOException {
        List<Path> children;
        try (Stream<Path> s = Files.list(dir)) {
            children = s.sorted().toList();
        }
        for (Path c : children) {
            if (Files.isDirectory(c)) {
                if (isRecording(c)) inputs.add(new Input(c, root.relativize(c).toString()));
                else addTree(root, c);
            } else if (Files.isRegularFile(c)) {
                // a file with a recording's extension that no reader recognises is an input that will fail
                // with its reason, not something to skip quietly
                if (isRecording(c) || hasRecordingExtension(c)) inputs.add(new Input(c, root.relativize(c).toString()));
                else skipped.add(c);
            }
        }
    }

    static boolean hasRecordingExtension(Path p) {
        String n = p.getFileName().toString().toLowerCase(java.util.Locale.ROOT);
        for (FormatProvider f : Formats.providers()) {
            for (String e : f.extensions()) if (n.endsWith("." + e)) return true;
        }
        return false;
    }

    /** True when some reader recognises the path (directories: only formats that are folders). */
    static boolean isRecording(Path p) {
        try {
            Formats.detect(p);
            return true;
        } catch (IOException e) {
            return false;
        }
    }
}
