package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** A touch on the way comes before a goal in the same step: a keeper's hands before the line keep the ball out. */
class GoalLineTouchTest {
    private final Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(5));

    private Player stand(int i, double x, double y) {
        Player p = m.player(i);
        p.x = x;
        p.y = y;
        p.vx = 0;
        p.vy = 0;
        p.runTo(x, y, 0);
        return p;
    }

    @Test
    void aKeeperWhoReachesTheBallBeforeTheLineStopsItInTheStepItWouldCross() {
        // 30 m/s from 1.1 m out: within one 0.05 s step the ball passes his hands and is over.
        int keeper = m.keeper(Side.HOME);
        Player k = stand(keeper, -54.4, 0.9);
        m.placeBall(-53.9, 0, 0.3, -30, 0, 0);
        m.step();
        assertEquals(0, m.goals(Side.AWAY), "his hands came first");
        assertTrue(m.controller() == keeper || m.ball().x > -55,
                "caught, or parried from in front of the line: " + m.ball() + ", keeper at " + k.x);
    }

    @Test
    void aBallOutOfEveryonesReachStillScores() {
        int keeper = m.keeper(Side.HOME);
        stand(keeper, -54.4, 3.3);
        m.placeBall(-53.9, 0, 0.3, -30, 0, 0);
        m.step();
        assertEquals(1, m.goals(Side.AWAY), "nobody near its path: a goal");
    }
}
