package qsoccer.cli;

import java.io.PrintStream;
import java.util.Set;

import qsoccer.io.BadInputException;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.ModelFolder;
import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Policy;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Seeds;

/** {@code evaluate}: a model (or a reference policy) plays the rule team, with no learning. */
final class EvaluateCommand implements Command {
    @Override
    public String name() {
        return "evaluate";
    }

    @Override
    public String summary() {
        return "play a model or a policy against the rule team and count the results";
    }

    @Override
    public String help() {
        return """
            usage: evaluate (--model DIR | --policy rule|random) [--matches N] [--seed N]
                            [--minutes M] [--threads N]

            Plays that team (10 outfielders and a rule keeper, at home) against the
            rule-based team, greedy and with no learning, on fresh seeds. The last line is
              wins <W> draws <D> losses <L> goals_for <GF> goals_against <GA>

              --model DIR    a model folder written by train
              --policy P     rule or random instead of a model
              --matches N    matches (default 50)
              --seed N       seed of the series (default 1)
              --minutes M    simulated minutes per match (default 10)
              --threads N    parallel matches (default: all cores); results do not depend on it
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of("model", "policy", "matches", "seed", "minutes", "threads"),
                Set.of("quiet"));
        o.noPositional();
        if (o.has("model") == o.has("policy")) {
            throw new BadInputException("give exactly one of --model DIR or --policy rule|random");
        }
        int matches = (int) o.integer("matches", 50, 1, 1_000_000);
        long seed = o.integer("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = o.minutes(10);
        int threads = (int) o.integer("threads", Runtime.getRuntime().availableProcessors(), 1, 1024);
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        MatchSeries.Lineup team;
        if (o.has("model")) {
            LearningTeam t = ModelFolder.load(o.folder("model", ""), home);
            team = i -> t.policies(0, false);
        } else {
            String word = o.string("policy", "");
            if (!word.equals("rule") && !word.equals("random")) {
                throw new BadInputException("--policy: expected rule or random, got \"" + word + "\"");
            }
            team = i -> {
                Policy[] p = new Policy[Match.TEAM_SIZE];
                Teams.fillWord(p, 0, home, word);
                return p;
            };
        }
        MatchSeries.Lineup rule = i -> {
            Policy[] p = new Policy[Match.TEAM_SIZE];
            Teams.fillWord(p, 0, away, "rule");
            return p;
        };
        MatchSeries.Result r = MatchSeries.play(home, team, away, rule, matches,
                i -> Seeds.derive(seed, Seeds.of("evaluate"), i), minutes, threads);
        out.println(r.line());
        return 0;
    }
}
