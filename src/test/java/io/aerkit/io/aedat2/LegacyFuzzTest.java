package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.FuzzOracle;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.aedat3.Aedat3Fixtures;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated AEDAT 1.0/2.0/3.1 files (real jAER files when ../shared/data is present, else that
 * property is reported skipped; and files built by the tests): the readers may only throw a
 * {@link RecordingFormatException} naming the file and hiding no bug of aerkit's own decoding
 * ({@link FuzzOracle}), must finish quickly and must allocate a bounded amount (on the reading
 * thread, the only one these readers use) whatever the size fields say.
 */
class LegacyFuzzTest {
    private static final long MAX_ALLOCATED = 256L << 20;
    /** Seeds built by the tests (always there), and the real jAER files (when ../shared/data is). */
    private static byte[][] built, real;
    /** Per seed: offsets of the int32 fields a structure-aware mutation targets. */
    private static int[][] builtHot, realHot;
    private static Path tmp;

    @BeforeContainer
    static void seeds() throws IOException {
        tmp = Files.createTempDirectory("aerkit-fuzz");
        Path dir = TestData.ROOT.resolve("real");
        if (Files.isDirectory(dir)) {
            real = new byte[][]{
                Arrays.copyOf(Files.readAllBytes(dir.resolve("dvs128_moving_dark_box_aedat2.aedat")), 40_000),
                Arrays.copyOf(Files.readAllBytes(dir.resolve("dvs128_grasp_2007_aedat1.dat")), 30_000),
                Files.readAllBytes(dir.resolve("mibblez_dvs128_aedat2_header_only.aedat"))};
            realHot = hotOffsets(real);
        }
        Path davis = tmp.resolve("davis.aedat");
        try (Aedat2Writer w = new Aedat2Writer(davis, WriteOptions.of(SensorGeometry.of(32, 24)), Aedat2Options.DEFAULT, JaerChip.DAVIS346)) {
            Batch b = new Batch();
            short[] px = new short[32 * 24];
            b.frames().add(io.aerkit.event.Frame.of16Bit(10, 20, 32, 24, 1, 0, 0, px));
            for (int i = 0; i < 500; i++) b.events().add(15 + i, i % 32, i % 24, i % 3 == 0);
            b.imu().add(30, 1, 2, 3, 4, 5, 6, 30);
            b.triggers().add(40, 1);
            w.write(b);
        }
        built = new byte[][]{Files.readAllBytes(davis), Aedat3Fixtures.sample(64, 48)};
        builtHot = hotOffsets(built);
    }

    private static int[][] hotOffsets(byte[][] seeds) {
        int[][] hot = new int[seeds.length][];
        for (int i = 0; i < seeds.length; i++) hot[i] = hotOffsets(seeds[i]);
        return hot;
    }

    /** AEDAT 1.0/2.0: every record's address; AEDAT 3.1: packet-header fields and frame-event headers. */
    static int[] hotOffsets(byte[] f) {
        java.util.List<Integer> l = new java.util.ArrayList<>();
        int p = 0;
        while (p < f.length && f[p] == '#') {
            while (p < f.length && f[p] != '\n') p++;
            p++;
        }
        if (f[9] != '3') {
            int rb = f[9] == '1' ? 6 : 8;
            for (int q = p; q + rb <= f.length; q += rb) l.add(q);
        } else {
            java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(f).order(java.nio.ByteOrder.LITTLE_ENDIAN);
            while (p + 28 <= f.length) {
                for (int k = 0; k < 28; k += 4) l.add(p + k);
                int type = b.getShort(p), size = b.getInt(p + 4), cap = b.getInt(p + 16);
                if (type == 2) for (int e = 0; e < cap; e++) for (int k = 0; k < 36; k += 4) l.add(p + 28 + e * size + k);
                p += 28 + cap * size;
            }
        }
        return l.stream().mapToInt(Integer::intValue).toArray();
    }

    @AfterContainer
    static void clean() throws IOException {
        try (var s = Files.list(tmp)) {
            for (Path p : (Iterable<Path>) s::iterator) Files.deleteIfExists(p);
        }
        Files.deleteIfExists(tmp);
    }

    @Provide
    Arbitrary<Long> mutation() { return Arbitraries.longs(); }

