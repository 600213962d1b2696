package qsoccer.action;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.match.Player;
import qsoccer.match.TeamSheet;

/** Passers avoid a line that, missed, runs into their own goal. */
class PassSafetyTest {
    private final Match match = new Match(TeamSheet.defaultHome(), TeamSheet.defaultAway(), 10, new SplittableRandom(1));

    @Test
    void aBackPassAtTheGoalMouthIsTowardOwnGoal() {
        Player home = match.player(6); // home attacks +x, so his goal is at x = -55
        home.x = -35;
        home.y = 2;
        assertTrue(ActionContext.towardOwnGoal(home, -45, 1));
        // Square or wide of the posts it is not; nor is any forward ball.
        assertFalse(ActionContext.towardOwnGoal(home, -45, 15));
        assertFalse(ActionContext.towardOwnGoal(home, -25, 1));
        // Far from goal (40 m or more) a miss has time to be collected.
        home.x = 0;
        assertFalse(ActionContext.towardOwnGoal(home, -10, 0));
    }

    @Test
    void theAwaySideIsMirrored() {
        Player away = match.player(17);
        away.x = 35;
        away.y = -2;
        assertTrue(ActionContext.towardOwnGoal(away, 45, -1));
        assertFalse(ActionContext.towardOwnGoal(away, 25, -1));
    }
}
