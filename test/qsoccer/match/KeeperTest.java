package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The keeper's reflex: once he has reacted to a shot he moves across toward where it will pass. */
class KeeperTest {
    @Test
    void keeperStepsTowardTheShotsLine() {
        Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(1));
        Player keeper = m.player(m.keeper(Side.HOME));
        keeper.x = -53;
        keeper.y = 0;
        keeper.targetX = keeper.x;
        keeper.targetY = keeper.y;
        keeper.targetSpeed = 0;
        // An away forward 20 m out shoots at the far corner (y = -3.2 at the line).
        int shooter = Match.first(Side.AWAY) + 9;
        Player s = m.player(shooter);
        s.x = -35;
        s.y = 4;
        s.heading = Math.PI;
        for (int i = 0; i < Match.PLAYERS; i++) {
            if (i != shooter && i != keeper.index) {
                m.player(i).x = 40;
                m.player(i).targetX = 40;
            }
        }
        m.giveBall(shooter);
        double dx = -55 - m.ball().x;
        double dy = -3.2 - m.ball().y;
        double d = Math.hypot(dx, dy);
        assertTrue(m.kick(shooter, dx / d * 22, dy / d * 22, 1.5, 0, 20, EventType.SHOT));
        double y0 = keeper.y;
        for (int t = 0; t < 12; t++) {
            m.step();
        }
        assertTrue(keeper.y < y0 - 0.5, "keeper moved toward the shot's side: y " + keeper.y);
    }
}
