package qsoccer.replay;

import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.policy.RandomPolicy;
import qsoccer.policy.RulePolicy;
import qsoccer.sim.Simulation;

/** Short matches for the replay tests. */
final class TestMatches {
    private TestMatches() {}

    /** A simulation of the default sheets; {@code kind} is rule, random or scored (rule with made-up scores). */
    static Simulation sim(long seed, double minutes, String home, String away) {
        Policy[] p = new Policy[Match.PLAYERS];
        TeamSheet sheet = TeamSheet.defaultHome();
        for (int i = 0; i < Match.PLAYERS; i++) {
            String kind = i < Match.TEAM_SIZE ? home : away;
            boolean keeper = sheet.players().get(i % Match.TEAM_SIZE).role() == Role.GK;
            p[i] = keeper || kind.equals("rule") ? new RulePolicy()
                    : kind.equals("scored") ? new Scored() : new RandomPolicy();
        }
        return new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), minutes, seed, p);
    }

    /** A recorded short match, played to the end. */
    static Replay recorded(long seed, double minutes, String home, String away) {
        Simulation sim = sim(seed, minutes, home, away);
        Recorder r = Recorder.attach(sim, seed);
        sim.run();
        return r.replay();
    }

    /** Plays by the rules but leaves scores behind, as a learned policy does: 10 x id for legal actions, NaN otherwise. */
    static final class Scored implements Policy {
        private final RulePolicy rule = new RulePolicy();

        @Override
        public int choose(Decision d) {
            int a = rule.choose(d);
            for (int id = 1; id <= d.scores.length; id++) {
                d.scores[id - 1] = d.legal(id) ? 10.0 * id + d.time : Double.NaN;
            }
            d.hasScores = true;
            return a;
        }

        @Override
        public String name() {
            return "scored";
        }
    }
}
