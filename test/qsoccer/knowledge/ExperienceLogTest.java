package qsoccer.knowledge;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** Rewards propagate back along the chain with the averaged rule, and the caps hold. */
class ExperienceLogTest {
    static final long S1 = 0b001L;
    static final long S2 = 0b010L;
    static final long S3 = 0b100L;

    @Test
    void chainOfThreeTwoEpisodes() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 1, 0.0);
        log.record(S2, 2, 0.3);
        log.record(S3, 3, 0.6);
        assertEquals(3, log.reward(100, t, 0.9));
        // Episode 1, first visits (a = 1), newest first:
        //   Q(s3,a3) = 100
        //   Q(s2,a2) = 0.9 * maxQ(s3) = 0.9 * 100 = 90
        //   Q(s1,a1) = 0.9 * maxQ(s2) = 0.9 * 90  = 81
        assertEquals(100.0, t.q(S3, 3));
        assertEquals(90.0, t.q(S2, 2));
        assertEquals(81.0, t.q(S1, 1));
        assertEquals(0, log.size(), "the reward empties the chain");

        log.record(S1, 1, 10.0);
        log.record(S2, 2, 10.3);
        log.record(S3, 3, 10.6);
        log.reward(0, t, 0.9);
        // Episode 2, second visits (a = 1/2), newest first, each reading the fresh Q of its successor:
        //   Q(s3,a3) = (100 + 0) / 2                          = 50
        //   target(s2) = 0.9 * maxQ(s3) = 0.9 * 50 = 45;   Q(s2,a2) = (90 + 45) / 2    = 67.5
        //   target(s1) = 0.9 * maxQ(s2) = 0.9 * 67.5 = 60.75; Q(s1,a1) = (81 + 60.75) / 2 = 70.875
        // (Not 50, 45, 40.5: that would be the mean of the first-episode values, not of the targets.)
        assertEquals(50.0, t.q(S3, 3), 1e-12);
        assertEquals(67.5, t.q(S2, 2), 1e-12);
        assertEquals(70.875, t.q(S1, 1), 1e-12);
        assertEquals(2, t.visits(S1, 1));
        assertEquals(2, t.visits(S2, 2));
        assertEquals(2, t.visits(S3, 3));
        assertEquals(3, t.size());
    }

    @Test
    void maxUsesEveryActionSeenInTheSuccessorState() {
        QTable t = new QTable();
        t.update(S2, 9, 200); // an earlier, better action in s2
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 1, 0);
        log.record(S2, 2, 1);
        log.reward(10, t, 0.5);
        // Q(s2,2) = 10; Q(s1,1) = 0.5 * max(Q(s2,2)=10, Q(s2,9)=200) = 100.
        assertEquals(10.0, t.q(S2, 2));
        assertEquals(100.0, t.q(S1, 1));
    }

    @Test
    void aPairRepeatedInTheChainIsVisitedEachTime() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 4, 0);
        log.record(S1, 4, 0.2);
        log.reward(100, t, 0.9);
        // Newest: Q = 100 (v=1); older: target 0.9 * maxQ(s1) = 90, Q = (100 + 90) / 2 = 95 (v=2).
        assertEquals(95.0, t.q(S1, 4), 1e-12);
        assertEquals(2, t.visits(S1, 4));
    }

    @Test
    void decisionsBeyondTheCountCapAreNotUpdated() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog(2, Double.POSITIVE_INFINITY);
        log.record(S1, 1, 0);
        log.record(S2, 2, 1);
        log.record(S3, 3, 2);
        assertEquals(2, log.size());
        assertEquals(2, log.reward(100, t, 0.9));
        assertEquals(100.0, t.q(S3, 3));
        assertEquals(90.0, t.q(S2, 2));
        assertEquals(0, t.visits(S1, 1), "dropped unrewarded");
        assertEquals(2, t.size());
    }

    @Test
    void defaultCapIs64() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        for (int i = 0; i < 100; i++) {
            log.record(i, 1, i * 0.25);
        }
        assertEquals(64, log.reward(1, t, 0.9));
        assertEquals(64, t.size());
        assertEquals(0, t.visits(35, 1));
        assertEquals(1, t.visits(36, 1));
        assertEquals(1.0, t.q(99, 1));
    }

    @Test
    void decisionsBeyondTheTimeCapAreNotUpdated() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog(64, 1.0);
        log.record(S1, 1, 0.0);
        log.record(S2, 2, 0.5); // 1.5 s before the newest: dropped
        log.record(S3, 3, 1.5); // 0.5 s before: kept
        log.record(S1, 5, 2.0); // newest
        assertEquals(2, log.reward(100, t, 0.9));
        assertEquals(100.0, t.q(S1, 5));
        assertEquals(90.0, t.q(S3, 3));
        assertEquals(0, t.visits(S2, 2));
        assertEquals(0, t.visits(S1, 1));
    }

    @Test
    void rewardWithNoPendingDecisionReachesNothing() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 1, 0);
        log.reward(100, t, 0.9);
        assertEquals(0, log.reward(50, t, 0.9));
        assertEquals(100.0, t.q(S1, 1));
        log.record(S2, 2, 1);
        log.clear();
        assertEquals(0, log.reward(50, t, 0.9), "cleared decisions are dropped");
        assertEquals(0, t.visits(S2, 2));
    }

    @Test
    void gammaZeroRewardsOnlyTheNewest() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 1, 0);
        log.record(S2, 2, 1);
        log.reward(100, t, 0);
        assertEquals(100.0, t.q(S2, 2));
        assertEquals(0.0, t.q(S1, 1));
        assertEquals(1, t.visits(S1, 1), "still a visit, with target 0");
    }

    @Test
    void refusesBadArguments() {
        ExperienceLog log = new ExperienceLog();
        QTable t = new QTable();
        assertThrows(IllegalArgumentException.class, () -> new ExperienceLog(0, 1));
        assertThrows(IllegalArgumentException.class, () -> new ExperienceLog(1, 0));
        assertThrows(IllegalArgumentException.class, () -> new ExperienceLog(1, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> log.record(S1, 29, 0));
        assertThrows(IllegalArgumentException.class, () -> log.reward(1, t, 1.5));
        assertThrows(IllegalArgumentException.class, () -> log.reward(Double.NaN, t, 0.9));
    }

    @Test
    void rewardEarlierCreditsTheEarningDecisionAndKeepsTheLaterOnes() {
        QTable t = new QTable();
        ExperienceLog log = new ExperienceLog();
        log.record(S1, 1, 0.0);
        log.record(S2, 2, 0.3);   // the kick
        log.record(S3, 3, 0.6);   // decided again after kicking
        // The pass is completed: its reward belongs to the kick, one decision back.
        assertEquals(2, log.rewardEarlier(1, 90, t, 0.9));
        assertEquals(90.0, t.q(S2, 2), 1e-12);
        assertEquals(81.0, t.q(S1, 1), 1e-12);
        assertEquals(0, t.visits(S3, 3));
        assertEquals(1, log.size(), "the later decision waits for the next reward");
        assertEquals(1, log.reward(40, t, 0.9));
        assertEquals(40.0, t.q(S3, 3), 1e-12);
        // Asking further back than the chain reaches rewards nothing and keeps the chain.
        log.record(S1, 4, 1.0);
        assertEquals(0, log.rewardEarlier(3, 50, t, 0.9));
        assertEquals(1, log.size());
    }
}
