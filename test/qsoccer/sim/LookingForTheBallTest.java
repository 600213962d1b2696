package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.geom.Angles;
import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.perception.Memory;
import qsoccer.perception.Sensors;
import qsoccer.policy.Policy;

/**
 * Turn to ball (action 1) with the ball unknown looks around for it instead of facing where a
 * stale memory puts it: a player on his goal line with his back to the play finds a ball 20 m
 * away within a few decisions, and then faces it.
 */
class LookingForTheBallTest {
    private static final int HOLDER = 3;
    private static final int LOOKER = 16;

    @Test
    void aPlayerWhoDoesNotKnowWhereTheBallIsLooksAroundUntilHeSeesIt() {
        for (long seed = 1; seed <= 5; seed++) {
            Policy[] p = Drills.bystanders();
            // The holder shields the ball (chase ball, with it) where he stands: nobody is near.
            p[HOLDER] = Drills.always(Action.CHASE_BALL);
            Simulation sim = Drills.drill(p, seed);
            Match m = sim.match();
            // Facing down the goal line; the ball 20 m away, behind his left shoulder and off to
            // the side of where an empty memory (the centre spot) would send his eyes.
            Drills.park(m.player(LOOKER), 54, 0, Angles.rad(-90));
            Drills.park(m.player(HOLDER), 50, 20, 0);
            m.giveBall(HOLDER);
            Memory mem = sim.memory(LOOKER);
            assertFalse(mem.known(Memory.BALL, m.time()), "he starts without the ball");
            double start = m.time();
            while (!mem.known(Memory.BALL, m.time()) && m.time() - start < 3) {
                sim.tick();
            }
            assertTrue(mem.known(Memory.BALL, m.time()), "seed " + seed + ": still looking after 3 s");
            // Knowing it, he turns to it.
            double t = m.time();
            while (m.time() - t < 1) {
                sim.tick();
            }
            Player me = m.player(LOOKER);
            double bearing = Math.atan2(m.ball().y - me.y, m.ball().x - me.x);
            assertTrue(Math.abs(Angles.diff(bearing, me.heading)) < Sensors.CONE_HALF_ANGLE,
                    "seed " + seed + ": faces the ball once he knows it");
        }
    }
}
