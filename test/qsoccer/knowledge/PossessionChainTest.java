package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** Goal credit along a short possession, by hand. */
class PossessionChainTest {
    @Test
    void everyDecisionOfThePossessionGetsTheGoalDecayedByItsSecondsBeforeIt() {
        QTable t = new QTable();
        PossessionChain c = new PossessionChain();
        c.record(0b1L, 15, 10.0);   // a pass, 4 s before the goal
        c.record(0b10L, 1, 12.0);   // a run, 2 s before
        c.record(0b11L, 20, 13.0);  // the shot
        c.markShot();
        assertEquals(3, c.credit(14.0, 1000, 0.9, true, t));
        assertEquals(656.1, t.q(0b1L, 15), 1e-9);   // 1000 * 0.9^4
        assertEquals(810.0, t.q(0b10L, 1), 1e-9);   // 1000 * 0.9^2
        assertEquals(1000.0, t.q(0b11L, 20), 1e-9); // the scoring shot: the goal itself
        assertEquals(0, c.size());
    }

    @Test
    void theConcedingSidesDecisionsPayTheCostAndAverageWithWhatTheyHad() {
        QTable t = new QTable();
        t.update(0b1L, 3, 100);
        PossessionChain c = new PossessionChain();
        c.record(0b1L, 3, 20.0);
        c.record(0b1L, 3, 21.0);
        c.markShot();
        // Not his shot (shot = false): both decisions decay. Targets -500*0.9^2 = -405 and -500*0.9 = -450.
        c.credit(22.0, -500, 0.9, false, t);
        assertEquals(3, t.visits(0b1L, 3));
        assertEquals((100 - 405 - 450) / 3.0, t.q(0b1L, 3), 1e-9);
    }

    @Test
    void aFullRingKeepsTheNewestAndTheShotMarkFollowsIt() {
        QTable t = new QTable();
        PossessionChain c = new PossessionChain(2);
        c.record(0b1L, 1, 0.0);
        c.record(0b1L, 2, 1.0);
        c.record(0b1L, 20, 2.0);
        c.markShot();
        assertEquals(2, c.credit(2.0, 100, 0.5, true, t));
        assertEquals(0, t.visits(0b1L, 1));
        assertEquals(50.0, t.q(0b1L, 2), 1e-12);
        assertEquals(100.0, t.q(0b1L, 20), 1e-12);
    }
}