    /** The real jAER files (AEDAT 2.0 and 1.0 DVS128, a header-only file); skipped, with the reason, without ../shared/data. */
    @Property(tries = 600, seed = "20261213")
    @AddLifecycleHook(TestData.SkipWithoutSharedData.class)
    void mutatedRealFilesFailCleanly(@ForAll("mutation") long m) throws Exception { fuzz(real, realHot, m); }

    /** A DAVIS346 file the writer made (events, a frame, IMU, a trigger) and an AEDAT 3.1 file. */
    @Property(tries = 400, seed = "20261214")
    void mutatedBuiltFilesFailCleanly(@ForAll("mutation") long m) throws Exception { fuzz(built, builtHot, m); }

    private static void fuzz(byte[][] seeds, int[][] hot, long m) throws Exception {
        Random rnd = new Random(m);
        int which = (int) Math.floorMod(m, (long) seeds.length);
        byte[] base = seeds[which];
        byte[] f = mutate(base, hot[which], rnd);
        Path p = tmp.resolve("m.aedat");
        Files.write(p, f);
        boolean aedat3 = base[9] == '3';
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
            long before = mx.getCurrentThreadAllocatedBytes();
            try (RecordingReader r = aedat3 ? new io.aerkit.io.aedat3.Aedat3Reader(p, ReadOptions.byCount(1000))
                    : new Aedat2Reader(p, ReadOptions.byCount(1000), rnd.nextBoolean() ? Aedat2Options.DEFAULT : Aedat2Options.RAW)) {
                Batch b = new Batch();
                while (r.read(b)) {
                    if (rnd.nextInt(50) == 0 && r.canSeek()) r.seek(b.firstTimestamp() + rnd.nextInt(1000));
                }
            } catch (RecordingFormatException e) {
                FuzzOracle.assertCleanFormatError(e, p);
            }
            long used = mx.getCurrentThreadAllocatedBytes() - before;
            assertTrue(used < MAX_ALLOCATED, "allocated " + used + " bytes");
        });
    }

    static byte[] mutate(byte[] base, int[] hotOffsets, Random rnd) {
        byte[] f = base.clone();
        int kind = rnd.nextInt(7);
        if (kind >= 5 && hotOffsets.length > 0) {
            boolean littleEndian = base[9] == '3';
            for (int i = 0; i < 1 + rnd.nextInt(4); i++) {
                int at = hotOffsets[rnd.nextInt(hotOffsets.length)];
                int v = switch (rnd.nextInt(4)) {
                    case 0 -> rnd.nextInt() | Integer.MIN_VALUE;
                    case 1 -> rnd.nextInt(1 << rnd.nextInt(31));
                    case 2 -> -rnd.nextInt(1000);
                    default -> rnd.nextInt();
                };
                if (base[9] == '1') v >>>= 16;
                int width = base[9] == '1' ? 2 : 4;
                for (int b = 0; b < width && at + b < f.length; b++) {
                    int shift = littleEndian ? 8 * b : 8 * (width - 1 - b);
                    f[at + b] = (byte) (v >>> shift);
                }
            }
            return f;
        }
        if (kind == 4) {
            // an extreme int32 in the first 2 KB: packet-header fields, first records, header text
            int[] extremes = {0, -1, Integer.MAX_VALUE, Integer.MIN_VALUE, rnd.nextInt(), 1 << 20, 36};
            for (int i = 0; i < 1 + rnd.nextInt(3); i++) {
                int at = rnd.nextInt(Math.max(1, Math.min(f.length, 2048) - 4));
                int v = extremes[rnd.nextInt(extremes.length)];
                for (int b = 0; b < 4 && at + b < f.length; b++) f[at + b] = (byte) (v >>> (8 * b));
            }
            return f;
        }
        int n = 1 + rnd.nextInt(16);
        for (int i = 0; i < n; i++) {
            int at = rnd.nextInt(f.length);
            switch (kind) {
                case 0 -> f[at] = (byte) rnd.nextInt(256);
                case 1 -> f[at] ^= (byte) (1 << rnd.nextInt(8));
                case 2 -> f[at] = (byte) (rnd.nextBoolean() ? 0xFF : 0x7F);
                default -> f[Math.min(f.length - 1, at)] = 0;
            }
        }
        if (rnd.nextInt(3) == 0) f = Arrays.copyOf(f, rnd.nextInt(f.length + 1));
        return f;
    }
}
