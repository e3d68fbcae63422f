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
        PINS.put("defaults", "2127 da7bf21767733fa9bbd78a77ed9af597cd2b1ae1a7166a6daa39e42aef6ac0d7");
        PINS.put("sobel=3,clustering=aerkit,fit=compensated", "2127 da7bf21767733fa9bbd78a77ed9af597cd2b1ae1a7166a6daa39e42aef6ac0d7");
        PINS.put("sobel=3,clustering=aerkit,fit=plain", "5045 612bc2bc85e41eb531bab00e3c6319d29f97856d56691e975ec366d4dafe937a");
        PINS.put("sobel=3,clustering=paper,fit=compensated", "4071 4cc6ff89b5d1c025b540629ea33c3dd89890833b30692e5237d3c2af439e1a59");
        PINS.put("sobel=3,clustering=paper,fit=plain", "8103 c2e6c1d7156413de0181d52f154dec2030a19a4d3f83f21e938e852901b328e5");
        PINS.put("sobel=5,clustering=aerkit,fit=compensated", "2158 2e547ab4a8307c6bd532495d8d681a95f36f80354f8a1a2b68a173b0ef9ae521");
        PINS.put("sobel=5,clustering=aerkit,fit=plain", "7923 5a1ef7ef47c6aef74718b979936e07656f42cc6914000d8e1059f0f9c44107d3");
        PINS.put("sobel=5,clustering=paper,fit=compensated", "4103 016dcde2d8d7c7a1c44e536fc284cb077231cfd6c7c13f157880a64a9c6b31be");
        PINS.put("sobel=5,clustering=paper,fit=plain", "8188 4a6b3daf7251be424314f4c52eab93a6d1b4e1ac96b70f55b4aa1bb48475524e");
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
