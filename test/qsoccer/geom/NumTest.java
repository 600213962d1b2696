package qsoccer.geom;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class NumTest {
    private static final double[] SPECIAL = {Double.NaN, 0.0, -0.0, 1.0, -1.0, Double.MIN_VALUE, -Double.MIN_VALUE,
        Double.MAX_VALUE, -Double.MAX_VALUE, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 52.5, -52.5,
        Double.longBitsToDouble(0x7ff8000000000123L)};

    private static void same(double a, double b) {
        assertEquals(Double.doubleToRawLongBits(Math.max(a, b)), Double.doubleToRawLongBits(Num.max(a, b)),
                "max(" + a + ", " + b + ")");
        assertEquals(Double.doubleToRawLongBits(Math.min(a, b)), Double.doubleToRawLongBits(Num.min(a, b)),
                "min(" + a + ", " + b + ")");
    }

    @Test
    void maxAndMinEqualTheLibraryForEveryPairOfSpecialValues() {
        for (double a : SPECIAL) {
            for (double b : SPECIAL) {
                same(a, b);
            }
        }
    }

    @Test
    void maxAndMinEqualTheLibraryOnRandomPairs() {
        SplittableRandom r = new SplittableRandom(1);
        for (int i = 0; i < 100_000; i++) {
            double a = r.nextDouble(-100, 100);
            double b = i % 4 == 0 ? a : i % 4 == 1 ? -a : r.nextDouble(-100, 100);
            same(a, b);
        }
    }
}
