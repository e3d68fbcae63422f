package io.aerkit.lines;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.LinkedHashMap;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * Pins the segments {@code elised} finds on the bundled recording (test-data/default.aedat4), with
 * the defaults and with every combination of {3×3, 5×5} Sobel × {aerkit, paper} clustering ×
 * {compensated, plain} fit: every snapshot's rows (time, id, support and the four endpoint
 * coordinates rounded to 1e-6 px) are hashed with SHA-256 and compared with the digest recorded
 * here, so "the segments are byte-identical" is checked by the suite, not by hand.
 *
 * <p>The digests hold on any JVM and CPU: the result path uses only IEEE-exact operations
 * (+ − × ÷, Math.sqrt, Math.fma, float/double casts) and StrictMath for the trigonometry (the
 * tolerance's cosine, the plain fit's angle); Math.sin/cos/atan2 may differ by an ulp between
 * CPUs, which is why they are not used there.
 *
 * <p>A change that alters the segments on purpose updates the pin on purpose: run
 * {@code mvn -o test -Dtest=ElisedPinTest -Delised.pin.print=true}, which prints every setting's
 * new digest and row count, check the accuracy table of docs/elised.md still holds, and replace the
 * entries of {@link #PINS} (saying so in the commit message).
 */
class ElisedPinTest {
    /** setting → "rows digest". */
    private static final Map<String, String> PINS = new LinkedHashMap<>();
    static {
        PINS.put("defaults", "2146 8345395f12c5f37647282eddb62b1f679a710a0efa8410cc8e040eab57425280");
        PINS.put("sobel=3,clustering=aerkit,fit=compensated", "2146 8345395f12c5f37647282eddb62b1f679a710a0efa8410cc8e040eab57425280");
        PINS.put("sobel=3,clustering=aerkit,fit=plain", "5025 e0950c3c9918112d191641f7592b17fadb08cf03f47070c1ea3f77359924b9cc");
        PINS.put("sobel=3,clustering=paper,fit=compensated", "4078 7d1d6fafb7a41ae883b83c1440faf6619a213138af55a71d3c532cc322f64609");
        PINS.put("sobel=3,clustering=paper,fit=plain", "8122 f3facd13bc298695b314bd0e8b073269a8e0e3979478554ea4c9e8b5c2a42896");
        PINS.put("sobel=5,clustering=aerkit,fit=compensated", "2201 49224a4ef3db76c7ab7f6853ab86f72ca18772b5a8337d58e3aa7a645b9fb182");
        PINS.put("sobel=5,clustering=aerkit,fit=plain", "7954 8c2fa727879a349436e9a5e0fe9f0c42562ef9902e619505c0f146d3a5e89795");
        PINS.put("sobel=5,clustering=paper,fit=compensated", "4108 311f0bf87f6eb6f7ffdf02377c4d48c9e7d900c8a313d205c2a8ca133694b121");
        PINS.put("sobel=5,clustering=paper,fit=plain", "8198 d283a02d4166d82528d5aba60466b93786dab6c1f58264d17527b9e678442465");
    }

    @Test
    void segmentsOfTheBundledRecordingArePinned() throws Exception {
        EventPacket events = bundled();
        boolean print = Boolean.getBoolean("elised.pin.print");
        StringBuilder failures = new StringBuilder();
        for (Map.Entry<String, String> e : PINS.entrySet()) {
            String got = digest(events, settings(e.getKey()));
            if (print) System.out.println("ElisedPinTest: PINS.put(\"" + e.getKey() + "\", \"" + got + "\");");
            if (!got.equals(e.getValue())) failures.append(e.getKey()).append(": ").append(got).append(" (pinned ").append(e.getValue()).append(")\n");
        }
        assertEquals("", failures.toString(), "segments of test-data/default.aedat4 differ from the pin");
    }

    /** "defaults" or "sobel=S,clustering=C,fit=F". */
    static Map<String, String> settings(String key) {
        Map<String, String> m = new LinkedHashMap<>();
        if (key.equals("defaults")) return m;
        for (String kv : key.split(",")) {
            String[] p = kv.split("=");
            m.put(p[0].equals("sobel") ? "sobelSize" : p[0], p[1]);
        }
        return m;
    }

    static SensorGeometry geometry;

    /** The bundled recording's events (part of the repository: never absent). */
    static synchronized EventPacket bundled() throws Exception {
        EventPacket all = new EventPacket(1 << 19);
        try (RecordingReader r = Formats.open(Path.of("test-data/default.aedat4"))) {
            geometry = r.geometry();
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        }
        return all;
    }

    /** "rows sha256" of the filter's segments on {@code events} in packets of 4096. */
    static String digest(EventPacket events, Map<String, String> params) throws Exception {
        ElisedFilter f = new ElisedFilter();
        params.forEach(f.parameters()::set);
        f.initialize(geometry);
        MessageDigest md = MessageDigest.getInstance("SHA-256");
        StringBuilder sb = new StringBuilder();
        long[] rows = {0};
        f.results().subscribe(SegmentSnapshot.KIND, s -> {
            for (int i = 0; i < s.size(); i++) {
                sb.setLength(0);
                sb.append(s.timeUs()).append(',').append(s.id(i)).append(',').append(s.support(i));
                for (double v : new double[]{s.x1(i), s.y1(i), s.x2(i), s.y2(i)}) sb.append(',').append(Math.round(v * 1e6));
                sb.append('\n');
                md.update(sb.toString().getBytes(StandardCharsets.US_ASCII));
                rows[0]++;
            }
        });
        for (int i = 0; i < events.size(); i += 4096) f.filterPacket(events.slice(i, Math.min(events.size(), i + 4096)));
        f.finish();
        StringBuilder hex = new StringBuilder();
        for (byte b : md.digest()) hex.append(String.format("%02x", b));
        return rows[0] + " " + hex;
    }
}
