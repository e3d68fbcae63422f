package io.aerkit.cli;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.Json;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;

import static io.aerkit.cli.CliTest.cli;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * {@code aerkit run} on recordings cut short, in every format: the complete part is a result with
 * status truncated, the offset of the cut record and the number of complete events (counted here
 * from the bytes, independently of the readers), exit 0, and 1 with --strict; a file with no
 * complete event fails; an AEDAT 4.0 file cut inside its data table lost nothing (ok, a note).
 */
class TruncatedRecordingsTest {
    private static final Path SHARED = Path.of("../shared/data");

    @TempDir
    Path tmp;

    private int runs;

    /** Runs the chain over {@code input} with and without --strict; returns the summary (the same both times). */
    @SuppressWarnings("unchecked")
    private Map<String, Object> run(Path input, int code, int strictCode) throws IOException {
        Map<String, Object> s = null;
        for (boolean strict : new boolean[]{false, true}) {
            Path out = tmp.resolve("out" + runs++);
            List<String> args = new ArrayList<>(List.of("run", "-i", input.toString(), "--chain", "ba", "--out", out.toString(), "-q", "--no-plots"));
            if (strict) args.add("--strict");
            CliTest.Out r = cli(args.toArray(new String[0]));
            assertEquals(strict ? strictCode : code, r.code(), input + (strict ? " --strict" : "") + "\n" + r.out() + r.err());
            Map<String, Object> now = (Map<String, Object>) Json.read(out.resolve("summary.json"));
            if (s != null) assertEquals(s.get("truncation"), now.get("truncation"));
            s = now;
            if ("truncated".equals(s.get("status"))) {
                assertTrue(r.out().contains("truncated at byte "), r.out());
                assertTrue(Files.isRegularFile(out.resolve("summary.json")));
            }
        }
        return s;
    }

    /** Asserts status truncated at {@code offset} with {@code events} complete events read, exit 0, and 1 with --strict. */
    @SuppressWarnings("unchecked")
    private Map<String, Object> assertTruncated(Path input, long offset, long events) throws IOException {
        Map<String, Object> s = run(input, 0, 1);
        assertEquals("truncated", s.get("status"), input.toString());
        Map<String, Object> t = (Map<String, Object>) s.get("truncation");
        assertEquals(offset, t.get("offset"), input + ": " + t);
        assertEquals(events, t.get("events_read"), input + ": " + t);
        assertEquals(events, s.get("events"), input.toString());
        assertTrue(t.get("reason") instanceof String r && !r.isBlank(), t.toString());
        return t;
    }

    private Path cut(byte[] whole, long length, String name) throws IOException {
        return Files.write(tmp.resolve(name), Arrays.copyOf(whole, (int) length));
    }

    // ---- AEDAT 4.0 -------------------------------------------------------------------------

    /** Event counts of the packets written: one EVTS packet per batch. */
    private static final int[] PACKET_EVENTS = {1200, 1500, 1800, 2100, 2400, 2700, 3000, 3300};

