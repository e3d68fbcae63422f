package io.aerkit.io.aedat4;

import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.TriggerPacket;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Locale;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * Files aerkit writes open in dv-processing (the reference AEDAT 4.0 implementation) with the
 * same content: src/test/python/check_dvp.py prints a digest of what dv-processing reads, compared
 * with the same digest of what was written. Skipped when {@code import dv_processing} fails.
 */
class Aedat4DvProcessingInteropTest {
    static final Path SCRIPT = Path.of("src", "test", "python", "check_dvp.py");
    @TempDir Path tmp;

    @BeforeAll
    static void needsDvProcessing() throws Exception {
        DvProcessing.assumeInstalled();
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void dvProcessingReadsWhatAerkitWrites(Compression c) throws Exception {
        Recorded src = Aedat4RoundTripTest.synthetic(11);
        Path f = tmp.resolve("dvp_" + c + ".aedat4");
        Aedat4RoundTripTest.write(src, f, c.name());
        assertEquals(digest(src), dvp(f));
    }

    @ParameterizedTest
    @EnumSource(Compression.class)
    void realRecordingConvertedByAerkitReadsInDvProcessingAsTheOriginal(Compression c) throws Exception {
        Path in = Aedat4ConformanceTest.file("real/aestream_davis.aedat4");
        Path f = tmp.resolve("real_" + c + ".aedat4");
        try (io.aerkit.io.RecordingReader r = io.aerkit.io.Formats.open(in);
             io.aerkit.io.RecordingWriter w = new Aedat4Writer(f, new io.aerkit.io.WriteOptions(r.geometry(), c.name()))) {
            io.aerkit.event.Batch b = new io.aerkit.event.Batch();
            while (r.read(b)) w.write(b);
        }
        assertEquals(dvp(in), dvp(f));
    }

    private static String dvp(Path f) throws Exception {
        Process p = new ProcessBuilder("python3", SCRIPT.toString(), f.toString()).redirectErrorStream(true).start();
        String got = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        assertEquals(true, p.waitFor(120, TimeUnit.SECONDS), "check_dvp.py timed out");
        assertEquals(0, p.exitValue(), got);
        return got;
    }

    /** The digest check_dvp.py prints, from aerkit's data. */
    static String digest(Recorded r) throws NoSuchAlgorithmException {
        StringBuilder sb = new StringBuilder();
        sb.append("camera ").append(r.geometry().camera()).append('\n');
        sb.append("resolution ").append(r.geometry().width()).append(' ').append(r.geometry().height()).append('\n');
        EventPacket e = r.events();
        ByteBuffer b = ByteBuffer.allocate(13 * e.size()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < e.size(); i++) b.putLong(e.t(i)).putShort((short) e.x(i)).putShort((short) e.y(i)).put((byte) (e.on(i) ? 1 : 0));
        sb.append(String.format(Locale.ROOT, "events %d %d %s%n", e.size(), e.countOn(), sha(b)));
        for (Frame f : r.frames()) {
            ByteBuffer px;
            if (f.bitsPerSample() == 8) {
                px = ByteBuffer.wrap(f.data8());
            } else {
                px = ByteBuffer.allocate(2 * f.data16().length).order(ByteOrder.LITTLE_ENDIAN);
                for (short s : f.data16()) px.putShort(s);
            }
            // dv-processing's Frame carries the start of exposure as its timestamp (DV's midpoint is not exposed)
            sb.append(String.format(Locale.ROOT, "frame %d %d %d %d %d %d %d %d %s%n", f.exposureStartUs(), f.positionX(), f.positionY(),
                    f.width(), f.height(), f.channels(), f.bitsPerSample(), f.exposureEndUs() - f.exposureStartUs(), sha(px)));
        }
        ImuPacket imu = r.imu();
        ByteBuffer ib = ByteBuffer.allocate(48 * imu.size()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < imu.size(); i++) {
            ib.putLong(imu.t(i)).putFloat(imu.temperature(i)).putFloat(imu.ax(i)).putFloat(imu.ay(i)).putFloat(imu.az(i))
                    .putFloat(imu.gx(i)).putFloat(imu.gy(i)).putFloat(imu.gz(i)).putFloat(imu.mx(i)).putFloat(imu.my(i)).putFloat(imu.mz(i));
        }
        sb.append(String.format(Locale.ROOT, "imu %d %s%n", imu.size(), sha(ib)));
        TriggerPacket tr = r.triggers();
        ByteBuffer tb = ByteBuffer.allocate(9 * tr.size()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < tr.size(); i++) tb.putLong(tr.t(i)).put((byte) tr.type(i));
        sb.append(String.format(Locale.ROOT, "triggers %d %s", tr.size(), sha(tb)));
        return sb.toString();
    }

    /** SHA-256 of a buffer's whole backing array (every buffer here is allocated to its exact size). */
    private static String sha(ByteBuffer b) throws NoSuchAlgorithmException {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(b.array()));
    }
}
