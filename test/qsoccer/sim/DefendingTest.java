package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.policy.Policy;
import qsoccer.policy.RulePolicy;

/**
 * A lone rule-team defender against a dribbler who only runs at goal: the press cuts him off
 * where he is going rather than trailing him, and a defender waiting in front keeps his eyes on
 * the ball while he drops, so most such runs end before the box.
 */
class DefendingTest {
    private static final int CARRIER = 9;   // home attacker in the default sheet
    private static final int DEFENDER = 12; // away defender

    /** Share of runs from x = -20 in which the carrier loses the ball before x = 38 or 15 s. */
    private static double robbedShare(double dx, double dy, int trials) {
        int robbed = 0;
        for (int seed = 1; seed <= trials; seed++) {
            Policy[] p = Drills.bystanders();
            p[CARRIER] = Drills.always(Action.DRIBBLE);
            p[DEFENDER] = new RulePolicy();
            Simulation sim = Drills.drill(p, seed);
            Match m = sim.match();
            Drills.park(m.player(CARRIER), -20, 0, 0);
            Drills.park(m.player(DEFENDER), -20 + dx, dy, Math.PI);
            m.giveBall(CARRIER);
            double start = m.time();
            while (m.time() - start < 15 && m.player(CARRIER).x < 38) {
                sim.tick();
                if (m.controller() != CARRIER) {
                    robbed++;
                    break;
                }
            }
        }
        return robbed / (double) trials;
    }

    @Test
    void aDefenderBesideTheRunCutsItOff() {
        double share = robbedShare(8, 3, 40);
        assertTrue(share >= 0.5, "robbed in " + share + " of runs");
    }

    @Test
    void aDefenderChasingFromBehindStillGetsThere() {
        double share = robbedShare(-3, 2, 40);
        assertTrue(share >= 0.5, "robbed in " + share + " of runs");
    }

    @Test
    void aDefenderWaitingInFrontWatchesTheBallAsHeDrops() {
        double share = robbedShare(15, 0, 40);
        assertTrue(share >= 0.4, "robbed in " + share + " of runs");
    }
}
