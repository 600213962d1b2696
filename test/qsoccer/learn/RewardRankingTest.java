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
 * What the averaged Q rule makes of a team's play under thesis Figure 5-1's rewards (goal
 * decomposition): a fresh learning team rides along with a team that does not learn, logging its
 * players' decisions and crediting them as the training loop would, and the value per credited
 * decision (the visit-weighted mean of its Q table) is compared. The rewards themselves rank the
 * rule team's play a little above random play (with the discount at 0 each reward stays with the
 * decision that earned it), but the Q values the filter ranks by, with the discount of 0.9 and
 * the maximum over the next state's actions, rank random play far above it: a team that tries
 * many actions in a state (random play, an exploring learner) gets the maximum of many noisy,
 * mostly single-visit averages, a team that plays one action per state gets that one. So a
 * learner that ranks by these values is not led toward the rule team's football, which is why a
 * learned team does not beat it (README, The thesis's claim). Measured when written, over these
 * 10 ten-minute matches each against the rule team (the rule team scores 2-1, the random team
 * 2-36): plain rewards 2.08 (rule) against 1.86 (random) per credited decision, Q values 28.7
 * against 48.0 (random play holds 87,864 distinct data, the rule team's 33,670); on three other
 * sets of seeds 2.05-2.08 against 1.87-1.89 and 27.6-29.0 against 47.4-48.7.
 */
class RewardRankingTest {
    private static final int MATCHES = 10;
    private static final double MINUTES = 10;

    /** The value per credited decision of {@code word}'s play against the rule team, and its goals. */
    private static double[] ridden(String word, double gamma) {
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
            new RewardTracker(rider, Side.HOME, sim, gamma);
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
        return new double[] {sum[0] / sum[1], goalsFor - goalsAgainst};
    }

    @Test
    void theRewardsRankTheRuleTeamsPlayFirstButTheAveragedQValuesRankRandomPlayFirst() {
        double[] ruleRewards = ridden("rule", 0.0);
        double[] randomRewards = ridden("random", 0.0);
        double[] ruleQ = ridden("rule", LearningTeam.GAMMA);
        double[] randomQ = ridden("random", LearningTeam.GAMMA);
        String figures = String.format(Locale.ROOT, "rewards: rule %.2f, random %.2f; Q values: rule %.1f, random %.1f;"
                + " goal difference: rule %+.0f, random %+.0f", ruleRewards[0], randomRewards[0], ruleQ[0], randomQ[0],
                ruleQ[1], randomQ[1]);
        assertTrue(ruleQ[1] > randomQ[1], "the rule team plays better: " + figures);
        assertTrue(ruleRewards[0] > randomRewards[0], "the rewards rank the rule team's play first: " + figures);
        assertTrue(randomQ[0] > ruleQ[0], "the averaged Q values rank random play first: " + figures);
    }
}
