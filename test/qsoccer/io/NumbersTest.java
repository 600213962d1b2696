package qsoccer.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.math.BigInteger;

import org.junit.jupiter.api.Test;

/** Decimal numbers only: what Double.toString writes and what a person types, nothing Java also reads. */
class NumbersTest {
    @Test
    void readsDecimals() {
        assertEquals(10.0, Numbers.decimal("10"));
        assertEquals(-0.5, Numbers.decimal("-0.5"));
        assertEquals(0.5, Numbers.decimal(".5"));
        assertEquals(5.0, Numbers.decimal("5."));
        assertEquals(1e-5, Numbers.decimal("1.0E-5"));
        assertEquals(1000.0, Numbers.decimal("1e3"));
        double x = 0.1 + 0.2;
        assertEquals(x, Numbers.decimal(Double.toString(x)), "round trip of Double.toString");
    }

    @Test
    void refusesWhatJavaAloneWouldAlsoRead() {
        for (String s : new String[] {"1d", "1f", "0x1p3", "NaN", "Infinity", "-Infinity", " 1", "1 ", "1,5", "", ".", "e5", "1e"}) {
            assertThrows(NumberFormatException.class, () -> Numbers.decimal(s), s);
        }
    }

    @Test
    void readsWholeNumbersOfAnySizeAndNothingElse() {
        assertEquals(new BigInteger("12345678901234567890"), Numbers.whole("12345678901234567890"));
        assertEquals(BigInteger.valueOf(-7), Numbers.whole("-7"));
        assertEquals(BigInteger.valueOf(3), Numbers.whole("+3"));
        for (String s : new String[] {"", "-", "1.0", "1e3", " 1", "0x10", "\uff15", "1_000", "12a"}) {
            assertThrows(NumberFormatException.class, () -> Numbers.whole(s), s);
        }
    }
}
