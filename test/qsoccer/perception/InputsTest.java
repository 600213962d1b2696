package qsoccer.perception;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.Test;

/** The 35-input vector's helpers: bit access, the 35-character string (input 1 first), parsing and names. */
class InputsTest {
    private static final long MASK = (1L << Inputs.COUNT) - 1;

    @Test
    @DisplayName("toString/parse round trip for random and extreme vectors")
    void roundTrip() {
        SplittableRandom rng = new SplittableRandom(3);
        long[] fixed = {0L, MASK, 1L, 1L << 34, 0x5555555555L & MASK};
        for (long bits : fixed) {
            assertEquals(bits, Inputs.parse(Inputs.toString(bits)));
        }
        for (int k = 0; k < 1000; k++) {
            long bits = rng.nextLong() & MASK;
            String s = Inputs.toString(bits);
            assertEquals(Inputs.COUNT, s.length());
            assertEquals(bits, Inputs.parse(s));
            StringBuilder sb = new StringBuilder();
            Inputs.append(sb, bits);
            assertEquals(s, sb.toString());
        }
    }

    @Test
    @DisplayName("input 1 is the first character, input 35 the last")
    void inputOneIsFirstCharacter() {
        String one = Inputs.toString(Inputs.set(0L, 1));
        assertEquals('1', one.charAt(0));
        assertEquals("1" + "0".repeat(34), one);
        assertEquals("0".repeat(34) + "1", Inputs.toString(Inputs.set(0L, 35)));
        long parsed = Inputs.parse("1" + "0".repeat(34));
        assertTrue(Inputs.get(parsed, 1));
        for (int n = 2; n <= 35; n++) {
            assertFalse(Inputs.get(parsed, n));
        }
        for (int n = 1; n <= 35; n++) {
            String s = Inputs.toString(Inputs.set(0L, n));
            assertEquals(n - 1, s.indexOf('1'), "input " + n);
            assertEquals(n - 1, s.lastIndexOf('1'), "input " + n);
        }
    }

    @Test
    @DisplayName("parse refuses anything but 35 characters of 0 and 1")
    void parseRefusesBadStrings() {
        assertEquals(-1, Inputs.parse("0".repeat(34)));
        assertEquals(-1, Inputs.parse("0".repeat(36)));
        assertEquals(-1, Inputs.parse(""));
        assertEquals(-1, Inputs.parse("0".repeat(34) + "2"));
        assertEquals(-1, Inputs.parse("x" + "0".repeat(34)));
    }

    @Test
    @DisplayName("name(n) exists, is distinct and non-empty for 1..35 and follows Table 4-4")
    void names() {
        Set<String> seen = new HashSet<>();
        for (int n = 1; n <= Inputs.COUNT; n++) {
            String name = Inputs.name(n);
            assertNotNull(name, "input " + n);
            assertFalse(name.isBlank(), "input " + n);
            assertTrue(seen.add(name), "duplicate name " + name);
        }
        assertEquals(35, Inputs.COUNT);
        assertEquals("own team has ball", Inputs.name(Inputs.TEAM_HAS_BALL));
        assertEquals("obstruction", Inputs.name(Inputs.OBSTRUCTION));
        assertEquals("can pass", Inputs.name(Inputs.CAN_PASS));
        assertEquals("I am attacker", Inputs.name(Inputs.I_AM_ATTACKER));
        assertEquals(1, Inputs.TEAM_HAS_BALL);
        assertEquals(6, Inputs.OBSTRUCTION);
        assertEquals(20, Inputs.IN_DEFENSIVE_THIRD);
        assertEquals(26, Inputs.CAN_PASS);
        assertEquals(32, Inputs.I_AM_GOALKEEPER);
        assertEquals(35, Inputs.I_AM_ATTACKER);
        // The encoder sets input 32 + the role's ordinal: the roles' order is the inputs'.
        assertEquals(Inputs.I_AM_GOALKEEPER, Inputs.I_AM_GOALKEEPER + qsoccer.match.Role.GK.ordinal());
        assertEquals(Inputs.I_AM_DEFENDER, Inputs.I_AM_GOALKEEPER + qsoccer.match.Role.DEF.ordinal());
        assertEquals(Inputs.I_AM_MIDFIELDER, Inputs.I_AM_GOALKEEPER + qsoccer.match.Role.MID.ordinal());
        assertEquals(Inputs.I_AM_ATTACKER, Inputs.I_AM_GOALKEEPER + qsoccer.match.Role.ATT.ordinal());
    }

    @Test
    @DisplayName("set/get touch only bit n-1")
    void setAndGet() {
        for (int n = 1; n <= 35; n++) {
            long b = Inputs.set(0L, n);
            assertEquals(1L << (n - 1), b);
            for (int k = 1; k <= 35; k++) {
                assertEquals(k == n, Inputs.get(b, k));
            }
        }
    }
}
