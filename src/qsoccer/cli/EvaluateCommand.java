package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;

import qsoccer.io.BadInputException;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.ModelFolder;
import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.sim.MatchSeries;
import qsoccer.sim.Seeds;

/** {@code evaluate}: a model (or a built-in team) plays the rule team or another opponent, with no learning. */
final class EvaluateCommand implements Command {
    @Override
    public String name() {
        return "evaluate";
    }

    @Override
    public String summary() {
        return "play a model or a policy against the rule team (or another opponent) and count the results";
    }

    @Override
    public String help() {
        return """
            usage: evaluate (--model DIR | --policy P) [--opponent P] [--matches N] [--seed N]
                            [--minutes M] [--threads N]

            Plays that team (10 outfielders and a rule keeper, at home) against the
            opponent (the full rule-based team unless --opponent says otherwise), greedy
            and with no learning, on fresh seeds. Prints the shots and goals per match,
            the goal difference per match with its 95 % interval over the matches, and
            as the last line
              wins <W> draws <D> losses <L> goals_for <GF> goals_against <GA>

              --model DIR    a model folder written by train
              --policy P     a built-in team instead of a model: rule, rule:LEVEL or random
              --opponent P   the away team: rule (default, the full rule team), rule:easy,
                             rule:medium, rule:hard (= rule), rule:P with P in [0, 1] (the
                             share of outfield decisions made at random; keepers keep the
                             rules), random, or a model folder
              --matches N    matches (default 50)
              --seed N       seed of the series (default 1)
              --minutes M    simulated minutes per match (default 10)
              --threads N    parallel matches (default: all cores); results do not depend on it
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args, Set.of("model", "policy", "opponent", "matches", "seed", "minutes",
                "threads"), Set.of("quiet"));
        o.noPositional();
        if (o.has("model") == o.has("policy")) {
            throw new BadInputException("give exactly one of --model DIR or --policy P (rule, rule:LEVEL or random)");
        }
        int matches = (int) o.integer("matches", 50, 1, 1_000_000);
        long seed = o.integer("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = o.minutes(10);
        int threads = (int) o.integer("threads", Runtime.getRuntime().availableProcessors(), 1, 1024);
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        // A bad spec is refused before a model is loaded.
        MatchSeries.Lineup opponent = Teams.lineup("opponent", o.string("opponent", "rule"), away);
        MatchSeries.Lineup team;
        if (o.has("model")) {
            LearningTeam t = ModelFolder.load(o.folder("model", ""), home);
            team = i -> t.policies(0, false);
        } else {
            String word = o.string("policy", "");
            if (!Lineups.isWord(word)) {
                throw new BadInputException("--policy: expected " + Lineups.FORMS + ", got \"" + word + "\"");
            }
            String spec = Teams.spec("policy", word);
            team = i -> Lineups.side(spec, home);
        }
        MatchSeries.Result r = MatchSeries.play(home, team, away, opponent, matches,
                i -> Seeds.derive(seed, Seeds.of("evaluate"), i), minutes, threads);
        out.printf(Locale.ROOT, "stat goals_per_match %.3f %.3f%n", (double) r.goalsFor() / matches,
                (double) r.goalsAgainst() / matches);
        out.printf(Locale.ROOT, "stat shots_per_match %.3f %.3f%n", (double) r.shotsFor() / matches,
                (double) r.shotsAgainst() / matches);
        double half = r.goalDifferenceHalfWidth95();
        out.println(matches < 2 ? String.format(Locale.ROOT, "goal_difference_per_match %+.3f (one match: no interval)",
                r.goalDifferencePerMatch())
                : String.format(Locale.ROOT, "goal_difference_per_match %+.3f ci95 %+.3f %+.3f", r.goalDifferencePerMatch(),
                        r.goalDifferencePerMatch() - half, r.goalDifferencePerMatch() + half));
        out.println(r.line());
        return 0;
    }
}
