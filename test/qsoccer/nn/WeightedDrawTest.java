package qsoccer.nn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The guided draw picks exactly the example the full binary search picks. */
class WeightedDrawTest {
    private static int fullSearch(long[] c, long x) {
        return WeightedDraw.firstAbove(c, x, 0, c.length - 1);
    }

    private static long[] cumulative(int[] weights) {
        long[] c = new long[weights.length];
        long total = 0;
        for (int e = 0; e < weights.length; e++) {
            total += weights[e];
            c[e] = total;
        }
        return c;
    }

    @Test
    void agreesWithTheBinarySearchOnEveryDrawOfSmallSets() {
        SplittableRandom r = new SplittableRandom(3);
        for (int trial = 0; trial < 2_000; trial++) {
            int n = 1 + r.nextInt(40);
            int[] w = new int[n];
            // Zeros (never drawn), ones, and now and then a heavy example, as state visits are.
            for (int e = 0; e < n; e++) {
                int kind = r.nextInt(10);
                w[e] = kind < 2 ? 0 : kind < 8 ? 1 : r.nextInt(1, 200);
            }
            w[r.nextInt(n)] += 1;
            long[] c = cumulative(w);
            WeightedDraw d = new WeightedDraw(c);
            for (long x = 0; x < c[n - 1]; x++) {
                assertEquals(fullSearch(c, x), d.index(x), "trial " + trial + ", x = " + x);
            }
        }
    }

    @Test
    void agreesWithTheBinarySearchOnLargeSkewedSets() {
        SplittableRandom r = new SplittableRandom(4);
        int n = 50_000;
        int[] w = new int[n];
        for (int e = 0; e < n; e++) {
            w[e] = r.nextInt(5) == 0 ? r.nextInt(1, 5_000) : r.nextInt(3);
        }
        long[] c = cumulative(w);
        WeightedDraw d = new WeightedDraw(c);
        long total = c[n - 1];
        for (int k = 0; k < 200_000; k++) {
            long x = r.nextLong(total);
            assertEquals(fullSearch(c, x), d.index(x), "x = " + x);
        }
        assertEquals(fullSearch(c, 0), d.index(0));
        assertEquals(fullSearch(c, total - 1), d.index(total - 1));
    }

    @Test
    void refusesWeightsThatAddUpToNothing() {
        assertThrows(IllegalArgumentException.class, () -> new WeightedDraw(new long[0]));
        assertThrows(IllegalArgumentException.class, () -> new WeightedDraw(new long[] {0, 0}));
    }
}
