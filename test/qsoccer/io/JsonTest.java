package qsoccer.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

/** The JSON reader takes exactly RFC 8259's grammar and says where a text leaves it; the writer's text reads back. */
class JsonTest {
    @Test
    void readsEveryKindOfValue() {
        Object v = Json.parse(" {\"cmd\":\"reset\",\"seed\":9223372036854775807,\"minutes\":0.5,\"control\":[7,9],"
                + "\"on\":true,\"off\":false,\"none\":null,\"nested\":{\"a\":[[],{}]},\"e\":-1.5E+2}\n");
        Map<?, ?> m = (Map<?, ?>) v;
        assertEquals(List.of("cmd", "seed", "minutes", "control", "on", "off", "none", "nested", "e"),
                List.copyOf(m.keySet()), "members keep their order");
        assertEquals("reset", m.get("cmd"));
        assertEquals(Long.MAX_VALUE, ((BigDecimal) m.get("seed")).longValueExact(), "integers stay exact");
        assertEquals(0.5, ((BigDecimal) m.get("minutes")).doubleValue());
        assertEquals(List.of(new BigDecimal(7), new BigDecimal(9)), m.get("control"));
        assertEquals(Boolean.TRUE, m.get("on"));
        assertEquals(Boolean.FALSE, m.get("off"));
        assertTrue(m.containsKey("none"));
        assertNull(m.get("none"));
        assertEquals(Map.of("a", List.of(List.of(), Map.of())), m.get("nested"));
        assertEquals(-150.0, ((BigDecimal) m.get("e")).doubleValue());
        assertEquals(new BigDecimal("-0"), Json.parse("-0"));
        assertEquals("x", Json.parse("\"x\""));
    }

    @Test
    void readsEscapes() {
        assertEquals("a\"b\\c/d\b\f\n\r\t\u00e9\u20ac", Json.parse("\"a\\\"b\\\\c\\/d\\b\\f\\n\\r\\t\\u00e9\\u20AC\""));
        assertEquals("\uD83D\uDE00", Json.parse("\"\\ud83d\\ude00\""), "a pair of escapes is one character");
        assertEquals("\u00e9", Json.parse("\"\u00e9\""), "characters beyond ASCII as they are");
    }

    private static String refusal(String text) {
        BadInputException e = assertThrows(BadInputException.class, () -> Json.parse(text), text);
        assertTrue(e.getMessage().startsWith("malformed JSON at character "), e.getMessage());
        return e.getMessage();
    }

    @Test
    void refusesWhatTheGrammarDoesNotHave() {
        for (String bad : new String[] {"", " ", "{", "}", "[1,]", "{\"a\":1,}", "{'a':1}", "{a:1}", "[1 2]",
            "{\"a\" 1}", "01", "-", "1.", ".5", "1e", "+1", "NaN", "Infinity", "tru", "nul", "True", "\"abc",
            "\"a\nb\"", "\"\\x\"", "\"\\u12\"", "\"\\u12g4\"", "\"\\ud83d\"", "\"\\ude00\"", "\"\\ud83d\\u0041\"",
            "{} {}", "1 2", "[1]x", "\u00a0[]", "{\"a\":1,\"a\":2}", "1e99999999999"}) {
            refusal(bad);
        }
    }

    @Test
    void saysWhereAndWhat() {
        assertEquals("malformed JSON at character 9: expected \",\" or \"}\" after a member, found \"]\"",
                refusal("{\"a\":[1]]"));
        assertEquals("malformed JSON at character 1: expected a value, found the end of the text", refusal(""));
        assertEquals("malformed JSON at character 8: the name \"a\" appears twice in one object", refusal("{\"a\":1,\"a\":2}"));
        assertEquals("malformed JSON at character 2: a number may not start with 0 followed by digits", refusal("01"));
        assertTrue(refusal("{\"cmd\":'reset'}").contains("found \"'\""));
    }

    @Test
    void refusesNestingDeeperThanTheLimit() {
        String ok = "[".repeat(Json.MAX_DEPTH) + "]".repeat(Json.MAX_DEPTH);
        Json.parse(ok);
        String deep = "[".repeat(100_000) + "]".repeat(100_000);
        assertTrue(refusal(deep).contains("nested deeper than"));
    }

    @Test
    void writesAsciiThatReadsBack() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("s", "qu\"ote\\ tab\t nl\n \u0001 \u00e9 \uD83D\uDE00 \u2028");
        m.put("n", 42);
        m.put("d", 2.5);
        m.put("whole", 3.0);
        m.put("big", new BigDecimal("12345678901234567890"));
        m.put("b", true);
        m.put("z", null);
        m.put("l", Arrays.asList(1, "two", null, List.of()));
        String text = Json.write(m);
        assertTrue(text.chars().allMatch(c -> c >= 0x20 && c < 0x7f), text);
        assertEquals("{\"s\":\"qu\\\"ote\\\\ tab\\t nl\\n \\u0001 \\u00e9 \\ud83d\\ude00 \\u2028\",\"n\":42,\"d\":2.5,"
                + "\"whole\":3,\"big\":12345678901234567890,\"b\":true,\"z\":null,\"l\":[1,\"two\",null,[]]}", text);
        Map<?, ?> back = (Map<?, ?>) Json.parse(text);
        assertEquals(m.get("s"), back.get("s"));
        assertEquals(new BigDecimal("12345678901234567890"), back.get("big"));
        assertThrows(IllegalArgumentException.class, () -> Json.write(Double.NaN));
    }
}
