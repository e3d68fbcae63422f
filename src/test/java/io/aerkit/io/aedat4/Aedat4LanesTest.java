package io.aerkit.io.aedat4;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.RecordingWriter;
import io.aerkit.io.WriteOptions;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.TreeMap;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The lanes decode parts of a file in parallel, each from a fresh ordering state; the reader must
 * still return exactly what one sequential decoder would, drops and their reasons included. The
 * file written here goes back in time across packet (and so part) boundaries, has events outside
 * the sensor right at such boundaries, and IMU samples and triggers that go back too; the expected
 * result comes from the documented policy applied in sequence, in this test.
 */
class Aedat4LanesTest {
    @TempDir Path tmp;

    private static final SensorGeometry G = SensorGeometry.DAVIS346;

    @ParameterizedTest(name = "lanes={0} map={1} batch={2}")
    @CsvSource({"1,true,700", "2,true,700", "3,true,700", "2,false,700", "2,true,65536", "8,true,300"})
    void partsDecodedInParallelEqualOneSequentialDecoder(int lanes, boolean map, int batch) throws IOException {
        Path file = tmp.resolve("disorder.aedat4");
        Random rnd = new Random(7);
        List<long[]> written = new ArrayList<>(); // t, x, y, p
        List<Long> imuT = new ArrayList<>();
        List<Long> trigT = new ArrayList<>();
        long t = 1_000;
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(file, new WriteOptions(G, "NONE"))) {
            for (int packet = 0; packet < 120; packet++) {
                Batch b = new Batch();
                int n = 200 + rnd.nextInt(900);
                // every few packets the time steps back, by less or more than one packet's span
                if (packet % 4 == 3) t -= 50 + rnd.nextInt(3000);
                for (int i = 0; i < n; i++) {
                    t += rnd.nextInt(3);
                    if (rnd.nextInt(500) == 0) t -= 20; // a little disorder inside packets too
                    int x = rnd.nextInt(G.width());
                    int y = rnd.nextInt(G.height());
                    long te = t;
                    // outside, first of its packet; sometimes also older than the events before it,
                    // which makes it a late event (late counts before outside)
                    if (i == 0 && packet % 5 == 2) x = G.width() + 3;
                    if (i == 0 && packet % 8 == 5) {
                        x = G.width() + 3;
                        te = t - 5000;
                    }
                    if (rnd.nextInt(300) == 0) y = -1;
                    boolean on = rnd.nextBoolean();
                    b.events().add(te, x, y, on);
                    written.add(new long[] {te, x, y, on ? 1 : 0});
                }
                w.write(b);
                if (packet % 3 == 0) {
                    Batch aux = new Batch();
                    long ti = t - (packet % 9 == 0 ? 4000 : 0);
                    aux.imu().add(ti, 1, 2, 3, 4, 5, 6, 30);
                    aux.triggers().add(ti + 1, 2);
                    imuT.add(ti);
                    trigT.add(ti + 1);
                    w.write(aux);
                }
            }
        }

        // the policy, applied in sequence
        List<long[]> expected = new ArrayList<>();
        Map<String, Long> expectedDrops = new TreeMap<>();
        long last = Long.MIN_VALUE;
        for (long[] e : written) {
            boolean inside = e[1] >= 0 && e[1] < G.width() && e[2] >= 0 && e[2] < G.height();
            if (!inside || e[0] < last) {
                expectedDrops.merge(e[0] < last ? "out_of_order" : "outside_sensor", 1L, Long::sum);
                continue;
            }
            expected.add(e);
            last = e[0];
        }
        List<Long> expectedImu = keptInOrder(imuT, "imu_out_of_order", expectedDrops);
        List<Long> expectedTrig = keptInOrder(trigT, "trigger_out_of_order", expectedDrops);

