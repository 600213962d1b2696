package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;

import org.junit.jupiter.api.Test;

import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.Seeds;
import qsoccer.sim.Simulation;

/**
 * What thesis Figure 5-1's rewards (goal decomposition, the averaged Q rule) make of a team's
 * play: a fresh learning team rides along with a team that does not learn, logging its players'
 * decisions and crediting them as the training loop would, and the value per credited decision
 * (visit-weighted mean of the Q table) is compared. It does not rank the rule team's play above
 * random play, though the rule team beats the random team by goals: a learner that maximizes
 * these rewards is not led toward the rule team's football, which is why a learned team does not
 * beat it (README, The thesis's claim). Measured when written, over these 10 ten-minute matches
 * each against the rule team: the rule team's play 28.7 per credited decision (goals 2-1), the
 * random team's 48.0 (2-36); on three other sets of seeds 27.6, 29.0 and 27.8 against 48.7, 48.0
 * and 47.4.
 */
class RewardRankingTest {
    private static final int MATCHES = 10;
    private static final double MINUTES = 10;

    /** The value per credited decision, and the goals, of {@code word}'s play against the rule team. */
    private static double[] ridden(String word) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        LearningTeam rider = new LearningTeam(Variant.DECOMPOSITION, home, 1);
        int goalsFor = 0;
        int goalsAgainst = 0;
        for (int m = 0; m < MATCHES; m++) {
            Policy[] all = new Policy[Match.PLAYERS];
            System.arraycopy(Lineups.side(word, home), 0, all, 0, Match.TEAM_SIZE);
            System.arraycopy(Lineups.side("rule", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
            Simulation sim = new Simulation(home, away, MINUTES, Seeds.derive(3, Seeds.of("ride"), m), all);
            new RewardTracker(rider, Side.HOME, sim);
            rider.tablesChanging();
            sim.run();
            goalsFor += sim.match().goals(Side.HOME);
            goalsAgainst += sim.match().goals(Side.AWAY);
        }
        double[] sum = new double[2];
        for (Learner l : rider.learners()) {
            l.table.forEach((inputs, action, frequency, q) -> {
                sum[0] += frequency * q;
                sum[1] += frequency;
            });
        }
        return new double[] {sum[0] / sum[1], goalsFor, goalsAgainst};
    }

    @Test
    void figureFiveOneDoesNotRankTheRuleTeamsPlayAboveRandomPlay() {
        double[] rule = ridden("rule");
        double[] random = ridden("random");
        String figures = String.format(Locale.ROOT, "rule %.1f per credited decision (%.0f-%.0f), random %.1f (%.0f-%.0f)",
                rule[0], rule[1], rule[2], random[0], random[1], random[2]);
        assertTrue(rule[1] - rule[2] > random[1] - random[2], "the rule team plays better: " + figures);
        assertTrue(random[0] >= rule[0], "the rewards pay random play at least as well: " + figures);
    }
}
