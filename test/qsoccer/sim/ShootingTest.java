package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.EventType;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.policy.Policy;
import qsoccer.policy.RulePolicy;

/**
 * A striker alone against a set keeper: the keeper is beaten now and then from the edge of
 * the box and more often from the penalty spot, as in real football (expected goals of an
 * unopposed shot about 0.2 from 16 m and 0.4 from 11 m), and hardly ever from 20 m out; from
 * 6 m the ball is in before the keeper's dive has stretched out, so most such shots score.
 */
class ShootingTest {
    private static final int SHOOTER = 9;  // home attacker, shooting at x = +55
    private static final int KEEPER = 11;  // away keeper

    /** Share of goals among n unopposed normal shots from (x, y). */
    private static double goalShare(double x, double y, int n) {
        int goals = 0;
        for (int seed = 1; seed <= n; seed++) {
            Policy[] p = Drills.bystanders();
            p[SHOOTER] = Drills.always(Action.NORMAL_SHOOT);
            p[KEEPER] = new RulePolicy();
            Simulation sim = Drills.drill(p, seed);
            Match m = sim.match();
            Drills.park(m.player(KEEPER), 53.5, 0, Math.PI);
            Player s = m.player(SHOOTER);
            Drills.park(s, x, y, Math.atan2(-y, 55 - x));
            m.giveBall(SHOOTER);
            boolean[] over = new boolean[2];
            m.addListener(e -> {
                if (e.type() == EventType.GOAL) {
                    over[0] = true;
                    over[1] = true;
                } else if (e.type() == EventType.SAVE) {
                    over[0] = true;
                }
            });
            double start = m.time();
            while (!over[0] && m.time() - start < 4) {
                sim.tick();
            }
            goals += over[1] ? 1 : 0;
        }
        return goals / (double) n;
    }

    @Test
    void fromTheEdgeOfTheBoxTheKeeperIsBeatenNowAndThen() {
        double g = goalShare(39, 0, 100);
        assertTrue(g >= 0.1 && g <= 0.4, "goals from 16 m: " + g);
    }

    @Test
    void closerInTheChanceIsBetter() {
        double spot = goalShare(44, 0, 100);
        double edge = goalShare(39, 0, 100);
        double far = goalShare(35, -5, 100);
        assertTrue(spot > edge && edge > far, "11 m " + spot + ", 16 m " + edge + ", 20 m " + far);
        assertTrue(spot >= 0.25 && spot <= 0.6, "goals from 11 m: " + spot);
        assertTrue(far <= 0.2, "goals from 20 m: " + far);
    }

    @Test
    void fromSixMetresTheKeeperHasNoTimeToDive() {
        // Measured when written: 0.80 (200 shots); 0.025 when the full dive was there at once.
        double close = goalShare(49, 0, 100);
        double spot = goalShare(44, 0, 100);
        assertTrue(close >= 0.5 && close > spot, "6 m " + close + ", 11 m " + spot);
    }
}
