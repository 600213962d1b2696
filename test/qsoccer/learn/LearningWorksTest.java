package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.stream.LongStream;

import org.junit.jupiter.api.Test;

import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Seeds;

/**
 * The learning as a whole, in small: a `proposed` team trained for 20 five-minute matches plays
 * the rule team better than the untrained (random) team does. Six training seeds, each evaluated
 * over the same 40 matches as the random team, so that no lucky or unlucky seed decides.
 * Measured: goal difference -1.23 per match for the trained teams, -1.50 for the random team,
 * just over the margin (-1.25 with the swept body contact alone, exactly the margin; -1.16 before
 * it, seeds ranging widely, -0.75 to -1.60;
 * -1.10 before defenders got the reward for the ball into
 * the box; -1.30 against -1.58 before the first-time
 * actions held the line while an opponent has the ball, -0.68 against -0.90 before the keeper's
 * reaction-limited dive.) The
 * check used three seeds before: on the earlier engine seeds 1-3 gave a margin of 0.52 but
 * seeds 1-6 only 0.22, which this check would have failed, so three seeds said more about those
 * seeds than about learning. It guards these six seeds' outcome against a change that breaks
 * learning; it does not prove that learning wins in general (see the README's thesis section).
 */
class LearningWorksTest {
    private static final int TRAINING_MATCHES = 20;
    private static final int EVALUATION_MATCHES = 40;
    private static final double MINUTES = 5;

    @Test
    void aTrainedProposedTeamBeatsTheRandomTeamsGoalDifference() throws Exception {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        MatchSeries.Lineup rule = i -> Lineups.side("rule", away);
        int seeds = 6;
        // The seeds are independent, so two train at once (one per core); each is deterministic.
        List<Long> seedList = LongStream.rangeClosed(1, seeds).boxed().toList();
        int trainedDiff;
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            List<Future<Integer>> diffs = new ArrayList<>();
            for (long seed : seedList) {
                diffs.add(pool.submit(() -> trainedGoalDifference(home, away, rule, seed)));
            }
            trainedDiff = 0;
            for (Future<Integer> d : diffs) {
                trainedDiff += d.get();
            }
        } finally {
            pool.shutdownNow();
        }
        MatchSeries.Result random = MatchSeries.play(home, i -> Lineups.side("random", home), away, rule,
                EVALUATION_MATCHES, LearningWorksTest::evaluationSeed, MINUTES, 2);
        double trained = trainedDiff / (double) (seeds * EVALUATION_MATCHES);
        double untrained = (random.goalsFor() - random.goalsAgainst()) / (double) EVALUATION_MATCHES;
        assertTrue(trained >= untrained + 0.25,
                "goal difference per match: trained " + trained + ", random " + untrained);
    }

    private static int trainedGoalDifference(TeamSheet home, TeamSheet away, MatchSeries.Lineup rule, long seed) {
        LearningTeam team = new LearningTeam(Variant.PROPOSED, home, seed);
        for (int m = 0; m < TRAINING_MATCHES; m++) {
            TrainingRun.trainOne(team, away, Seeds.derive(seed, Seeds.of("train"), m), MINUTES);
        }
        MatchSeries.Result r = MatchSeries.play(home, i -> team.policies(0, false), away, rule,
                EVALUATION_MATCHES, LearningWorksTest::evaluationSeed, MINUTES, 1);
        return r.goalsFor() - r.goalsAgainst();
    }

    private static long evaluationSeed(int i) {
        return Seeds.derive(7, Seeds.of("evaluate"), i);
    }
}
