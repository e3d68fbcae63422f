package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Truncated and damaged AEDAT 4.0 files: every complete event first, then one clear error each. */
class Aedat4BadInputTest {
    @TempDir Path tmp;

    /** Reads events until the end or an error; returns the events and the error (or null). */
    record Outcome(EventPacket events, RecordingFormatException error) { }

    static Outcome readUntilError(Path p) throws IOException { return readUntilError(p, ReadOptions.byCount(1000)); }

    static Outcome readUntilError(Path p, ReadOptions options) throws IOException {
        EventPacket all = new EventPacket(1 << 16);
        try (RecordingReader r = Formats.open(p, options)) {
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        } catch (RecordingFormatException e) {
            return new Outcome(all, e);
        }
        return new Outcome(all, null);
    }

    private Path copyWith(Path src, String name, java.util.function.Consumer<byte[]> edit) throws IOException {
        byte[] b = Files.readAllBytes(src);
        edit.accept(b);
        Path p = tmp.resolve(name);
        Files.write(p, b);
        return p;
    }

    @ParameterizedTest
    @ValueSource(strings = {"real/aestream_davis.aedat4", "conformance/dvp_synth_davis346_none.aedat4",
            "conformance/faery_davis346_20k_zstd.aedat4"})
    void truncatedFilesYieldEveryCompleteEventThenAnError(String rel) throws IOException {
        Path src = Aedat4ConformanceTest.file(rel);
        byte[] all = Files.readAllBytes(src);
        Recorded full = Recorded.read(src);
        DataTable table;
        long firstPacket;
        boolean plain;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            table = headerOf(r).table();
            firstPacket = headerOf(r).firstPacket();
            plain = headerOf(r).compression() == Compression.NONE;
        }
        int cuts = 60;
        for (int k = 0; k < cuts; k++) {
            int cut = k == 0 ? 16 : k == 1 ? (int) firstPacket + 5 : (int) ((long) all.length * k / cuts) + k;
            Path p = tmp.resolve("cut_" + cut + ".aedat4");
            Files.write(p, Arrays.copyOf(all, cut));
            Outcome o = readUntilError(p);
            long expected = 0;
            long cutPacketElements = 0;
            for (int i = 0; i < table.size(); i++) {
                if (table.stream(i) != 0) continue;
                long packetEnd = table.byteOffset(i) + table.packetSize(i);
                if (packetEnd <= cut) {
                    expected += table.elements(i);
                } else if (plain && table.byteOffset(i) < cut) {
                    // an uncompressed packet cut short: its events whose 16 bytes are all before the
                    // cut (these writers put the event vector at the end of the packet)
                    expected += Math.max(0, table.elements(i) - (packetEnd - cut + 15) / 16);
                } else if (table.byteOffset(i) < cut) {
                    cutPacketElements = table.elements(i);
                }
            }
            if (plain) {
                assertEquals(expected, o.events().size(), "complete events before a cut at " + cut);
            } else {
                // a compressed packet cut short gives the events of its complete blocks (aCutCompressedPacket... below)
                assertTrue(o.events().size() >= expected && o.events().size() <= expected + cutPacketElements,
                        o.events().size() + " events before a cut at " + cut + ": the whole packets' " + expected + " and at most " + cutPacketElements + " of the cut one");
            }
            assertTrue(o.events().contentEquals(full.events().slice(0, o.events().size())), "events before the cut at " + cut);
            RecordingFormatException e = o.error();
            assertTrue(e != null, "no error for a file cut at " + cut);
            assertEquals(p, e.file());
            assertTrue(e.offset() >= 0 && e.offset() <= cut, "offset " + e.offset() + " for cut " + cut);
            assertTrue(e.getMessage().startsWith(p + ": byte "), e.getMessage());
            assertTrue(e.getMessage().matches(".*(truncated|ends|exceeds|before).*"), e.getMessage());
        }
    }

    /** In an uncompressed event packet cut short, each further 16 bytes give exactly one more event. */
    @Test
    void aCutUncompressedPacketYieldsItsCompleteEvents() throws IOException {
        Path src = Aedat4ConformanceTest.file("conformance/faery_davis346_20k_none.aedat4");
        byte[] all = Files.readAllBytes(src);
        Recorded full = Recorded.read(src);
        long before = -1;
        for (int cut = 100_000; cut < 100_000 + 16 * 40; cut += 16) {
            Path p = tmp.resolve("step.aedat4");
            Files.write(p, Arrays.copyOf(all, cut));
            Outcome o = readUntilError(p);
            assertTrue(o.error() != null && o.error().getMessage().contains("truncated file?"), String.valueOf(o.error()));
            assertTrue(o.events().contentEquals(full.events().slice(0, o.events().size())), "events before the cut at " + cut);
            if (before >= 0) assertEquals(before + 1, o.events().size(), "events before a cut at " + cut);
            before = o.events().size();
        }
        assertTrue(before > 4096, "the cut packet's own events: " + before);
    }

    /**
     * A compressed event packet cut short gives the events of its complete blocks: one packet of
     * 20,000 events (320,000 bytes of FlatBuffer, in LZ4 blocks of 64 KiB and ZSTD blocks of at most
     * 128 KiB), cut every 997 bytes. The events are always the recording's first ones, never fewer
     * for a longer cut, none when the frame's header is cut, a cut inside the last block gives at
     * least every event of 4 whole LZ4 blocks or 2 whole ZSTD blocks (2^18 bytes less the
     * FlatBuffer's header of under 1 KiB: 16,320 events) but not all, and one inside an LZ4 frame's
     * end mark all.
     */
    @ParameterizedTest
    @ValueSource(strings = {"LZ4", "ZSTD"})
    void aCutCompressedPacketYieldsTheEventsOfItsCompleteBlocks(String compression) throws IOException {
        Recorded src = Recorded.read(Aedat4ConformanceTest.file("conformance/faery_davis346_20k_none.aedat4"));
        assertEquals(20_000, src.events().size());
        Path whole = tmp.resolve("one-packet-" + compression + ".aedat4");
        try (Aedat4Writer w = new Aedat4Writer(whole, new WriteOptions(src.geometry(), compression))) {
            w.write(new Batch(src.events()));
        }
        byte[] all = Files.readAllBytes(whole);
        DataTable table;
        long firstPacket;
        try (Aedat4Reader r = new Aedat4Reader(whole, ReadOptions.DEFAULT)) {
            table = headerOf(r).table();
            firstPacket = headerOf(r).firstPacket();
        }
        assertEquals(1, table.size(), "one packet");
        long start = table.byteOffset(0) + 8;
        long end = start + table.packetSize(0) - 8;
        assertTrue(table.byteOffset(0) >= firstPacket);
        long before = 0;
        long last = -1;
        boolean between = false;
        for (long cut = start + 1; cut < end; cut += 997) {
            last = events(all, (int) cut, src, before);
            between |= last > 0 && last < 20_000;
            before = last;
        }
        // 100 bytes before the packet's end is inside its last block (a frame's trailer, end mark and checksums, is at most 8 bytes)
        long atEnd = events(all, (int) (end - 100), src, 0);
        assertTrue(atEnd >= 16_320, compression + ": a cut 100 bytes before the packet's end gives " + atEnd + " events");
        assertTrue(atEnd < 20_000, "the last block is incomplete: " + atEnd);
        if (compression.equals("LZ4")) {
            // aerkit's LZ4 frames end with an end mark (4 bytes); its ZSTD frames have no checksum, so their last byte is the last block's
            assertEquals(20_000, events(all, (int) end - 1, src, 0), "a cut in the frame's end mark leaves every block whole");
        }
        assertTrue(between, "some cut gave some of the packet's events");
        assertEquals(0, events(all, (int) start + 6, src, 0), "a frame cut in its header gives none");
    }

    /** The events read from {@code all} cut at {@code cut}: the recording's first ones, at least {@code atLeast}, then a truncation error. */
    private long events(byte[] all, int cut, Recorded full, long atLeast) throws IOException {
        Path p = tmp.resolve("cut.aedat4");
        Files.write(p, Arrays.copyOf(all, cut));
        Outcome o = readUntilError(p);
        assertTrue(o.error() != null && o.error().getMessage().contains("truncated file?"), "cut at " + cut + ": " + o.error());
        assertTrue(o.events().contentEquals(full.events().slice(0, o.events().size())), "events before the cut at " + cut);
        assertTrue(o.events().size() >= atLeast, "a longer cut gives no fewer events: " + o.events().size() + " < " + atLeast + " at " + cut);
        return o.events().size();
    }

    static Aedat4Header headerOf(Aedat4Reader r) {
        try {
            var f = Aedat4Reader.class.getDeclaredField("header");
            f.setAccessible(true);
            return (Aedat4Header) f.get(r);
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
    }

    @Test
    void wrongMagic() throws IOException {
        Path p = copyWith(Aedat4ConformanceTest.file("real/tonic_sample.aedat4"), "magic.aedat4", b -> b[10] = '3');
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> new Aedat4Reader(p, ReadOptions.DEFAULT));
        assertTrue(e.getMessage().contains("not an AEDAT 4.0 file"), e.getMessage());
        assertEquals(10, e.offset());
    }

    @Test
    void corruptIoHeaderIdentifier() throws IOException {
        Path p = copyWith(Aedat4ConformanceTest.file("real/tonic_sample.aedat4"), "ioh.aedat4", b -> b[22] = 'X');
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(p));
        assertTrue(e.getMessage().contains("corrupt IOHeader: FlatBuffer identifier 'XOHE', expected 'IOHE'"), e.getMessage());
    }

    @Test
    void ioHeaderLengthBeyondTheFile() throws IOException {
        Path p = copyWith(Aedat4ConformanceTest.file("real/tonic_sample.aedat4"), "iohlen.aedat4", b -> b[17] = 0x40);
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(p));
        assertTrue(e.getMessage().contains("IOHeader length 1073744") && e.getMessage().contains("exceeds"), e.getMessage());
        assertEquals(14, e.offset());
    }

    @Test
    void malformedInfoNodeXml() throws IOException {
        Path src = Aedat4ConformanceTest.file("real/tonic_sample.aedat4");
        Path p = copyWith(src, "xml.aedat4", b -> {
            int i = indexOf(b, "<dv version".getBytes());
            b[i] = '#';
        });
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Formats.open(p));
        assertTrue(e.getMessage().contains("infoNode is not well-formed XML"), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"lz4", "zstd"})
    void undecodableCompressedPacket(String c) throws IOException {
        Path src = Aedat4ConformanceTest.file("conformance/dvp_synth_davis346_" + c + ".aedat4");
        long first;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            first = headerOf(r).firstPacket();
        }
        int payload = (int) first + 8;
        Path p = copyWith(src, "codec.aedat4", b -> b[payload] ^= 0x55);
        Outcome o = readUntilError(p);
        assertEquals(0, o.events().size());
        String m = o.error().getMessage();
        assertTrue(m.contains("undecodable " + c.toUpperCase() + " packet"), m);
        assertTrue(m.contains(c.equals("lz4") ? "LZ4 frame magic" : "not a ZSTD frame"), m);
        assertEquals(payload, o.error().offset());
    }

    @Test
    void corruptLz4BlockData() throws IOException {
        Path src = Aedat4ConformanceTest.file("conformance/faery_davis346_20k_lz4.aedat4");
        long first;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            first = headerOf(r).firstPacket();
        }
        // faery's frames have block checksums: a flipped byte in the block is caught by them
        int at = (int) first + 8 + 7 + 4 + 100;
        Path p = copyWith(src, "block.aedat4", b -> b[at] ^= 0x01);
        String m = readUntilError(p).error().getMessage();
        assertTrue(m.contains("LZ4 block checksum mismatch"), m);
    }

    @Test
    void impossiblePacketSize() throws IOException {
        Path src = Aedat4ConformanceTest.file("conformance/dvp_synth_davis346_none.aedat4");
        long first;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            first = headerOf(r).firstPacket();
        }
        Path huge = copyWith(src, "huge.aedat4", b -> ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt((int) first + 4, 0x7FFFFFF0));
        RecordingFormatException e = readUntilError(huge).error();
        assertTrue(e.getMessage().contains("impossible packet size 2147483632"), e.getMessage());
        assertEquals(first + 4, e.offset());
        Path negative = copyWith(src, "negative.aedat4", b -> ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt((int) first + 4, -5));
        e = readUntilError(negative).error();
        assertTrue(e.getMessage().contains("impossible packet size -5 (negative)"), e.getMessage());
        Path past = copyWith(src, "past.aedat4", b -> ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt((int) first + 4, 1 << 20));
        e = readUntilError(past).error();
        assertTrue(e.getMessage().contains("declares 1048576 bytes but only"), e.getMessage());
    }

    @Test
    void impossibleElementCountIsCheckedBeforeAllocating() throws IOException {
        Path src = Aedat4ConformanceTest.file("conformance/dvp_synth_davis346_none.aedat4");
        long first;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            first = headerOf(r).firstPacket();
        }
        // the first packet is EVTS; its elements vector length sits right before the first event
        Path p = copyWith(src, "count.aedat4", b -> {
            ByteBuffer bb = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
            int fb = (int) first + 8 + 4;
            int root = fb + bb.getInt(fb);
            int vt = root - bb.getInt(root);
            int field = root + bb.getShort(vt + 4);
            int vec = field + bb.getInt(field);
            bb.putInt(vec, 0x10000000);
        });
        RecordingFormatException e = readUntilError(p).error();
        assertTrue(e.getMessage().contains("event vector of 268435456 elements does not fit in the packet"), e.getMessage());
    }

    @Test
    void dataTableDamageIsReportedAfterTheData() throws IOException {
        Path src = Aedat4ConformanceTest.file("real/tonic_sample.aedat4");
        long dtp;
        try (Aedat4Reader r = new Aedat4Reader(src, ReadOptions.DEFAULT)) {
            dtp = headerOf(r).packetsEnd();
        }
        Path p = copyWith(src, "table.aedat4", b -> b[(int) dtp] ^= 0x01);
        Outcome o = readUntilError(p);
        assertEquals(111954, o.events().size());
        assertTrue(o.error().getMessage().contains("undecodable LZ4 data table: LZ4 frame magic"), o.error().getMessage());
        assertEquals(dtp, o.error().offset());
    }

    @Test
    void outOfOrderAndOutsideSensorEventsAreDroppedAndCounted() throws IOException {
        Path p = tmp.resolve("policy.aedat4");
        Batch b = new Batch();
        b.events().add(100, 1, 1, true);
        b.events().add(200, 400, 1, true);   // x outside 346
        b.events().add(50, 2, 2, false);     // older than its kept predecessor
        b.events().add(300, 3, -1, true);    // negative y
        b.events().add(300, 4, 4, true);
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(p, new WriteOptions(SensorGeometry.DAVIS346, "NONE"))) {
            w.write(b);
        }
        try (RecordingReader r = Formats.open(p)) {
            Batch got = new Batch();
            assertTrue(r.read(got));
            assertEquals(2, got.events().size());
            assertEquals(100, got.events().t(0));
            assertEquals(300, got.events().t(1));
            assertEquals(2, r.dropped().get("outside_sensor"));
            assertEquals(1, r.dropped().get("out_of_order"));
        }
    }

    static int indexOf(byte[] hay, byte[] needle) {
        outer:
        for (int i = 0; i + needle.length <= hay.length; i++) {
            for (int j = 0; j < needle.length; j++) if (hay[i + j] != needle[j]) continue outer;
            return i;
        }
        return -1;
    }
}