        ReadOptions opts = ReadOptions.byCount(batch).withFormatOptions(Map.of(
                PacketLanes.LANES_OPTION, Integer.toString(lanes), PacketLanes.MAP_OPTION, Boolean.toString(map)));
        EventPacket got = new EventPacket(1024);
        ImuPacket imu = new ImuPacket();
        TriggerPacket trig = new TriggerPacket();
        Map<String, Long> drops;
        try (RecordingReader r = Formats.open(file, opts)) {
            Batch b = new Batch();
            while (r.read(b)) {
                got.addAll(b.events());
                imu.addAll(b.imu());
                trig.addAll(b.triggers());
            }
            drops = new TreeMap<>(r.dropped().asMap());
        }
        assertEquals(expectedDrops, drops);
        assertEquals(expected.size(), got.size());
        for (int i = 0; i < got.size(); i++) {
            long[] e = expected.get(i);
            assertArrayEquals(e, new long[] {got.t(i), got.x(i), got.y(i), got.on(i) ? 1 : 0}, "event " + i);
        }
        assertEquals(expectedImu, times(imu.size(), imu::t));
        assertEquals(expectedTrig, times(trig.size(), trig::t));
    }

    /**
     * A file cut short by another program while it is read (mapped or not) ends in the reader's own
     * error, after the events read before the cut, and never in a JVM crash or an InternalError.
     */
    @ParameterizedTest(name = "map={0}")
    @CsvSource({"true", "false"})
    void aFileThatShrinksWhileReadEndsInAFormatError(boolean map) throws IOException {
        Path file = tmp.resolve("shrinks.aedat4");
        long t = 0;
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(file, new WriteOptions(G, "NONE"))) {
            Batch b = new Batch();
            for (int packet = 0; packet < 2000; packet++) {
                b.clear();
                for (int i = 0; i < 1000; i++) b.events().add(t++, i % G.width(), i % G.height(), true);
                w.write(b);
            }
        }
        ReadOptions opts = ReadOptions.byCount(1000).withFormatOptions(Map.of(PacketLanes.MAP_OPTION, Boolean.toString(map)));
        long read = 0;
        IOException error = null;
        try (RecordingReader r = Formats.open(file, opts)) {
            Batch b = new Batch();
            assertTrue(r.read(b));
            read = checkPrefix(b.events(), read);
            try (java.nio.channels.FileChannel ch = java.nio.channels.FileChannel.open(file, java.nio.file.StandardOpenOption.WRITE)) {
                ch.truncate(ch.size() / 3);
            }
            try {
                while (r.read(b)) read = checkPrefix(b.events(), read);
            } catch (IOException e) {
                error = e;
            }
        }
        assertTrue(error instanceof io.aerkit.io.RecordingFormatException, "error: " + error);
        assertTrue(read >= 1000 && read < 2_000_000, "read " + read);
        // "file ended while reading (was it truncated ...)" or, mapped, "the file changed while it was read"
        assertTrue(error.getMessage().contains("while"), error.getMessage());
    }

    /**
     * The lanes take packet headers from the data table but check each against the file: a table
     * that gives a wrong size or stream for some packets, or leaves packets out, changes nothing
     * that is read (headers are then read from the file from the first wrong one on).
     */
    @ParameterizedTest(name = "lanes={0} damage={1}")
    @CsvSource({"1,size", "2,size", "3,size", "2,stream", "2,missing", "3,all"})
    void aDataTableThatDisagreesWithThePacketsIsNotTrusted(int lanes, String damage) throws IOException {
        Path file = tmp.resolve("table.aedat4");
        Random rnd = new Random(11);
        long t = 0;
        List<long[]> written = new ArrayList<>();
        try (RecordingWriter w = Formats.byName("AEDAT4.0").openWriter(file, new WriteOptions(G, "NONE"))) {
            for (int packet = 0; packet < 90; packet++) {
                Batch b = new Batch();
                int n = 100 + rnd.nextInt(700);
                for (int i = 0; i < n; i++) {
                    t += rnd.nextInt(3);
                    int x = rnd.nextInt(G.width());
                    int y = rnd.nextInt(G.height());
                    b.events().add(t, x, y, (i & 1) == 0);
                    written.add(new long[] {t, x, y, (i & 1) == 0 ? 1 : 0});
                }
                w.write(b);
            }
        }
        byte[] bytes = java.nio.file.Files.readAllBytes(file);
        long tablePos;
        DataTable table;
        try (Aedat4Reader r = new Aedat4Reader(file, ReadOptions.DEFAULT)) {
            Aedat4Header h = Aedat4BadInputTest.headerOf(r);
            tablePos = h.packetsEnd();
            table = h.table();
        }
        assertEquals(90, table.size());
        DataTable bad = new DataTable();
        for (int i = 0; i < table.size(); i++) {
            int sid = table.stream(i);
            int size = table.packetSize(i);
            boolean hit = i % 13 == 5;
            if (hit && (damage.equals("size") || damage.equals("all"))) size += 16;
            if (hit && (damage.equals("stream") || damage.equals("all"))) sid += 7;
            if (hit && (damage.equals("missing") || damage.equals("all")) && i % 2 == 1) continue;
            bad.add(table.byteOffset(i), sid, size, table.elements(i), table.timestampStart(i), table.timestampEnd(i));
        }
        java.nio.ByteBuffer tb = bad.write(new com.google.flatbuffers.FlatBufferBuilder(1024));
        byte[] tableBytes = new byte[tb.remaining()];
        tb.get(tableBytes);
        byte[] damaged = java.util.Arrays.copyOf(bytes, (int) tablePos + tableBytes.length);
        System.arraycopy(tableBytes, 0, damaged, (int) tablePos, tableBytes.length);
        java.nio.file.Files.write(file, damaged);

        ReadOptions opts = ReadOptions.byCount(700).withFormatOptions(Map.of(PacketLanes.LANES_OPTION, Integer.toString(lanes)));
        EventPacket got = new EventPacket(1024);
        try (RecordingReader r = Formats.open(file, opts)) {
            Batch b = new Batch();
            while (r.read(b)) got.addAll(b.events());
            assertEquals(Map.of(), r.dropped().asMap());
        }
        assertEquals(written.size(), got.size());
        for (int i = 0; i < got.size(); i++) {
            assertArrayEquals(written.get(i), new long[] {got.t(i), got.x(i), got.y(i), got.on(i) ? 1 : 0}, "event " + i);
        }
    }

    /** The events are the next ones written (t equal to the index); returns the new count. */
    private static long checkPrefix(EventPacket ev, long from) {
        for (int i = 0; i < ev.size(); i++) assertEquals(from + i, ev.t(i));
        return from + ev.size();
    }

    private static List<Long> keptInOrder(List<Long> ts, String reason, Map<String, Long> drops) {
        List<Long> kept = new ArrayList<>();
        long last = Long.MIN_VALUE;
        for (long t : ts) {
            if (t < last) {
                drops.merge(reason, 1L, Long::sum);
                continue;
            }
            kept.add(t);
            last = t;
        }
        return kept;
    }

    private static List<Long> times(int n, java.util.function.IntToLongFunction f) {
        List<Long> l = new ArrayList<>();
        for (int i = 0; i < n; i++) l.add(f.applyAsLong(i));
        return l;
    }
}
