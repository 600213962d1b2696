package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.policy.Policy;
import qsoccer.policy.RulePolicy;

/**
 * A ball that is no shot but rolls into the goal (here a cross from midfield with nobody in the
 * box) brings the keeper to it. Before the keeper's loose-ball reflex, 25 of 200 such crosses
 * from 30 m out rolled past a keeper standing on the line to the goal centre into the net.
 */
class KeeperCoversTest {
    private static final int CROSSER = 9;  // home attacker, crossing toward x = +55
    private static final int KEEPER = 11;  // away keeper

    @Test
    void aCrossIntoAnEmptyBoxDoesNotRollPastTheKeeperIntoTheGoal() {
        int goals = 0;
        int keeperHasIt = 0;
        int n = 60;
        for (int seed = 1; seed <= n; seed++) {
            Policy[] p = Drills.bystanders();
            p[CROSSER] = Drills.always(Action.CENTERING);
            p[KEEPER] = new RulePolicy();
            Simulation sim = Drills.drill(p, seed);
            Match m = sim.match();
            Drills.park(m.player(KEEPER), 53.5, 0, Math.PI);
            Drills.park(m.player(CROSSER), 25, 0, 0);
            m.giveBall(CROSSER);
            boolean[] goal = new boolean[1];
            m.addListener(e -> {
                if (e.type() == EventType.GOAL) {
                    goal[0] = true;
                }
            });
            double start = m.time();
            while (!goal[0] && m.controller() != KEEPER && m.time() - start < 8) {
                sim.tick();
            }
            goals += goal[0] ? 1 : 0;
            keeperHasIt += m.controller() == KEEPER ? 1 : 0;
        }
        assertEquals(0, goals, "crosses that rolled into the goal");
        assertTrue(keeperHasIt >= n / 2, "the keeper took " + keeperHasIt + " of " + n);
    }

    @Test
    void theKeeperStaysInHisAreaWhileHeComes() {
        Policy[] p = Drills.bystanders();
        p[CROSSER] = Drills.always(Action.CENTERING);
        p[KEEPER] = new RulePolicy();
        Simulation sim = Drills.drill(p, 3);
        Match m = sim.match();
        Drills.park(m.player(KEEPER), 53.5, 0, Math.PI);
        Drills.park(m.player(CROSSER), 0, 0, 0);
        m.giveBall(CROSSER);
        double start = m.time();
        while (m.controller() != KEEPER && m.time() - start < 8) {
            sim.tick();
            assertTrue(m.isKeeperInOwnArea(m.player(KEEPER)), "keeper left his area at t=" + (m.time() - start));
        }
        assertEquals(Side.AWAY, m.player(KEEPER).side);
    }
}
