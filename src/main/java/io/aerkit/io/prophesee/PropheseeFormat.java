package io.aerkit.io.prophesee;

import io.aerkit.io.FormatProvider;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Common part of the three Prophesee providers: all start with a {@code %} header and are
 * recognised from it (and, for DAT, from the type and size bytes after it).
 */
abstract class PropheseeFormat implements FormatProvider {
    /** DAT event types holding CD records (Event2d in old files, EventCD in new ones). */
    static final int DAT_EVENT2D = 0;
    static final int DAT_EVENT_CD = 12;

    static PropheseeHeader header(byte[] head) { return PropheseeHeader.parse(head, head.length); }

    /** True when the bytes after a DAT header are a plausible type/size pair. */
    static boolean datTypeAndSize(byte[] head, PropheseeHeader h) {
        int at = h.length();
        if (h.lines() == 0 || at + 2 > head.length) return false;
        int type = head[at] & 0xFF;
        int size = head[at + 1] & 0xFF;
        return (type == DAT_EVENT2D || type == DAT_EVENT_CD) && size == 8;
    }

    static byte[] readHead(Path path) throws IOException {
        try (InputStream in = Files.newInputStream(path)) {
            return in.readNBytes(HEAD_BYTES);
        }
    }

    private static final int HEAD_BYTES = PropheseeHeader.MAX_HEADER_BYTES + 2;

    /** True when the file ends inside a '%' header line: a line runs to the end of the head, and the head is the whole file. */
    static boolean endsInHeader(Path path, byte[] head, PropheseeHeader h) {
        if (h.cutLineAt() < 0) return false;
        try {
            return Files.size(path) == head.length;
        } catch (IOException e) {
            return false;
        }
    }

    /** The header of a file, refused with a clear error when the file ends inside it. */
    static PropheseeHeader completeHeader(Path path, byte[] head) throws RecordingFormatException {
        PropheseeHeader h = header(head);
        if (endsInHeader(path, head, h)) {
            throw RecordingFormatException.truncated(path, head.length, "truncated: the file ends inside its '%' header (the line at byte "
                    + h.cutLineAt() + " has no newline)");
        }
        return h;
    }

    /** True for a header with DAT's own lines ({@code % Data file containing ...}, {@code % Version ...}) and no EVT version. */
    static boolean datHeader(PropheseeHeader h) {
        return h.evtVersion() == null && (h.fields().containsKey("data") || h.fields().containsKey("version"));
    }

    @Override
    public List<String> extensions() { return List.of(); }

    /** EVT 2.0 RAW files. */
    public static final class Evt2 extends PropheseeFormat {
        @Override public String name() { return "EVT2"; }
        @Override public List<String> extensions() { return List.of("raw"); }

        @Override
        public int probe(Path path, byte[] head) {
            PropheseeHeader h = header(head);
            String v = h.evtVersion();
            if ("2.0".equals(v)) return 100;
            if (v == null && h.lines() > 0 && h.camera().toLowerCase().contains("gen3") && !datTypeAndSize(head, h)) return 50;
            // recognised only to say clearly what is wrong: EVT 2.1 and other EVT versions are not
            // read, and a file cut inside a '%' header that names no format yet is truncated
            if (v != null && !"3.0".equals(v)) return 10;
            if (v == null && endsInHeader(path, head, h) && !datHeader(h)) return 5;
            return 0;
        }

        @Override
        public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
            PropheseeHeader h = completeHeader(path, readHead(path));
            String v = h.evtVersion();
            if ("2.1".equals(v)) {
                throw new RecordingFormatException(path, 0, "EVT 2.1 (64-bit vectorised words) is not supported; only EVT 2.0 and 3.0");
            }
            if (!"2.0".equals(v) && v != null) {
                throw new RecordingFormatException(path, 0, "EVT version '" + v + "' is not one aerkit reads (it reads EVT 2.0 and 3.0)");
            }
            return new PropheseeReader(path, options, name(), new Evt2Decoder(), h, h.length());
        }
    }

    /** EVT 3.0 RAW files. */
    public static final class Evt3 extends PropheseeFormat {
        @Override public String name() { return "EVT3"; }
        @Override public List<String> extensions() { return List.of("raw"); }

        @Override
        public int probe(Path path, byte[] head) {
            PropheseeHeader h = header(head);
            String v = h.evtVersion();
            if ("3.0".equals(v)) return 100;
            if (v == null && h.lines() > 0 && h.camera().toLowerCase().contains("gen4") && !datTypeAndSize(head, h)) return 50;
            return 0;
        }

        @Override
        public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
            PropheseeHeader h = completeHeader(path, readHead(path));
            return new PropheseeReader(path, options, name(), new Evt3Decoder(), h, h.length());
        }
    }

    /** DAT files: header, one type byte, one size byte, then 8-byte records. */
    public static final class Dat extends PropheseeFormat {
        @Override public String name() { return "DAT"; }
        @Override public List<String> extensions() { return List.of("dat"); }

        @Override
        public int probe(Path path, byte[] head) {
            PropheseeHeader h = header(head);
            if (h.evtVersion() != null) return 0;
            if (datTypeAndSize(head, h)) return datHeader(h) ? 90 : 60;
            // DAT's header with an impossible type or size byte after it (or cut short): recognised
            // so that the reader says which
            return datHeader(h) ? 40 : 0;
        }

        @Override
        public RecordingReader openReader(Path path, ReadOptions options) throws IOException {
            byte[] head = readHead(path);
            PropheseeHeader h = completeHeader(path, head);
            int at = h.length();
            if (at + 2 > head.length) {
                throw RecordingFormatException.truncated(path, at, "truncated: expected the DAT event type and size bytes after the header");
            }
            int type = head[at] & 0xFF;
            int size = head[at + 1] & 0xFF;
            if (type != DAT_EVENT2D && type != DAT_EVENT_CD) {
                throw new RecordingFormatException(path, at, "DAT event type " + type
                        + " is not one aerkit reads (expected 0 = Event2d or 12 = EventCD)");
            }
            if (size != 8) {
                throw new RecordingFormatException(path, at + 1, "impossible DAT record size " + size + " for CD events (expected 8)");
            }
            return new PropheseeReader(path, options, name(), new DatDecoder(), h, at + 2);
        }
    }
}
