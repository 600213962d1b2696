package qsoccer.policy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;

/** The random policy picks every legal action, uniformly, and never an illegal one. */
class RandomPolicyTest {
    @Test
    void onlyLegalActionsAndAllOfThem() {
        RandomPolicy p = new RandomPolicy();
        Decision d = new Decision(new SplittableRandom(5));
        for (boolean hasBall : new boolean[] {true, false}) {
            d.legalMask = Action.legalMask(hasBall);
            int[] counts = new int[Action.COUNT + 1];
            int n = 56_000;
            for (int i = 0; i < n; i++) {
                int a = p.choose(d);
                assertTrue(Action.of(a).legal(hasBall), "illegal " + a + " hasBall=" + hasBall);
                counts[a]++;
            }
            int legal = Integer.bitCount(d.legalMask);
            double expected = (double) n / legal;
            for (int a = 1; a <= Action.COUNT; a++) {
                if (Action.of(a).legal(hasBall)) {
                    // Uniform: each count within 6 standard deviations of n/legal.
                    double sd = Math.sqrt(expected * (1 - 1.0 / legal));
                    assertTrue(Math.abs(counts[a] - expected) < 6 * sd, "action " + a + " count " + counts[a]);
                } else {
                    assertEquals(0, counts[a]);
                }
            }
        }
    }

    @Test
    void arbitraryMasks() {
        RandomPolicy p = new RandomPolicy();
        Decision d = new Decision(new SplittableRandom(9));
        SplittableRandom r = new SplittableRandom(1);
        for (int i = 0; i < 10_000; i++) {
            int mask = r.nextInt(1, 1 << 28);
            d.legalMask = mask;
            assertTrue(Action.inMask(mask, p.choose(d)));
        }
    }
}
