package qsoccer.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;

import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.policy.Policy;
import qsoccer.replay.Recorder;
import qsoccer.sim.MatchStats;
import qsoccer.sim.Simulation;
import qsoccer.sim.TraceWriter;

/** {@code match}: plays one match and prints its statistics and score. */
final class MatchCommand implements Command {
    static final long DEFAULT_SEED = 1;
    static final double DEFAULT_MINUTES = 10;

    @Override
    public String name() {
        return "match";
    }

    @Override
    public String summary() {
        return "play one match and print its statistics";
    }

    @Override
    public String help() {
        return """
            usage: match [--home P] [--away P] [--home-sheet F.csv] [--away-sheet F.csv]
                         [--seed N] [--minutes M] [--replay F.qsr] [--trace F.csv]

            Plays one match headless and prints one line per statistic,
            "stat <name> <home> <away>", then the score "home <goals> - <goals> away".

              --home P          home policy: rule, rule:LEVEL, random or a model folder
                                (default rule); LEVEL is easy, medium, hard or a share P
                                in [0, 1] of outfield decisions made at random (rule =
                                rule:hard = rule:0, the full rule team)
              --away P          away policy (default rule)
              --home-sheet F    team sheet CSV replacing the default home sheet
              --away-sheet F    team sheet CSV replacing the default away sheet
              --seed N          the match's seed (default 1)
              --minutes M       simulated minutes, two halves (default 10)
              --replay F.qsr    record the match for view, render and export
              --trace F.csv     write one row per decision:
                                time_s,team,number,role,inputs,action,policy
            Keepers always play by the rules (the goalkeeper is not trained).
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args,
                Set.of("home", "away", "home-sheet", "away-sheet", "seed", "minutes", "replay", "trace"),
                Set.of("quiet"));
        o.noPositional();
        long seed = o.integer("seed", DEFAULT_SEED, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = o.minutes(DEFAULT_MINUTES);
        Path trace = o.outputFile("trace");
        Path replay = o.outputFile("replay");
        Options.notSameFile("replay", replay, "the --trace file", trace);
        for (String sheet : new String[] {"home-sheet", "away-sheet"}) {
            Path in = o.has(sheet) && !o.string(sheet, "").isBlank() ? Options.path("--" + sheet, o.string(sheet, "")) : null;
            Options.notSameFile("trace", trace, "the --" + sheet + " file", in);
            Options.notSameFile("replay", replay, "the --" + sheet + " file", in);
        }
        for (String side : new String[] {"home", "away"}) {
            String word = o.string(side, "rule");
            Path model = Lineups.isWord(word) || word.isBlank() ? null : Options.path("--" + side, word);
            Options.notInside("trace", trace, "the --" + side + " model folder", model);
            Options.notInside("replay", replay, "the --" + side + " model folder", model);
        }
        TeamSheet home = Teams.sheet(o, "home-sheet", true);
        TeamSheet away = Teams.sheet(o, "away-sheet", false);
        Policy[] policies = new Policy[Match.PLAYERS];
        Teams.fill(policies, 0, home, "home", o.string("home", "rule"));
        Teams.fill(policies, Match.TEAM_SIZE, away, "away", o.string("away", "rule"));

        Simulation sim = new Simulation(home, away, minutes, seed, policies);
        MatchStats stats = new MatchStats();
        sim.addMatchListener(stats);
        TraceWriter tracer = trace == null ? null : new TraceWriter();
        if (tracer != null) {
            sim.addDecisionListener(tracer);
        }
        // The recorder only reads the match, so recording leaves the result of a seed unchanged.
        Recorder recorder = replay == null ? null : Recorder.attach(sim, seed);
        sim.run();
        if (recorder != null) {
            Options.writing("replay", () -> recorder.write(replay));
        }
        if (tracer != null) {
            Options.writing("trace", () -> tracer.write(trace));
        }
        Match m = sim.match();
        printStats(out, m, stats);
        return 0;
    }

    static void printStats(PrintStream out, Match m, MatchStats s) {
        line(out, "goals", s.goals(Side.HOME), s.goals(Side.AWAY));
        line(out, "shots", s.shots(Side.HOME), s.shots(Side.AWAY));
        line(out, "shots_on_target", s.shotsOnTarget(Side.HOME), s.shotsOnTarget(Side.AWAY));
        line(out, "passes_attempted", s.passesAttempted(Side.HOME), s.passesAttempted(Side.AWAY));
        line(out, "passes_completed", s.passesCompleted(Side.HOME), s.passesCompleted(Side.AWAY));
        out.println(String.format(Locale.ROOT, "stat possession_pct %.1f %.1f",
                MatchStats.possessionPct(m, Side.HOME), MatchStats.possessionPct(m, Side.AWAY)));
        line(out, "tackles", s.tackles(Side.HOME), s.tackles(Side.AWAY));
        line(out, "tackles_won", s.tacklesWon(Side.HOME), s.tacklesWon(Side.AWAY));
        line(out, "keeper_stops", s.keeperStops(Side.HOME), s.keeperStops(Side.AWAY));
        out.println("home " + m.goals(Side.HOME) + " - " + m.goals(Side.AWAY) + " away");
    }

    private static void line(PrintStream out, String name, int home, int away) {
        out.println("stat " + name + " " + home + " " + away);
    }
}
