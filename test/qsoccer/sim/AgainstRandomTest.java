package qsoccer.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;

/**
 * The rule team against the random team (issue "rule team"): over a fixed set of 10-minute
 * matches it wins at least 90 % at home and away, and never loses more than it wins. Measured
 * when written on these 25 seeds per side: 25 wins at home (99-2) and 25 away (100-1); over 50
 * seeds per side (`match` seeds 1-50) 49 wins and a draw at home (184-6), 49 wins and a loss
 * away (192-8).
 */
class AgainstRandomTest {
    private static final int MATCHES = 25;
    private static final double MINUTES = 10;

    private static long seed(int i) {
        return Seeds.derive(11, Seeds.of("against-random"), i);
    }

    @Test
    void theRuleTeamWinsAtHome() {
        check(true);
    }

    @Test
    void theRuleTeamWinsAway() {
        check(false);
    }

    /** Plays the series with the rule team at home or away and checks it from the rule team's side. */
    private static void check(boolean ruleAtHome) {
        TeamSheet h = TeamSheet.defaultHome();
        TeamSheet a = TeamSheet.defaultAway();
        String home = ruleAtHome ? "rule" : "random";
        String away = ruleAtHome ? "random" : "rule";
        MatchSeries.Result r = MatchSeries.play(h, i -> Lineups.side(home, h), a, i -> Lineups.side(away, a),
                MATCHES, AgainstRandomTest::seed, MINUTES, 2);
        // The result is the home side's: away, the rule team's wins are its losses.
        check(ruleAtHome ? r.wins() : r.losses(), ruleAtHome ? r.losses() : r.wins(), r.matches(), r.line());
    }

    private static void check(int wins, int losses, int matches, String homeLine) {
        assertTrue(wins >= 0.9 * matches && losses <= wins, "rule team " + wins + " wins, " + losses
                + " losses of " + matches + " (home side: " + homeLine + ")");
    }
}
