package qsoccer.learn;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import qsoccer.action.Action;
import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.nn.Network;
import qsoccer.nn.Trainer;
import qsoccer.perception.Inputs;
import qsoccer.policy.Decision;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.policy.RulePolicy;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Seeds;
import qsoccer.sim.Simulation;

/**
 * What a learner's brain can hold: a 35-35-28 network per role, trained the way the training loop
 * trains (sampled by visits, legal outputs only, as many steps as 30 training matches give it) but
 * on the rule team's own decisions instead of the Q-learning filter's targets, plays the rule team
 * about level. So the 35 inputs carry what the rule team decides on and the network can learn it;
 * where learned teams fall short (README, thesis section) the targets are to blame, not the
 * encoder or the network. Measured when written, over these 40 ten-minute matches: 2-7 (the
 * rule team itself on the same seeds 9-6, the random team 4-146, a 30-match {@code proposed}
 * team about -1.9 per match); with other collection seeds 3-9, 10-13 and 7-8. The networks play
 * the rule team's most frequent action in 91 % (midfielders, whose rules are the most random) to
 * 99.8 % (defenders) of its decisions.
 */
class ImitationTest {
    private static final int COLLECT_MATCHES = 20;
    private static final int EVALUATION_MATCHES = 40;
    private static final double MINUTES = 10;
    private static final long STEPS = 30 * LearningTeam.RETRAIN_STEPS;

    @Test
    void aNetworkTrainedOnTheRuleTeamsDecisionsPlaysItLevel() {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        @SuppressWarnings("unchecked")
        Map<Long, int[]>[] seen = new Map[Role.values().length];
        for (int r = 0; r < seen.length; r++) {
            seen[r] = new HashMap<>();
        }
        for (int m = 0; m < COLLECT_MATCHES; m++) {
            Policy[] all = new Policy[Match.PLAYERS];
            System.arraycopy(Lineups.side("rule", home), 0, all, 0, Match.TEAM_SIZE);
            System.arraycopy(Lineups.side("rule", away), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
            Simulation sim = new Simulation(home, away, MINUTES, Seeds.derive(1, Seeds.of("imitate"), m), all);
            sim.addDecisionListener((p, d, action, policy) -> {
                if (d.player < Match.TEAM_SIZE && d.role != Role.GK) {
                    seen[d.role.ordinal()].computeIfAbsent(d.inputs, k -> new int[Action.COUNT + 1])[action]++;
                }
            });
            sim.run();
        }
        Network[] nets = new Network[Role.values().length];
        for (Role role : new Role[] {Role.DEF, Role.MID, Role.ATT}) {
            nets[role.ordinal()] = imitate(role, seen[role.ordinal()]);
        }
        MatchSeries.Result r = MatchSeries.play(home, i -> {
            Policy[] side = new Policy[Match.TEAM_SIZE];
            Arrays.fill(side, new ByRole(nets));
            return side;
        }, away, i -> Lineups.side("rule", away), EVALUATION_MATCHES,
                i -> Seeds.derive(7, Seeds.of("evaluate"), i), MINUTES, 2);
        double perMatch = (r.goalsFor() - r.goalsAgainst()) / (double) EVALUATION_MATCHES;
        assertTrue(perMatch > -0.5, "imitation against the rule team: " + r.line());
    }

    /** Trains a network on the rule team's most frequent action per input vector; checks it holds them. */
    private static Network imitate(Role role, Map<Long, int[]> counts) {
        int n = counts.size();
        long[] inputs = new long[n];
        int[] targets = new int[n];
        int[] masks = new int[n];
        int[] visits = new int[n];
        int e = 0;
        for (Map.Entry<Long, int[]> entry : counts.entrySet()) {
            int[] c = entry.getValue();
            int best = 1;
            for (int a = 1; a <= Action.COUNT; a++) {
                visits[e] += c[a];
                if (c[a] > c[best]) {
                    best = a;
                }
            }
            inputs[e] = entry.getKey();
            targets[e] = best - 1;
            masks[e] = Action.legalMask(Inputs.get(inputs[e], Inputs.I_HAVE_BALL));
            e++;
        }
        Network net = new Network(Inputs.COUNT, LearningTeam.HIDDEN, Action.COUNT,
                new SplittableRandom(Seeds.derive(1, Seeds.of("imitate-init"), role.ordinal())));
        Trainer.defaults().trainSampled(net, inputs, targets, masks, visits, STEPS, new SplittableRandom(9));
        long held = 0;
        long all = 0;
        for (int i = 0; i < n; i++) {
            all += visits[i];
            if (net.bestAction(inputs[i], masks[i]) == targets[i]) {
                held += visits[i];
            }
        }
        assertTrue(held >= 0.85 * all, role + ": the network plays the rule team's choice in " + held + " of "
                + all + " decisions");
        return net;
    }

    /** Each player's decision by his role's network; the keeper by the rule policy. */
    private static final class ByRole implements Policy {
        private final Network[] nets;
        private final RulePolicy keeper = new RulePolicy();

        ByRole(Network[] shared) {
            nets = new Network[shared.length];
            for (int r = 0; r < shared.length; r++) {
                nets[r] = shared[r] == null ? null : shared[r].copy();
            }
        }

        @Override
        public int choose(Decision d) {
            if (d.role == Role.GK) {
                return keeper.choose(d);
            }
            d.hasScores = false;
            return nets[d.role.ordinal()].bestAction(d.inputs, d.legalMask) + 1;
        }

        @Override
        public String name() {
            return "imitation";
        }
    }
}
