package qsoccer.view;

import qsoccer.match.Match;
import qsoccer.match.Role;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Decision;
import qsoccer.policy.Policy;
import qsoccer.policy.RulePolicy;
import qsoccer.replay.Recorder;
import qsoccer.replay.Replay;
import qsoccer.sim.Simulation;

/** Short matches for the viewer tests. */
final class Matches {
    private Matches() {}

    /** A simulation of the default sheets; the home outfielders leave scores like a learned policy. */
    static Simulation sim(long seed, double minutes) {
        Policy[] p = new Policy[Match.PLAYERS];
        TeamSheet sheet = TeamSheet.defaultHome();
        for (int i = 0; i < Match.PLAYERS; i++) {
            boolean keeper = sheet.players().get(i % Match.TEAM_SIZE).role() == Role.GK;
            p[i] = !keeper && i < Match.TEAM_SIZE ? new Scored() : new RulePolicy();
        }
        return new Simulation(TeamSheet.defaultHome(), TeamSheet.defaultAway(), minutes, seed, p);
    }

    static Replay recorded(long seed, double minutes) {
        Simulation s = sim(seed, minutes);
        Recorder r = Recorder.attach(s, seed);
        s.run();
        return r.replay();
    }

    /** The rule choice, with made-up scores that rank it first, as a network's outputs would. */
    static final class Scored implements Policy {
        private final RulePolicy rule = new RulePolicy();

        @Override
        public int choose(Decision d) {
            int a = rule.choose(d);
            for (int id = 1; id <= d.scores.length; id++) {
                d.scores[id - 1] = !d.legal(id) ? Double.NaN : id == a ? 0.9 : 0.5 - id / 100.0;
            }
            d.hasScores = true;
            return a;
        }

        @Override
        public String name() {
            return "network";
        }
    }
}