    /** Writes an LZ4 AEDAT 4.0 file with one event packet per entry of PACKET_EVENTS. */
    private Path aedat4() throws IOException {
        Path p = tmp.resolve("whole.aedat4");
        SensorGeometry g = new SensorGeometry(240, 180, "DAVIS240");
        long t = 1000;
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(p, new WriteOptions(g, "LZ4"))) {
            for (int n : PACKET_EVENTS) {
                Batch b = new Batch();
                for (int i = 0; i < n; i++) b.events().add(t += 7, (i * 31) % 240, (i * 17) % 180, i % 3 == 0);
                w.write(b);
            }
        }
        return p;
    }

    /** Offsets of the packet headers (int32 stream, int32 size, payload), walked from the IOHeader; the last is where the data table starts. */
    private static long[] packetStarts(byte[] f, int packets) {
        ByteBuffer b = ByteBuffer.wrap(f).order(ByteOrder.LITTLE_ENDIAN);
        long[] at = new long[packets + 1];
        at[0] = 14 + 4 + b.getInt(14); // "#!AER-DAT4.0\r\n", the IOHeader's length, the IOHeader
        for (int k = 0; k < packets; k++) {
            assertEquals(0, b.getInt((int) at[k]), "packet " + k + " is of the events stream");
            at[k + 1] = at[k] + 8 + b.getInt((int) at[k] + 4);
        }
        return at;
    }

    private static long eventsBefore(int packet) {
        long n = 0;
        for (int k = 0; k < packet; k++) n += PACKET_EVENTS[k];
        return n;
    }

    @Test
    void aedat4CutInsideAPacketIsTruncatedAtThatPacket() throws IOException {
        byte[] whole = Files.readAllBytes(aedat4());
        long[] at = packetStarts(whole, PACKET_EVENTS.length);
        for (int k : new int[]{1, 4, 7}) {
            long inside = at[k] + 8 + (at[k + 1] - at[k] - 8) / 2;
            assertTruncated(cut(whole, inside, "in_packet_" + k + ".aedat4"), at[k], eventsBefore(k));
            // inside the packet's 8-byte header
            assertTruncated(cut(whole, at[k] + 5, "in_header_" + k + ".aedat4"), at[k], eventsBefore(k));
        }
        // between two packets, the data table still to come: the cut is at the end of the file
        Map<String, Object> t = assertTruncated(cut(whole, at[3], "between.aedat4"), at[3], eventsBefore(3));
        assertTrue(((String) t.get("reason")).contains("before the data table"), t.toString());
    }

    @Test
    @SuppressWarnings("unchecked")
    void aedat4CutInsideItsDataTableLostNothing() throws IOException {
        byte[] whole = Files.readAllBytes(aedat4());
        long[] at = packetStarts(whole, PACKET_EVENTS.length);
        long table = at[PACKET_EVENTS.length];
        assertTrue(whole.length > table + 8, "the data table follows the packets");
        for (long c : new long[]{table, table + 3, (table + whole.length) / 2, whole.length - 1}) {
            Map<String, Object> s = run(cut(whole, c, "table_" + c + ".aedat4"), 0, 0);
            assertEquals("ok", s.get("status"), "cut at " + c + " of a table at " + table + ": " + s);
            assertEquals(eventsBefore(PACKET_EVENTS.length), s.get("events"));
            assertNull(s.get("truncation"));
            assertTrue(((String) s.get("note")).contains("index is missing"), String.valueOf(s.get("note")));
        }
        Map<String, Object> s = run(aedat4(), 0, 0);
        assertEquals("ok", s.get("status"));
        assertNull(s.get("note"), "an uncut file has no note");
    }

    /**
     * A damaged IOHeader whose data table position points at a packet (not a table cut short) loses
     * the packets after it: a failure naming the damage, never "ok, no events lost".
     */
    @Test
    void aedat4TablePositionPointingAtAPacketIsAFailure() throws IOException {
        byte[] whole = Files.readAllBytes(aedat4());
        long[] at = packetStarts(whole, PACKET_EVENTS.length);
        long table = at[PACKET_EVENTS.length];
        long wrong = at[PACKET_EVENTS.length / 2];
        byte[] want = java.nio.ByteBuffer.allocate(8).order(java.nio.ByteOrder.LITTLE_ENDIAN).putLong(table).array();
        int found = -1;
        for (int i = 0; i + 8 <= at[0]; i++) {
            if (Arrays.equals(whole, i, i + 8, want, 0, 8)) {
                assertEquals(-1, found, "the table position appears once in the IOHeader");
                found = i;
            }
        }
        assertTrue(found >= 0, "the IOHeader holds the table position " + table);
        byte[] damaged = whole.clone();
        java.nio.ByteBuffer.wrap(damaged).order(java.nio.ByteOrder.LITTLE_ENDIAN).putLong(found, wrong);
        Path p = Files.write(tmp.resolve("table_at_packet.aedat4"), damaged);
        Map<String, Object> s = run(p, 1, 1);
        assertEquals("failed", s.get("status"), String.valueOf(s));
        assertTrue(String.valueOf(s.get("error")).contains("looks like a packet header"), String.valueOf(s));
    }

    @Test
    void aFileWithNoCompleteEventStaysAFailure() throws IOException {
        byte[] whole = Files.readAllBytes(aedat4());
        long[] at = packetStarts(whole, PACKET_EVENTS.length);
        Path p = cut(whole, at[0] + 8 + 100, "first_packet.aedat4");
        for (String strict : new String[]{null, "--strict"}) {
            List<String> args = new ArrayList<>(List.of("run", "-i", p.toString(), "--chain", "ba", "--out", tmp.resolve("f").toString(), "-q"));
            if (strict != null) args.add(strict);
            CliTest.Out r = cli(args.toArray(new String[0]));
            assertEquals(1, r.code(), r.out() + r.err());
            assertTrue(r.err().contains(p + ": byte " + at[0]), r.err());
        }
        @SuppressWarnings("unchecked")
        Map<String, Object> s = (Map<String, Object>) Json.read(tmp.resolve("f/summary.json"));
        assertEquals("failed", s.get("status"));
    }

    @Test
    @SuppressWarnings("unchecked")
    void batchTableAndFinalLineSayTruncated() throws IOException {
        byte[] whole = Files.readAllBytes(aedat4());
        long[] at = packetStarts(whole, PACKET_EVENTS.length);
        Path in = tmp.resolve("in");
        Files.createDirectories(in);
        Files.write(in.resolve("whole.aedat4"), whole);
        Files.write(in.resolve("cut.aedat4"), Arrays.copyOf(whole, (int) at[5] + 20));
        for (boolean strict : new boolean[]{false, true}) {
            Path out = tmp.resolve(strict ? "bs" : "b");
            CliTest.Out r = strict ? cli("run", in.toString(), "--chain", "ba", "--out", out.toString(), "-q", "--no-plots", "--strict")
                    : cli("run", in.toString(), "--chain", "ba", "--out", out.toString(), "-q", "--no-plots");
            assertEquals(strict ? 1 : 0, r.code(), r.out() + r.err());
            String row = r.out().lines().filter(l -> l.startsWith("cut.aedat4")).findFirst().orElseThrow();
            assertTrue(row.matches("cut\\.aedat4 +truncated +" + String.format(java.util.Locale.ROOT, "%,d", eventsBefore(5)) + " .*truncated at byte " + at[5] + ": .*"), row);
            assertTrue(r.out().contains("2 files, 0 failed, 1 truncated, " + String.format(java.util.Locale.ROOT, "%,d", eventsBefore(8) + eventsBefore(5)) + " events"), r.out());
            Map<String, Object> all = (Map<String, Object>) Json.read(out.resolve("summary.json"));
            assertEquals(1L, all.get("truncated"));
            assertEquals(0L, all.get("failed"));
        }
    }

    // ---- AEDAT 2.0 and 3.1 -----------------------------------------------------------------

    @Test
    void aedat2CutInsideARecord() throws IOException {
        Path real = SHARED.resolve("real/dvs128_moving_dark_box_aedat2.aedat");
        assumeTrue(Files.exists(real), "skipped: ../shared/data is absent");
        byte[] whole = Files.readAllBytes(real);
        int header = 216; // MANIFEST.md: header_bytes 216, 8-byte records, every record an event
        for (int records : new int[]{1, 1000, 123_457}) {
            assertTruncated(cut(whole, header + 8L * records + 3, "a2_" + records + ".aedat"), header + 8L * records, records);
        }
    }

    /** An AEDAT 3.1 file of two polarity packets (cAER layout: 28-byte packet header, 8-byte events). */
    private static byte[] aedat3(int first, int second) {
        byte[] head = ("#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: DAVIS240C\r\n#!END-HEADER\r\n").getBytes(StandardCharsets.US_ASCII);
        ByteBuffer b = ByteBuffer.allocate(head.length + 2 * 28 + 8 * (first + second)).order(ByteOrder.LITTLE_ENDIAN);
        b.put(head);
        int ts = 100;
        for (int n : new int[]{first, second}) {
            b.putShort((short) 1).putShort((short) 1).putInt(8).putInt(4).putInt(0).putInt(n).putInt(n).putInt(n);
            for (int i = 0; i < n; i++) b.putInt(((i % 240) << 17) | ((i % 180) << 2) | ((i & 1) << 1) | 1).putInt(ts += 3);
        }
        return b.array();
    }

    @Test
    void aedat3CutInsideAPacket() throws IOException {
        byte[] whole = aedat3(500, 700);
        int second = whole.length - 28 - 8 * 700;
        // 300 complete events of the second packet and 5 bytes of the next
        assertTruncated(cut(whole, second + 28 + 8 * 300 + 5, "a3.aedat"), second, 500 + 300);
        // inside the second packet's header
        assertTruncated(cut(whole, second + 11, "a3h.aedat"), second, 500);
    }

    // ---- Prophesee EVT 2.0, EVT 3.0, DAT ----------------------------------------------------

    /** Where the data of a Prophesee file starts: after its '%' lines (and, for DAT, the type and size bytes). */
    private static int dataStart(byte[] f, boolean dat) {
        int p = 0;
        while (p < f.length && f[p] == '%') {
            while (f[p] != '\n') p++;
            p++;
        }
        return dat ? p + 2 : p;
    }

    /** Events in the complete EVT 2.0 words before {@code end}: CD_OFF (0x0) and CD_ON (0x1) words. */
    private static long evt2Events(byte[] f, int start, long end) {
        ByteBuffer b = ByteBuffer.wrap(f).order(ByteOrder.LITTLE_ENDIAN);
        long n = 0;
        for (int p = start; p + 4 <= end; p += 4) {
            int type = b.getInt(p) >>> 28;
            if (type == 0x0 || type == 0x1) n++;
        }
        return n;
    }

    /** Events in the complete EVT 3.0 words before {@code end}: EVT_ADDR_X one, VECT_12 and VECT_8 one per set bit. */
    private static long evt3Events(byte[] f, int start, long end) {
        ByteBuffer b = ByteBuffer.wrap(f).order(ByteOrder.LITTLE_ENDIAN);
        long n = 0;
        for (int p = start; p + 2 <= end; p += 2) {
            int w = b.getShort(p) & 0xFFFF;
            switch (w >>> 12) {
                case 0x2 -> n++;
                case 0x4 -> n += Integer.bitCount(w & 0xFFF);
                case 0x5 -> n += Integer.bitCount(w & 0xFF);
                default -> { }
            }
        }
        return n;
    }

    @Test
    void evt2Evt3AndDatCutInsideAWord() throws IOException {
        Path conf = SHARED.resolve("conformance");
        assumeTrue(Files.isDirectory(conf), "skipped: ../shared/data is absent");
        // MANIFEST.md: each holds the first 20,000 events of the DAVIS recording
        byte[] evt2 = Files.readAllBytes(conf.resolve("faery_davis346_20k.evt2.raw"));
        int s2 = dataStart(evt2, false);
        assertEquals(20_000, evt2Events(evt2, s2, evt2.length), "the word count agrees with the manifest");
        long c2 = s2 + 4L * 9_001 + 2;
        assertTruncated(cut(evt2, c2, "e2.raw"), s2 + 4L * 9_001, evt2Events(evt2, s2, c2));

        byte[] evt3 = Files.readAllBytes(conf.resolve("faery_davis346_20k.evt3.raw"));
        int s3 = dataStart(evt3, false);
        assertEquals(20_000, evt3Events(evt3, s3, evt3.length), "the word count agrees with the manifest");
        long c3 = s3 + 2L * 12_345 + 1;
        assertTruncated(cut(evt3, c3, "e3.raw"), s3 + 2L * 12_345, evt3Events(evt3, s3, c3));

        byte[] dat = Files.readAllBytes(conf.resolve("faery_davis346_20k.dat"));
        int sd = dataStart(dat, true);
        assertEquals(20_000 * 8, dat.length - sd, "8-byte CD records");
        assertTruncated(cut(dat, sd + 8L * 7_777 + 5, "d.dat"), sd + 8L * 7_777, 7_777);
    }

    // ---- Event Camera Dataset ---------------------------------------------------------------

    @Test
    @SuppressWarnings("unchecked")
    void ecdWithEventsTxtCutMidLine() throws IOException {
        Path ecd = tmp.resolve("ecd");
        CliTest.Out c = cli("convert", "test-data/default.aedat4", ecd.toString(), "--format", "ECD");
        assertEquals(0, c.code(), c.err());
        Path events = ecd.resolve("events.txt");
        byte[] text = Files.readAllBytes(events);
        // the start of line 5001 (a line per event) and half of it
        int lineStart = 0;
        for (int line = 1; line < 5001; line++) {
            while (text[lineStart] != '\n') lineStart++;
            lineStart++;
        }
        int lineEnd = lineStart;
        while (text[lineEnd] != '\n') lineEnd++;
        Files.write(events, Arrays.copyOf(text, (lineStart + lineEnd) / 2));
        Map<String, Object> t = assertTruncated(ecd, lineStart, 5000);
        assertEquals(5001L, t.get("line"));
        assertEquals(events.toString(), t.get("file"));
        assertFalse(((String) t.get("reason")).contains("line 5001"), "the line is a member of its own: " + t);
    }
}
