package io.aerkit.io.text;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;

/**
 * aerkit's CSV event layout (version 1):
 * <pre>
 * # aerkit CSV 1
 * # width=346 height=260 camera=DAVIS346
 * t_us,x,y,p
 * 1633953690975950,218,15,1
 * </pre>
 * {@code #} comment lines, of which one may carry {@code width=}, {@code height=} and
 * {@code camera=} (the rest of that line); the column header {@code t_us,x,y,p}; then one event
 * per line: integer µs, x, y, polarity 1 = ON / 0 = OFF. Without width and height the reader takes
 * the size from the largest coordinates. Events only: frames, IMU and triggers are not written
 * (counted in {@link Writer#skipped()}).
 */
public final class CsvFormat implements FormatProvider {
    static final String MAGIC = "# aerkit CSV 1";
    static final String COLUMNS = "t_us,x,y,p";

    @Override public String name() { return "CSV"; }
    @Override public List<String> extensions() { return List.of("csv"); }
    @Override public boolean canWrite() { return true; }

    @Override
    public int probe(Path path, byte[] head) {
        String text = new String(head, 0, Math.min(head.length, 4096), StandardCharsets.US_ASCII);
        if (text.startsWith(MAGIC)) return 100;
        for (String line : text.split("\n")) {
            String l = line.strip();
            if (l.isEmpty() || l.startsWith("#")) continue;
            if (l.equals(COLUMNS)) return 95;
            return l.matches("-?[0-9]+\\s*,\\s*[0-9]+\\s*,\\s*[0-9]+\\s*,\\s*-?[01]") ? 40 : 0;
        }
        return 0;
    }

    @Override
    public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
        return new Reader(path, options);
    }

    @Override
    public RecordingWriter openWriter(Path path, WriteOptions options) throws IOException {
        return new Writer(path, options.geometry());
    }

    /** Reads the layout above; comment and column header lines are parsed at open. */
    public static final class Reader extends TextEventReader {
        Reader(Path path, ReadOptions options) throws IOException {
            super(path, options, path, ',', false);
            try {
                initGeometry(headerGeometry(path), "");
            } catch (IOException | RuntimeException e) {
                events.close();
                throw e;
            }
        }

        @Override public String format() { return "CSV"; }

        private static SensorGeometry headerGeometry(Path path) throws IOException {
            int w = -1;
            int h = -1;
            String camera = "";
            try (LineScanner s = new LineScanner(path)) {
                while (s.next()) {
                    if (s.isBlank()) continue;
                    String line = s.text().strip();
                    if (!line.startsWith("#")) break;
                    if (!line.contains("width=") && !line.contains("height=")) continue;
                    for (String part : line.substring(1).strip().split("\\s+")) {
                        if (part.startsWith("width=")) w = dim(s, part);
                        else if (part.startsWith("height=")) h = dim(s, part);
                    }
                    int c = line.indexOf("camera=");
                    if (c >= 0) camera = line.substring(c + 7).strip();
                    if (w < 0 || h < 0) throw s.error("the header gives only one of width= and height=");
                    return new SensorGeometry(w, h, camera);
                }
            }
            return null;
        }

        private static int dim(LineScanner s, String part) throws RecordingFormatException {
            String v = part.substring(part.indexOf('=') + 1);
            try {
                int d = Integer.parseInt(v);
                if (d <= 0 || d > 32767) throw s.error("impossible sensor size '" + part + "'");
                return d;
            } catch (NumberFormatException e) {
                throw s.error("'" + part + "' is not an integer size");
            }
        }
    }

    /** Writes the layout above. */
    public static final class Writer implements RecordingWriter {
        private final TextOut out;
        private final DropCounts skipped = new DropCounts();

        Writer(Path path, SensorGeometry g) throws IOException {
            out = new TextOut(path);
            out.text(MAGIC).newline();
            out.text("# width=").num(g.width()).text(" height=").num(g.height());
            if (!g.camera().isEmpty()) out.text(" camera=").text(g.camera());
            out.newline().text(COLUMNS).newline();
        }

        /** Frames, IMU samples and triggers given to the writer, which CSV does not hold. */
        @Override
        public DropCounts skipped() { return skipped; }

        @Override
        public void write(Batch batch) throws IOException {
            EventPacket e = batch.events();
            long[] ts = e.timestamps();
            short[] xs = e.xs();
            short[] ys = e.ys();
            byte[] ps = e.polarities();
            for (int i = e.offset(), end = e.offset() + e.size(); i < end; i++) {
                out.num(ts[i]).ch(',').num(xs[i]).ch(',').num(ys[i]).ch(',').num(ps[i]).newline();
            }
            skipped.add("frames", batch.frames().size());
            skipped.add("imu", batch.imu().size());
            skipped.add("triggers", batch.triggers().size());
        }

        @Override
        public void close() throws IOException { out.close(); }
    }
}
