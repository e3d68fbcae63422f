package io.aerkit.io;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import java.util.zip.GZIPOutputStream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * Content detection cannot be fooled: every file and folder in ../shared/data, and text files,
 * scripts and archives, go through {@link Formats#detect}; each is claimed by its own format or
 * by none, never by another. "None" is the clear "not a recording format aerkit knows".
 */
class DetectionClaimsTest {
    @TempDir Path dir;

    /** The format a shared file is in, from its name (as MANIFEST.md describes them), or null for none. */
    static String expectedFormat(Path p) {
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        if (Files.isDirectory(p)) return n.startsWith("rosbag2_") ? "ROSBAG2" : null;
        if (n.endsWith(".aedat4")) return "AEDAT4.0";
        if (n.endsWith("_aedat1.dat")) return "AEDAT1.0";
        if (n.endsWith(".aedat")) return "AEDAT2.0";
        if (n.endsWith(".dat")) return "DAT";
        if (n.endsWith(".evt3.raw") || n.contains("evt3_sample")) return "EVT3";
        if (n.endsWith(".raw")) return "EVT2";
        if (n.endsWith(".bag")) return "ROSBAG1";
        if (n.endsWith(".mcap") || n.endsWith(".db3")) return "ROSBAG2";
        if (n.endsWith(".h5")) return "HDF5";
        return null;   // MANIFEST.md, manifest.json, metadata.yaml, the folders
    }

    private static boolean known(String format) {
        for (FormatProvider f : Formats.providers()) if (f.name().equals(format)) return true;
        return false;
    }

    /** The format detect() names, or null when it says no reader knows the file. */
    private static String detected(Path p) throws IOException {
        try {
            return Formats.detect(p).name();
        } catch (RecordingFormatException e) {
            assertTrue(e.getMessage().startsWith(p.toString()), e.getMessage());
            return null;
        }
    }

    @Test
    void everySharedFileIsClaimedByItsOwnFormatOrByNone() throws IOException {
        Path root = TestData.file(".");
        List<Path> all;
        try (Stream<Path> s = Files.walk(root)) {
            all = s.filter(q -> !q.equals(root)).sorted().toList();
        }
        assertTrue(all.size() > 30, "expected the shared data, found " + all.size() + " entries");
        List<String> wrong = new ArrayList<>();
        int claimed = 0;
        for (Path p : all) {
            String want = expectedFormat(p);
            String got = detected(p);
            if (got != null) claimed++;
            boolean ok = want != null && known(want) ? want.equals(got) : got == null;
            if (!ok) wrong.add(root.relativize(p) + ": expected " + (want != null && known(want) ? want : "none") + ", detected " + got);
        }
        if (!wrong.isEmpty()) fail(String.join("\n", wrong));
        assertTrue(claimed >= 20, "claimed " + claimed);
    }

    @Test
    void notesScriptsArchivesAndOtherBagsAreClaimedByNone() throws IOException {
        Map<String, byte[]> files = new LinkedHashMap<>();
        files.put("notes.txt", "# my notes\nsome text here\n".getBytes(StandardCharsets.UTF_8));
        files.put("notes.dat", "# my notes\nsome text here\n".getBytes(StandardCharsets.UTF_8));
        files.put("long-notes.aedat", ("# a longer note about the recording session\n"
                + "We moved the camera slowly from left to right and back again, twice.\n".repeat(200)).getBytes(StandardCharsets.UTF_8));
        files.put("README.md", "# Title\n\nSome *markdown* with a [link](x.md).\n\n| a | b |\n|---|---|\n| 1 | 2 |\n".getBytes(StandardCharsets.UTF_8));
        files.put("run.py", "# a script\nimport sys\n\nfor i in range(10):\n    print(i, i * i)\n".getBytes(StandardCharsets.UTF_8));
        files.put("run.sh", "#!/usr/bin/env bash\nset -e\necho hello\n".getBytes(StandardCharsets.UTF_8));
        files.put("conf.yaml", "# settings\nwidth: 346\nheight: 260\n".getBytes(StandardCharsets.UTF_8));
        files.put("data.json", "{\"events\": 3, \"x\": [1, 2, 3]}\n".getBytes(StandardCharsets.UTF_8));
        byte[] rosbag = new byte[4096];
        byte[] magic = "#ROSBAG V2.0\n".getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(magic, 0, rosbag, 0, magic.length);
        for (int i = magic.length; i < rosbag.length; i++) rosbag[i] = (byte) (i * 37 + 11);
        files.put("other.bag", rosbag);
        files.put("notes.zip", zip("notes.txt", "# my notes\nsome text here\n"));
        files.put("notes.txt.gz", gzip("# my notes\nsome text here\n"));
        files.put("notes.tar", tar("notes.txt", "# my notes\nsome text here\n"));
        files.put("hash-binary.dat", hashThenBinary());
        List<String> wrong = new ArrayList<>();
        for (Map.Entry<String, byte[]> e : files.entrySet()) {
            Path p = Files.write(dir.resolve(e.getKey()), e.getValue());
            String got = detected(p);
            boolean rosOk = e.getKey().equals("other.bag") && (got == null || got.equals("ROSBAG1"));
            if (got != null && !rosOk) wrong.add(e.getKey() + ": detected " + got);
        }
        // the project's own text files and scripts
        for (String f : new String[] {"README.md", "pom.xml", "aerkit", "docs/formats.md", "docs/architecture.md", "LICENSE"}) {
            Path p = Path.of(f);
            if (!Files.exists(p)) continue;
            String got = detected(p);
            if (got != null) wrong.add(f + ": detected " + got);
        }
        if (!wrong.isEmpty()) fail(String.join("\n", wrong));
    }

    @Test
    void aTwoLineNoteGetsTheClearMessage() throws IOException {
        Path p = Files.write(dir.resolve("notes.dat"), "# my notes\nsome text here\n".getBytes(StandardCharsets.UTF_8));
        RecordingFormatException e = org.junit.jupiter.api.Assertions.assertThrows(RecordingFormatException.class, () -> Formats.detect(p));
        assertTrue(e.getMessage().contains("not a recording format aerkit knows"), e.getMessage());
        assertEquals(0, e.offset());
    }

    /** A '#' line, then bytes whose 6- and 8-byte records have falling times: no jAER body. */
    private static byte[] hashThenBinary() {
        byte[] h = "# exported\n".getBytes(StandardCharsets.US_ASCII);
        byte[] b = new byte[h.length + 6000];
        System.arraycopy(h, 0, b, 0, h.length);
        java.util.Random r = new java.util.Random(7);
        for (int i = h.length; i < b.length; i++) b[i] = (byte) r.nextInt(256);
        return b;
    }

    private static byte[] zip(String name, String text) throws IOException {
        java.io.ByteArrayOutputStream bo = new java.io.ByteArrayOutputStream();
        try (ZipOutputStream z = new ZipOutputStream(bo)) {
            z.putNextEntry(new ZipEntry(name));
            z.write(text.getBytes(StandardCharsets.UTF_8));
            z.closeEntry();
        }
        return bo.toByteArray();
    }

    private static byte[] gzip(String text) throws IOException {
        java.io.ByteArrayOutputStream bo = new java.io.ByteArrayOutputStream();
        try (OutputStream z = new GZIPOutputStream(bo)) {
            z.write(text.getBytes(StandardCharsets.UTF_8));
        }
        return bo.toByteArray();
    }

    /** A one-entry ustar archive (512-byte header, data padded to 512, two zero blocks). */
    private static byte[] tar(String name, String text) {
        byte[] data = text.getBytes(StandardCharsets.UTF_8);
        byte[] t = new byte[512 + ((data.length + 511) / 512) * 512 + 1024];
        byte[] nb = name.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(nb, 0, t, 0, nb.length);
        put(t, 100, "0000644\0");
        put(t, 108, "0000000\0");
        put(t, 116, "0000000\0");
        put(t, 124, String.format("%011o\0", data.length));
        put(t, 136, "00000000000\0");
        put(t, 148, "        ");
        t[156] = '0';
        put(t, 257, "ustar\0");
        put(t, 263, "00");
        int sum = 0;
        for (int i = 0; i < 512; i++) sum += t[i] & 0xFF;
        put(t, 148, String.format("%06o\0 ", sum));
        System.arraycopy(data, 0, t, 512, data.length);
        return t;
    }

    private static void put(byte[] b, int at, String s) {
        byte[] x = s.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(x, 0, b, at, x.length);
    }
}
