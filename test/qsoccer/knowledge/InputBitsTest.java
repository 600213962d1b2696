package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The 35-character text, input 1 first, and the numeric order that sorts like the text. */
class InputBitsTest {
    @Test
    void inputOneIsTheFirstCharacter() {
        assertEquals("10000000000000000000000000000000000", InputBits.toString(1L));
        assertEquals("00000000000000000000000000000000001", InputBits.toString(1L << 34));
        assertEquals(0b101L, InputBits.parse("10100000000000000000000000000000000"));
    }

    @Test
    void parseRefusesWrongLengthAndCharacters() {
        assertEquals(-1, InputBits.parse("1010"));
        assertEquals(-1, InputBits.parse("1010000000000000000000000000000000x"));
        assertEquals(-1, InputBits.parse("101000000000000000000000000000000000"));
    }

    @Test
    void roundTripAndTextOrder() {
        SplittableRandom rng = new SplittableRandom(1);
        for (int i = 0; i < 10_000; i++) {
            long a = rng.nextLong(1L << 35);
            long b = rng.nextLong(1L << 35);
            assertEquals(a, InputBits.parse(InputBits.toString(a)));
            assertEquals(a, InputBits.fromTextOrder(InputBits.textOrder(a)));
            assertEquals(Integer.signum(InputBits.toString(a).compareTo(InputBits.toString(b))),
                    Long.signum(Long.compare(InputBits.textOrder(a), InputBits.textOrder(b))));
        }
    }
}
