package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The open-addressing index agrees with a HashMap through many growths and keeps insertion order. */
class LongIndexTest {
    @Test
    void manyRandomKeysThroughGrowth() {
        SplittableRandom rng = new SplittableRandom(11);
        LongIndex idx = new LongIndex();
        Map<Long, Integer> ref = new HashMap<>();
        List<Long> order = new ArrayList<>();
        for (int i = 0; i < 200_000; i++) {
            // Mostly packed-key shaped values (40 bits), some repeats, some full-range and negative.
            long k = i % 5 == 0 ? order.isEmpty() ? 0 : order.get(rng.nextInt(order.size()))
                    : i % 7 == 0 ? rng.nextLong() : rng.nextLong(1L << 40);
            int before = idx.size();
            int at = idx.insert(k);
            Integer known = ref.get(k);
            if (known == null) {
                assertEquals(before, at, "a new key gets the next index");
                ref.put(k, at);
                order.add(k);
            } else {
                assertEquals(known.intValue(), at);
                assertEquals(before, idx.size());
            }
        }
        assertEquals(ref.size(), idx.size());
        for (Map.Entry<Long, Integer> e : ref.entrySet()) {
            assertEquals(e.getValue().intValue(), idx.indexOf(e.getKey()));
        }
        for (int i = 0; i < order.size(); i++) {
            assertEquals(order.get(i).longValue(), idx.key(i), "insertion order");
        }
        for (int i = 0; i < 10_000; i++) {
            long k = rng.nextLong();
            assertEquals(ref.containsKey(k) ? ref.get(k) : -1, idx.indexOf(k));
        }
    }

    @Test
    void keysDifferingOnlyInLowBitsAndZero() {
        LongIndex idx = new LongIndex(1);
        for (long k = 0; k < 5000; k++) {
            assertEquals((int) k, idx.insert(k << 5 | 1));
        }
        assertEquals(-1, idx.indexOf(0));
        assertEquals(4999, idx.indexOf(4999L << 5 | 1));
    }

    @Test
    void copyIsIndependent() {
        LongIndex a = new LongIndex();
        a.insert(7);
        LongIndex b = a.copy();
        b.insert(8);
        assertEquals(1, a.size());
        assertEquals(-1, a.indexOf(8));
        assertEquals(1, b.indexOf(8));
    }

    @Test
    void sameInsertionsSameOrder() {
        LongIndex a = new LongIndex();
        LongIndex b = new LongIndex(1000);
        SplittableRandom rng = new SplittableRandom(5);
        for (int i = 0; i < 3000; i++) {
            long k = rng.nextLong();
            a.insert(k);
            b.insert(k);
        }
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.key(i), b.key(i));
        }
    }
}
