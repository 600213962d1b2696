package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

/** The averaged Q rule, the per-state maximum, the greedy choice and its tie-breaks. */
class QTableTest {
    static final long S = 0b1011L;
    static final long T = 1L << 34;

    static int mask(int... actions) {
        int m = 0;
        for (int a : actions) {
            m |= 1 << (a - 1);
        }
        return m;
    }

    @Test
    void firstVisitReplacesSecondAveragesFrequencyCounts() {
        QTable t = new QTable();
        assertEquals(0, t.visits(S, 3));
        assertEquals(0.0, t.q(S, 3));
        t.update(S, 3, 100);
        // a = 1/(1+0) = 1: Q = target.
        assertEquals(100.0, t.q(S, 3));
        assertEquals(1, t.visits(S, 3));
        t.update(S, 3, 0);
        // a = 1/(1+1) = 1/2: Q = (100 + 0) / 2.
        assertEquals(50.0, t.q(S, 3));
        assertEquals(2, t.visits(S, 3));
        t.update(S, 3, 20);
        // a = 1/3: Q = (100 + 0 + 20) / 3 = 40, the mean of the three targets.
        assertEquals(40.0, t.q(S, 3), 1e-12);
        assertEquals(3, t.visits(S, 3));
        assertEquals(1, t.size());
    }

    @Test
    void qIsTheRunningMeanOfManyTargets() {
        QTable t = new QTable();
        double sum = 0;
        for (int i = 1; i <= 1000; i++) {
            double target = (i * 37) % 101;
            sum += target;
            t.update(S, 7, target);
        }
        assertEquals(sum / 1000, t.q(S, 7), 1e-9);
        assertEquals(1000, t.visits(S, 7));
    }

    @Test
    void maxQOverSeenActionsOnly() {
        QTable t = new QTable();
        assertEquals(0.0, t.maxQ(S), "no action seen");
        t.update(S, 2, -5);
        // Only a negative value seen: the maximum is -5, not the 0 of unseen actions.
        assertEquals(-5.0, t.maxQ(S));
        t.update(S, 9, 30);
        t.update(S, 28, 12);
        t.update(T, 1, 99);
        assertEquals(30.0, t.maxQ(S));
        assertEquals(99.0, t.maxQ(T));
        assertEquals(mask(2, 9, 28), t.actionsSeen(S));
        assertEquals(2, t.states());
        assertEquals(4, t.size());
    }

    @Test
    void bestHonoursTheLegalMaskAndTies() {
        QTable t = new QTable();
        assertEquals(0, t.best(S, QTable.ALL_ACTIONS), "nothing seen");
        t.update(S, 5, 80);
        t.update(S, 6, 90);
        t.update(S, 7, 90);
        t.update(S, 7, 90); // same Q as 6, more visits
        t.update(S, 8, 70);
        assertEquals(7, t.best(S, QTable.ALL_ACTIONS), "tie on Q goes to the more visited");
        assertEquals(6, t.best(S, mask(5, 6, 8)), "7 illegal");
        assertEquals(5, t.best(S, mask(5, 8)));
        assertEquals(0, t.best(S, mask(1, 2, 3)), "no legal action seen");
        t.update(S, 3, 90);
        t.update(S, 3, 90);
        assertEquals(3, t.best(S, QTable.ALL_ACTIONS), "tie on Q and visits goes to the lowest id");
        t.update(S, 20, 90.0000001);
        assertEquals(20, t.best(S, QTable.ALL_ACTIONS), "highest Q first");
    }

    @Test
    void copyAndAssignAreIndependent() {
        QTable t = new QTable();
        t.update(S, 1, 10);
        QTable c = t.copy();
        t.update(S, 1, 20);
        t.update(T, 2, 5);
        assertEquals(10.0, c.q(S, 1));
        assertEquals(1, c.size());
        QTable d = new QTable();
        d.update(T, 4, 1);
        d.assign(t);
        assertEquals(t.data(), d.data());
        d.update(S, 1, 0);
        assertEquals(15.0, t.q(S, 1));
        assertEquals(0, d.visits(T, 4), "assign replaces, it does not add");
    }

    @Test
    void forEachIsSortedByInputTextThenAction() {
        QTable t = new QTable();
        long[] states = {0b1L, 0b10L, 0b11L, 0L, 1L << 34};
        for (long s : states) {
            t.update(s, 17, 1);
            t.update(s, 2, 1);
        }
        List<String> rows = new ArrayList<>();
        t.forEach((in, a, f, r) -> rows.add(InputBits.toString(in) + String.format("%02d", a)));
        List<String> sorted = new ArrayList<>(rows);
        sorted.sort(null);
        assertEquals(sorted, rows);
        assertEquals(10, rows.size());
    }

    @Test
    void refusesBadArguments() {
        QTable t = new QTable();
        assertThrows(IllegalArgumentException.class, () -> t.update(S, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> t.update(S, 29, 1));
        assertThrows(IllegalArgumentException.class, () -> t.update(1L << 35, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> t.update(S, 1, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> t.put(S, 1, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> t.put(S, 1, 1, Double.POSITIVE_INFINITY));
        assertEquals(0, t.size(), "a refused call leaves no entry");
    }

    @Test
    void changedPairsAreListedOnceInOrderOfFirstChangeUntilCleared() {
        QTable t = new QTable();
        t.update(5L, 3, 10.0);
        t.update(7L, 1, 20.0);
        t.update(5L, 3, 30.0);
        t.absorb(9L, 2, 4, 1.5);
        List<String> seen = new ArrayList<>();
        t.forEachChanged((in, a, f, q) -> seen.add(in + "/" + a + ":" + f + "@" + q));
        assertEquals(List.of("5/3:2@20.0", "7/1:1@20.0", "9/2:4@1.5"), seen);
        assertEquals(3, t.changedCount());
        t.clearChanged();
        assertEquals(0, t.changedCount());
        t.put(7L, 1, 3, 6.0);
        seen.clear();
        t.forEachChanged((in, a, f, q) -> seen.add(in + "/" + a + ":" + f + "@" + q));
        assertEquals(List.of("7/1:3@6.0"), seen);
        assertEquals(3, t.size(), "the data stay");
    }

    @Test
    void changeMarksSurviveTheTableGrowing() {
        QTable t = new QTable();
        for (int i = 0; i < 5_000; i++) {
            t.update(i, 1 + i % 28, i);
        }
        assertEquals(5_000, t.changedCount());
        t.clearChanged();
        t.update(4_999L, 1 + 4_999 % 28, 1.0);
        assertEquals(1, t.changedCount());
    }
}
