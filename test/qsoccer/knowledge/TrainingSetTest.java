package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The filter keeps, per distinct input vector, the best-rewarded action with its tie-breaks. */
class TrainingSetTest {
    static final long A = InputBits.parse("10000000000000000000000000000000000");
    static final long B = InputBits.parse("01000000000000000000000000000000000");
    static final long C = InputBits.parse("00000000000000000000000000000000001");
    static final long D = InputBits.parse("11000000000000000000000000000000000");

    @Test
    void choosesHighestRewardThenFrequencyThenLowestAction() {
        QTable t = new QTable();
        // A: highest average reward wins even with the lowest frequency.
        t.put(A, 3, 50, 40);
        t.put(A, 9, 1, 80);
        t.put(A, 12, 9, 79.5);
        // B: 5 and 6 tie on reward; 6 is more frequent.
        t.put(B, 5, 2, 90);
        t.put(B, 6, 4, 90);
        t.put(B, 1, 100, 10);
        // C: 8 and 20 tie on reward and frequency; the lowest id wins.
        t.put(C, 20, 3, 70);
        t.put(C, 8, 3, 70);
        // D: every known action earned 0; the state is kept with its most tried action.
        t.put(D, 2, 1, 0);
        t.put(D, 4, 2, 0);
        TrainingSet ts = TrainingSet.build(t);
        assertEquals(4, ts.size());
        // Sorted by input text: C (000..1) < B (01..) < A (10..) < D (11..).
        assertArrayEquals(new long[] {C, B, A, D}, ts.inputs());
        assertArrayEquals(new int[] {8, 6, 9, 4}, ts.actions());
        assertArrayEquals(new double[] {70, 90, 80, 0}, ts.rewards());
        assertArrayEquals(new int[] {3, 4, 1, 2}, ts.frequencies());
        // How often each state was met: the frequencies of all its actions.
        assertArrayEquals(new int[] {6, 106, 60, 3}, ts.stateVisits());
        assertEquals(new Datum(B, 6, 4, 90), ts.datum(1));
    }

    @Test
    void agreesWithTheGreedyTableOnRandomData() {
        SplittableRandom rng = new SplittableRandom(3);
        QTable t = new QTable();
        for (int i = 0; i < 5000; i++) {
            // Few states and coarse rewards, so that ties are common.
            t.put(rng.nextLong(40), 1 + rng.nextInt(28), 1 + rng.nextInt(3), rng.nextInt(4) * 10);
        }
        TrainingSet ts = TrainingSet.build(t);
        assertEquals(t.states(), ts.size());
        for (int i = 0; i < ts.size(); i++) {
            long s = ts.inputs(i);
            assertEquals(t.best(s, QTable.ALL_ACTIONS), ts.action(i));
            assertEquals(t.maxQ(s), ts.reward(i));
            assertEquals(t.visits(s, ts.action(i)), ts.frequency(i));
            if (i > 0) {
                assertEquals(-1, Integer.signum(
                        InputBits.toString(ts.inputs(i - 1)).compareTo(InputBits.toString(s))));
            }
        }
    }

    @Test
    void emptyTableEmptySet() {
        assertEquals(0, TrainingSet.build(new QTable()).size());
    }
}
