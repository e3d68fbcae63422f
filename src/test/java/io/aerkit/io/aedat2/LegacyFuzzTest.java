package io.aerkit.io.aedat2;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.WriteOptions;
import io.aerkit.io.aedat3.Aedat3Fixtures;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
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
 * Mutated AEDAT 1.0/2.0/3.1 files (real jAER files when ../shared/data is present, and files built
 * by the tests): the readers may only throw {@link RecordingFormatException}, must finish quickly
 * and must allocate a bounded amount whatever the size fields say.
 */
class LegacyFuzzTest {
    private static final long MAX_ALLOCATED = 256L << 20;
    private static byte[][] seeds;
    private static Path tmp;

    @BeforeContainer
    static void seeds() throws IOException {
        tmp = Files.createTempDirectory("aerkit-fuzz");
        java.util.List<byte[]> l = new java.util.ArrayList<>();
        Path real = Path.of("../shared/data/real");
        if (Files.isDirectory(real)) {
            l.add(Arrays.copyOf(Files.readAllBytes(real.resolve("dvs128_moving_dark_box_aedat2.aedat")), 40_000));
            l.add(Arrays.copyOf(Files.readAllBytes(real.resolve("dvs128_grasp_2007_aedat1.dat")), 30_000));
            l.add(Files.readAllBytes(real.resolve("mibblez_dvs128_aedat2_header_only.aedat")));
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
        l.add(Files.readAllBytes(davis));
        l.add(Aedat3Fixtures.sample(64, 48));
        seeds = l.toArray(new byte[0][]);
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

    @Property(tries = 400, seed = "20261213")
    void mutatedFilesFailCleanly(@ForAll("mutation") long m) throws Exception {
        Random rnd = new Random(m);
        byte[] base = seeds[(int) Math.floorMod(m, (long) seeds.length)];
        byte[] f = mutate(base, rnd);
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
                assertTrue(e.getMessage().startsWith(p.toString()), e.getMessage());
            }
            long used = mx.getCurrentThreadAllocatedBytes() - before;
            assertTrue(used < MAX_ALLOCATED, "allocated " + used + " bytes");
        });
    }

    static byte[] mutate(byte[] base, Random rnd) {
        byte[] f = base.clone();
        int kind = rnd.nextInt(4);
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
