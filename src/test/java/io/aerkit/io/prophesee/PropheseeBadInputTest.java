package io.aerkit.io.prophesee;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Truncated files, corrupt headers, impossible values. */
class PropheseeBadInputTest {
    @TempDir Path dir;

    /** Cutting a file inside a word returns the events of every whole word, then a truncation error at that word. */
    @ParameterizedTest
    @CsvSource({"real/faery_evt2.raw, 166, 4, 1000003", "real/expelliarmus_evt3_sample.raw, 166, 2, 300001",
            "conformance/faery_davis346_20k.dat, 61, 8, 80004"})
    void truncatedFileYieldsEveryCompleteEventThenAnError(String file, int headerBytes, int word, int cut) throws Exception {
        byte[] all = Files.readAllBytes(TestData.file(file));
        int whole = headerBytes + (cut - headerBytes) / word * word;
        Path aligned = dir.resolve("aligned" + file.substring(file.lastIndexOf('.')));
        Path broken = dir.resolve("broken" + file.substring(file.lastIndexOf('.')));
        Files.write(aligned, Arrays.copyOf(all, whole));
        Files.write(broken, Arrays.copyOf(all, cut));
        EventPacket expected;
        try (RecordingReader r = Formats.open(aligned)) {
            expected = TestData.readAll(r);
        }
        assertTrue(expected.size() > 1000);
        EventPacket got = new EventPacket();
        try (RecordingReader r = Formats.open(broken)) {
            Batch b = new Batch();
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> {
                while (r.read(b)) got.addAll(b.events());
            });
            assertEquals(whole, e.offset());
            assertTrue(e.getMessage().contains("truncated") && e.getMessage().contains(broken.toString()), e.getMessage());
            assertTrue(e.getMessage().contains("byte " + whole), e.getMessage());
        }
        assertTrue(expected.contentEquals(got), "events before the damage");
    }

    @Test
    void corruptGeometryLineIsNamed() throws Exception {
        Path f = evt2File("% evt 2.0\n% geometry 64xq\n", words(0x80000001, 0x10000000));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("corrupt header line '% geometry 64xq'"), e.getMessage());
        assertEquals(10, e.offset(), "the offset of the geometry line");
    }

    /** A file cut inside its '%' header is truncated, wherever the cut falls, and says so. */
    @ParameterizedTest
    @CsvSource({"real/expelliarmus_evt3_sample.raw, 5", "real/expelliarmus_evt3_sample.raw, 100", "real/expelliarmus_evt3_sample.raw, 165",
            "real/faery_evt2.raw, 150", "conformance/faery_davis346_20k.evt3.raw, 60", "conformance/faery_davis346_20k.dat, 30"})
    void fileCutInsideItsHeaderIsTruncated(String file, int cut) throws Exception {
        byte[] all = Files.readAllBytes(TestData.file(file));
        Path broken = dir.resolve("cut" + file.substring(file.lastIndexOf('.')));
        Files.write(broken, Arrays.copyOf(all, cut));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(broken).close());
        assertTrue(e.getMessage().contains("truncated: the file ends inside its '%' header"), e.getMessage());
        assertEquals(cut, e.offset());
    }

    /** Data that starts with '%' is not taken for a cut header line when it holds bytes no header line has. */
    @Test
    void dataStartingWithAPercentByteIsStillData() throws Exception {
        // an EVT2 CD word whose low byte is '%', then a TIME_HIGH word (high byte 0x80)
        Path f = evt2File("% evt 2.0\n% geometry 1280x720\n", new byte[] {0x25, 0x25, 0x25, (byte) 0x80, 0x41, 0x2a, 0x49, 0x09});
        try (RecordingReader r = Formats.open(f)) {
            assertEquals(1, TestData.readAll(r).size());
        }
    }

    /** A long text file of '%' lines is no recording, whatever its length (the probe sees only its start). */
    @Test
    void aLongTextFileOfPercentLinesIsNoRecording() throws Exception {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < 5000; i++) b.append("% comment line ").append(i).append('\n');
        Path f = Files.writeString(dir.resolve("p.txt"), b);
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("not a recording format aerkit knows"), e.getMessage());
    }

    @Test
    void evtVersionWithoutItsMinorDigitIsRead() throws Exception {
        Path f = Files.write(dir.resolve("e3.raw"), "% evt 3\n% geometry 64x48\n".getBytes(StandardCharsets.US_ASCII));
        try (RecordingReader r = Formats.open(f)) {
            assertEquals("EVT3", r.format());
        }
    }

    @Test
    void otherEvtVersionsAreRefusedByName() throws Exception {
        for (String line : new String[] {"% evt 290", "% format EVT4;width=64;height=48"}) {
            Path f = evt2File(line + "\n% geometry 64x48\n", words(0x80000001, 0x10000000));
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
            assertTrue(e.getMessage().contains("EVT version '" + (line.contains("290") ? "290" : "EVT4") + "' is not one aerkit reads"), e.getMessage());
        }
    }

    @Test
    void headerOnlyFilesHaveNoEvents() throws Exception {
        Path f = evt2File("% evt 2.0\n% geometry 64x48\n", new byte[0]);
        try (RecordingReader r = Formats.open(f)) {
            assertEquals(0, TestData.readAll(r).size());
            r.seek(100);
            assertEquals(false, r.read(new Batch()));
        }
        Path d = dir.resolve("empty.dat");
        Files.write(d, concat("% Version 2\n% Width 8\n% Height 8\n".getBytes(StandardCharsets.US_ASCII), new byte[] {12, 8}));
        try (RecordingReader r = Formats.open(d)) {
            assertEquals("DAT", r.format());
            assertEquals(0, TestData.readAll(r).size());
        }
    }

    @Test
    void evt21IsRefusedByName() throws Exception {
        Path f = evt2File("% evt 2.1\n% geometry 64x48\n", words(0x80000001, 0x10000000));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("EVT 2.1") && e.getMessage().contains("not supported"), e.getMessage());
    }

    @Test
    void impossibleSensorSizeInHeader() throws Exception {
        Path f = evt2File("% evt 2.0\n% format EVT2;width=0;height=480\n", words(0x80000001));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("impossible sensor size 0x480"), e.getMessage());
    }

    @Test
    void corruptT0() throws Exception {
        Path f = evt2File("% evt 2.0\n% geometry 64x48\n% t0 12abc\n", words(0x80000001));
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(f).close());
        assertTrue(e.getMessage().contains("t0 12abc"), e.getMessage());
    }

    @Test
    void datWithUnknownTypeOrImpossibleSize() throws Exception {
        Path typeBad = dir.resolve("t.dat");
        Files.write(typeBad, concat("% Version 2\n% Width 10\n% Height 10\n".getBytes(StandardCharsets.US_ASCII), new byte[] {7, 8}));
        // found by detection from DAT's header lines, so the reader names what is wrong
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(typeBad).close());
        assertTrue(e.getMessage().contains("DAT event type 7"), e.getMessage());
        Path sizeBad = dir.resolve("s.dat");
        for (int size : new int[] {0, 7}) {
            Files.write(sizeBad, concat("% Version 2\n".getBytes(StandardCharsets.US_ASCII), new byte[] {12, (byte) size}));
            e = assertThrows(RecordingFormatException.class, () -> Formats.open(sizeBad).close());
            assertTrue(e.getMessage().contains("impossible DAT record size " + size), e.getMessage());
        }
    }

    /**
     * Out-of-sensor coordinates, events before any TIME_HIGH and OTHERS words are counted, never lost
     * silently; triggers keep their stored time (only events are clamped).
     */
    @Test
    void evt2DropsAreCountedByReason() throws Exception {
        int cd = (1 << 28) | (5 << 22) | (10 << 11) | 7;       // ON at x=10 y=7, lsb 5
        int outside = (1 << 28) | (100 << 11) | 7;              // x=100 on a 64-wide sensor
        Path f = evt2File("% evt 2.0\n% geometry 64x48\n", words(cd, 0x80000002, cd, outside, 0xE0000000, 0xF0000000,
                0xA0000001 | (3 << 22), 0x40000000));
        try (RecordingReader r = Formats.open(f)) {
            Batch b = new Batch();
            assertTrue(r.read(b));
            assertEquals(1, b.events().size());
            assertEquals((2L << 6) | 5, b.events().t(0));
            assertEquals(1, b.triggers().size());
            assertEquals((2L << 6) | 3, b.triggers().t(0));
            assertEquals(1, r.dropped().get("before_time_high"));
            assertEquals(1, r.dropped().get("outside_sensor"));
            assertEquals(2, r.dropped().get("skipped_words"));
            assertEquals(1, r.dropped().get("unknown_words"));
        }
    }

    @Test
    void datImpossiblePolarityIsCounted() throws Exception {
        ByteBuffer rec = ByteBuffer.allocate(24).order(ByteOrder.LITTLE_ENDIAN);
        rec.putInt(5).putInt(3 | (2 << 14) | (1 << 28));
        rec.putInt(6).putInt(3 | (2 << 14) | (7 << 28));
        rec.putInt(9).putInt(3 | (2 << 14));
        Path f = dir.resolve("p.dat");
        Files.write(f, concat("% Version 2\n% Width 8\n% Height 8\n".getBytes(StandardCharsets.US_ASCII), new byte[] {12, 8}, rec.array()));
        try (RecordingReader r = Formats.open(f)) {
            EventPacket e = TestData.readAll(r);
            assertEquals(2, e.size());
            assertEquals(1, r.dropped().get("bad_polarity"));
        }
    }

    /** A TIME_HIGH that falls by more than half its range is a wrap; TIME_LOW decreases alone are not. */
    @Test
    void evt3WrapsOnlyOnTimeHigh() throws Exception {
        short[] w = {(short) 0x8FFF, 0x6100, 0x0005, 0x2003, // t = 0xFFF<<12 | 0x100, y=5 x=3
                0x6050, 0x2004,                                     // TIME_LOW decrease alone: clamped, no wrap
                (short) 0x8001, 0x6002, 0x2006};                    // TIME_HIGH 0xFFF -> 1: a wrap
        ByteBuffer b = ByteBuffer.allocate(w.length * 2).order(ByteOrder.LITTLE_ENDIAN);
        for (short s : w) b.putShort(s);
        Path f = dir.resolve("w.raw");
        Files.write(f, concat("% evt 3.0\n% geometry 16x16\n".getBytes(StandardCharsets.US_ASCII), b.array()));
        try (PropheseeReader r = (PropheseeReader) Formats.open(f)) {
            EventPacket e = TestData.readAll(r);
            assertEquals(3, e.size());
            assertEquals((0xFFFL << 12) | 0x100, e.t(0));
            assertEquals((0xFFFL << 12) | 0x100, e.t(1));
            assertEquals((1L << 24) + (1 << 12) + 2, e.t(2));
            assertEquals(1, r.timeClamped());
            assertEquals(1, r.adjusted().get("time_clamped"));
        }
        // and `aerkit info` reports it (not as a drop: the events are kept)
        java.io.StringWriter out = new java.io.StringWriter();
        int code = io.aerkit.cli.Main.execute(new String[] {"info", f.toString()}, new java.io.PrintWriter(out), new java.io.PrintWriter(new java.io.StringWriter()));
        assertEquals(0, code);
        assertTrue(out.toString().contains("adjusted:  time_clamped 1"), out.toString());
        assertTrue(out.toString().contains("dropped:   none"), out.toString());
    }

    private Path evt2File(String header, byte[] data) throws Exception {
        Path f = dir.resolve("f.raw");
        Files.write(f, concat(header.getBytes(StandardCharsets.US_ASCII), data));
        return f;
    }

    private static byte[] words(int... w) {
        ByteBuffer b = ByteBuffer.allocate(w.length * 4).order(ByteOrder.LITTLE_ENDIAN);
        for (int v : w) b.putInt(v);
        return b.array();
    }

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte[] p : parts) o.writeBytes(p);
        return o.toByteArray();
    }
}
