package io.aerkit.cli;

import io.aerkit.io.Json;
import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@code bench live} on short streams: a recording's events ({@code --input}), pre-encoded (with
 * the ring of encoded packets wrapping, so their timestamps are rewritten) and encoded by the
 * server; every event arrives and the chain passes what it passes on the same packets in memory.
 */
class LiveBenchTest {
    private static Map<?, ?> run(String... args) {
        CliTest.Out o = CliTest.cli(args);
        assertEquals(0, o.code(), o.err() + o.out());
        return (Map<?, ?>) Json.parse(o.out().trim());
    }

    @Test
    void recordingPreEncodedWithTheRingWrapping() {
        // 0.2 s at max: 305 packets of 32,768 events; the bundled recording gives 65, the ring 130
        Map<?, ?> r = run("bench", "live", "--rate", "max", "--seconds", "0.2", "--input", "test-data/default.aedat4", "--json");
        assertEquals("240x180", r.get("sensor"));
        assertEquals(305L * 32_768, ((Number) r.get("events")).longValue());
        assertEquals(((Number) r.get("chain_alone_events_out")).longValue(), ((Number) r.get("events_out")).longValue());
        assertTrue(((Number) r.get("events_out")).longValue() > 0);
        assertTrue(String.valueOf(r.get("server_encodes")).startsWith("no"), String.valueOf(r.get("server_encodes")));
        assertTrue(((Map<?, ?>) r.get("dropped")).isEmpty(), String.valueOf(r.get("dropped")));
    }

    @Test
    void recordingPacedAndServerEncoding() {
        Map<?, ?> r = run("bench", "live", "--rate", "2000000", "--seconds", "0.1", "--input", "test-data/default.aedat4", "--server-encodes", "--json");
        assertEquals(200_000L, ((Number) r.get("events")).longValue());
        assertEquals(((Number) r.get("chain_alone_events_out")).longValue(), ((Number) r.get("events_out")).longValue());
        assertTrue(String.valueOf(r.get("server_encodes")).startsWith("yes"));
    }

    @Test
    void randomEventsStillTheDefault() {
        Map<?, ?> r = run("bench", "live", "--rate", "max", "--seconds", "0.05", "--json");
        assertEquals("random events", r.get("input"));
        assertEquals("346x260", r.get("sensor"));
        assertEquals(((Number) r.get("chain_alone_events_out")).longValue(), ((Number) r.get("events_out")).longValue());
    }
}
