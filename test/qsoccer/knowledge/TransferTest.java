package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;

import org.junit.jupiter.api.Test;

/** Merging adds frequencies and weights average rewards by them; each member continues from a copy. */
class TransferTest {
    static final long S = 0b110L;
    static final long U = 0b1L;
    static final long W = 1L << 20;

    @Test
    void mergeWeightsByFrequencyAndKeepsDisjointData() {
        QTable a = new QTable();
        a.put(S, 4, 2, 10);
        a.put(U, 1, 7, 3.5);
        QTable b = new QTable();
        b.put(S, 4, 3, 20);
        b.put(W, 28, 1, -2);
        QTable m = Transfer.merge(List.of(a, b));
        // (2 * 10 + 3 * 20) / (2 + 3) = 80 / 5 = 16.
        assertEquals(5, m.visits(S, 4));
        assertEquals(16.0, m.q(S, 4));
        assertEquals(7, m.visits(U, 1));
        assertEquals(3.5, m.q(U, 1));
        assertEquals(1, m.visits(W, 28));
        assertEquals(-2.0, m.q(W, 28));
        assertEquals(3, m.size());
        assertEquals(2, a.size(), "merge leaves its inputs alone");
        assertEquals(10.0, a.q(S, 4));
    }

    @Test
    void threeWayMergeAndExactSingleContributor() {
        QTable a = new QTable();
        QTable b = new QTable();
        QTable c = new QTable();
        a.put(S, 1, 1, 0);
        b.put(S, 1, 1, 30);
        c.put(S, 1, 2, 60);
        c.put(U, 2, 3, 0.1);
        QTable m = Transfer.merge(List.of(a, b, c));
        // (0 + 30 + 2 * 60) / 4 = 150 / 4 = 37.5.
        assertEquals(37.5, m.q(S, 1), 1e-12);
        assertEquals(4, m.visits(S, 1));
        // A pair only one table holds keeps its value bit for bit (no v*q/v rounding).
        assertEquals(Double.doubleToLongBits(0.1), Double.doubleToLongBits(m.q(U, 2)));
    }

    @Test
    void eachMemberContinuesFromItsOwnCopyOfTheMergedData() {
        QTable a = new QTable();
        a.put(S, 4, 2, 10);
        QTable b = new QTable();
        b.put(S, 4, 3, 20);
        b.put(W, 5, 1, 1);
        QTable m = Transfer.share(List.of(a, b));
        for (QTable t : List.of(a, b)) {
            assertEquals(m.data(), t.data());
            assertNotSame(m, t);
        }
        a.update(S, 4, 100); // a learns on: (5 * 16 + 100) / 6 = 30
        assertEquals(30.0, a.q(S, 4), 1e-12);
        assertEquals(6, a.visits(S, 4));
        assertEquals(16.0, b.q(S, 4), "b is unaffected");
        assertEquals(16.0, m.q(S, 4), "the merged table is unaffected");
    }

    @Test
    void theSameTableTwiceIsRefused() {
        QTable a = new QTable();
        assertThrows(IllegalArgumentException.class, () -> Transfer.merge(List.of(a, a)));
        assertEquals(0, Transfer.merge(List.of()).size());
    }
}
