package io.aerkit.io;

import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Json on Jackson writes what the hand-written writer it replaced wrote (the expected texts are
 * that writer's output for the same map, taken before it was removed), and parses to Long, Double,
 * ordered maps and lists; syntax errors carry the source, line and column.
 */
class JsonTest {
    private static Map<String, Object> sample() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("i", 3L);
        m.put("d", 2.0);
        m.put("x", 1.0 / 3);
        m.put("big", 2.5e20);
        m.put("tiny", 1.5e-7);
        m.put("nan", Double.NaN);
        m.put("da", new double[]{0.5, 1});
        m.put("e", Map.of());
        m.put("ea", List.of());
        m.put("p", Path.of("a/b"));
        m.put("s", "q\"\n\u0001é");
        m.put("list", List.of(Map.of("k", 1), 2));
        return m;
    }

    @Test
    void writesTheLayoutAndNumbersAerkitAlwaysWrote() {
        assertEquals("{\n  \"i\": 3,\n  \"d\": 2,\n  \"x\": 0.333333,\n  \"big\": 2.5e+20,\n  \"tiny\": 1.5e-07,\n  \"nan\": null,\n"
                + "  \"da\": [0.5, 1],\n  \"e\": {},\n  \"ea\": [],\n  \"p\": \"a/b\",\n  \"s\": \"q\\\"\\n\\u0001é\",\n"
                + "  \"list\": [{\n      \"k\": 1\n    }, 2]\n}", Json.write(sample()));
        assertEquals("{\"i\":3,\"d\":2,\"x\":0.333333,\"big\":2.5e+20,\"tiny\":1.5e-07,\"nan\":null,\"da\":[0.5,1],\"e\":{},\"ea\":[],"
                + "\"p\":\"a/b\",\"s\":\"q\\\"\\n\\u0001é\",\"list\":[{\"k\":1},2]}", Json.writeLine(sample()));
    }

    @Test
    @SuppressWarnings("unchecked")
    void parsesBackInOrderWithLongsAndDoubles() {
        Map<String, Object> m = (Map<String, Object>) Json.parse(Json.write(sample()));
        assertEquals(List.of("i", "d", "x", "big", "tiny", "nan", "da", "e", "ea", "p", "s", "list"), List.copyOf(m.keySet()));
        assertEquals(3L, m.get("i"));
        assertEquals(2L, m.get("d"));
        assertEquals(0.333333, (Double) m.get("x"));
        assertEquals(2.5e20, (Double) m.get("big"));
        assertEquals(1.5e-7, (Double) m.get("tiny"));
        assertEquals(List.of(0.5, 1L), m.get("da"));
        assertEquals("q\"\n\u0001é", m.get("s"));
        assertInstanceOf(Long.class, ((Map<String, Object>) ((List<Object>) m.get("list")).get(0)).get("k"));
        assertTrue(m.containsKey("nan") && m.get("nan") == null);
    }

    @Test
    void syntaxErrorsNameTheSourceLineAndColumn() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Json.parse("{\n  \"a\": 1,\n  \"b\": 2\n  \"c\": 3\n}", "f.json"));
        assertTrue(e.getMessage().startsWith("f.json: line 4, column 3: Unexpected character ('\"'"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> Json.parse("{\"a\": 1", "f.json"));
        assertTrue(e.getMessage().startsWith("f.json: line 1, column 8: Unexpected end-of-input"), e.getMessage());
        assertTrue(e.getMessage().endsWith("(start marker at line 1, column 1)"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> Json.parse("{\"a\": 1} x", "f.json"));
        assertTrue(e.getMessage().startsWith("f.json: line 1, column 10: "), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> Json.parse("{\"a\": 1, \"a\": 2}", "f.json"));
        assertTrue(e.getMessage().contains("Duplicate field 'a'"), e.getMessage());
    }
}
