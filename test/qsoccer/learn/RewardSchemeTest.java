package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import qsoccer.match.Role;

/** Every branch of thesis Figure 5-1 (role x possession x event -> reward), and the global scheme. */
class RewardSchemeTest {
    private final RewardScheme decomposed = new DecomposedRewards();
    private final RewardScheme global = new GlobalRewards();
    private final RewardScheme goal = new GoalRewards();

    @ParameterizedTest(name = "{0} hasBall={1} {2} -> {3}")
    @CsvSource({
        // With the ball (team has ball): the figure's three role blocks.
        "ATT, true, SCORE, 100",
        "ATT, true, BALL_INTO_BOX, 90",
        "ATT, true, PASS_COMPLETED, 80",
        "ATT, true, LOST_BALL, 0",
        "ATT, true, OWN_GOAL, 0",
        "MID, true, SCORE, 100",
        "MID, true, BALL_INTO_BOX, 80",
        "MID, true, PASS_COMPLETED, 90",
        "MID, true, LOST_BALL, 0",
        "MID, true, OWN_GOAL, 0",
        "DEF, true, SCORE, 90",
        "DEF, true, BALL_INTO_BOX, 90",
        "DEF, true, PASS_COMPLETED, 90",
        "DEF, true, LOST_BALL, 0",
        "DEF, true, OWN_GOAL, 0",
        // Without the ball.
        "ATT, false, WON_BALL, 100",
        "ATT, false, RIGHT_ZONE, 90",
        "MID, false, WON_BALL, 100",
        "MID, false, RIGHT_ZONE, 90",
        "DEF, false, WON_BALL, 100",
        "DEF, false, RIGHT_ZONE, 90",
        // Events of the other possession state earn nothing.
        "ATT, false, PASS_COMPLETED, NaN",
        "MID, true, WON_BALL, NaN",
        "DEF, true, RIGHT_ZONE, NaN",
        // The team's win, to all; the team's goals as such are not decomposed rewards.
        "ATT, true, TEAM_WIN, 100",
        "DEF, false, TEAM_WIN, 100",
        "MID, true, TEAM_SCORED, NaN",
        "MID, false, TEAM_CONCEDED, NaN",
    })
    void decomposedFollowsFigure51(Role role, boolean hasBall, RewardEvent e, double expected) {
        assertSame(expected, decomposed.reward(role, hasBall, e));
    }

    @ParameterizedTest(name = "{0} {1} -> {2}")
    @CsvSource({
        "ATT, TEAM_SCORED, 100",
        "DEF, TEAM_SCORED, 100",
        "MID, TEAM_CONCEDED, 0",
        "ATT, TEAM_WIN, 100",
        "ATT, SCORE, NaN",
        "MID, PASS_COMPLETED, NaN",
        "DEF, WON_BALL, NaN",
        "ATT, RIGHT_ZONE, NaN",
        "MID, BALL_INTO_BOX, NaN",
        "DEF, LOST_BALL, NaN",
    })
    void globalOnlyRewardsTheTeamGoal(Role role, RewardEvent e, double expected) {
        assertSame(expected, global.reward(role, true, e));
        assertSame(expected, global.reward(role, false, e));
    }

    @ParameterizedTest(name = "{0} {1} -> {2}")
    @CsvSource({
        "ATT, TEAM_SCORED, 1",
        "DEF, TEAM_SCORED, 1",
        "MID, TEAM_CONCEDED, -1",
        "ATT, TEAM_WIN, NaN",
        "ATT, SCORE, NaN",
        "MID, PASS_COMPLETED, NaN",
        "DEF, WON_BALL, NaN",
        "ATT, OWN_GOAL, NaN",
    })
    void goalSchemeIsTheGoalDifference(Role role, RewardEvent e, double expected) {
        assertSame(expected, goal.reward(role, true, e));
        assertSame(expected, goal.reward(role, false, e));
    }

    @ParameterizedTest
    @CsvSource({"SCORE", "WON_BALL", "TEAM_SCORED"})
    void keepersAreNeverTrained(RewardEvent e) {
        assertTrue(Double.isNaN(decomposed.reward(Role.GK, true, e)));
        assertTrue(Double.isNaN(global.reward(Role.GK, true, e)));
        assertTrue(Double.isNaN(goal.reward(Role.GK, true, e)));
    }

    private static void assertSame(double expected, double actual) {
        if (Double.isNaN(expected)) {
            assertTrue(Double.isNaN(actual), "expected no reward, got " + actual);
        } else {
            assertEquals(expected, actual, 0.0);
        }
    }
}
