package qsoccer.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import qsoccer.physics.Pitch;

/** The keeper's reach after a shot, and where he may use his hands. */
class GoalkeepingTest {
    private final Match m = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(1));
    private final Player keeper = m.player(m.keeper(Side.HOME));

    @Test
    void theDiveStretchesFromTheSetReachAtFourMetresPerSecondAfterTheReaction() {
        double react = Goalkeeping.reaction(keeper);
        assertTrue(react >= 0.1 && react <= 0.25, "reaction " + react);
        assertEquals(Goalkeeping.SET_REACH, Goalkeeping.handsReach(keeper, 0.0), 1e-12);
        assertEquals(Goalkeeping.SET_REACH, Goalkeeping.handsReach(keeper, react), 1e-12);
        assertEquals(Goalkeeping.SET_REACH + 0.4, Goalkeeping.handsReach(keeper, react + 0.1), 1e-9);
        double full = Goalkeeping.reach(keeper);
        assertTrue(full >= 1.4 && full <= 2.4, "reach " + full);
        assertEquals(full, Goalkeeping.handsReach(keeper, 5.0), 0.0);
    }

    @Test
    void handsOnlyForAKeeperInHisOwnArea() {
        double ownGoalX = -Side.HOME.attackSign() * Pitch.HALF_LENGTH;
        keeper.x = ownGoalX + Side.HOME.attackSign() * 3.0;
        keeper.y = 0;
        assertTrue(Goalkeeping.inOwnArea(keeper));
        keeper.x = ownGoalX + Side.HOME.attackSign() * (Pitch.PENALTY_DEPTH + 1.0);
        assertFalse(Goalkeeping.inOwnArea(keeper));
        keeper.x = -ownGoalX - Side.HOME.attackSign() * 3.0;
        assertFalse(Goalkeeping.inOwnArea(keeper), "the opponents' area is not his");
        Player outfielder = m.player(m.keeper(Side.HOME) == 0 ? 1 : 0);
        outfielder.x = ownGoalX + Side.HOME.attackSign() * 3.0;
        outfielder.y = 0;
        assertFalse(Goalkeeping.inOwnArea(outfielder));
    }

    @Test
    void fullReachExceptAgainstAnOpponentsShot() {
        double full = Goalkeeping.reach(keeper);
        assertEquals(full, m.keeperHandsReach(keeper, m.time()), 0.0, "a loose ball: his whole dive");
        // An opponent shoots: at the moment of the shot only the set reach, stretching after it.
        int away = Match.first(Side.AWAY) + 9;
        m.player(away).x = -40;
        m.player(away).y = 0;
        m.giveBall(away);
        assertTrue(m.kick(away, -20, 0, 0, 0, 20, EventType.SHOT));
        assertEquals(Goalkeeping.SET_REACH, m.keeperHandsReach(keeper, m.time()), 1e-12);
        assertEquals(Goalkeeping.handsReach(keeper, 0.3), m.keeperHandsReach(keeper, m.time() + 0.3), 1e-12);
        // His own side's shot (from the far end) leaves his reach whole.
        int home = Match.first(Side.HOME) + 9;
        m.player(home).x = 30;
        m.player(home).y = 0;
        m.giveBall(home);
        assertTrue(m.kick(home, 20, 0, 0, 0, 20, EventType.SHOT));
        assertEquals(full, m.keeperHandsReach(keeper, m.time()), 0.0);
    }
}
