package qsoccer.cli;

import java.io.PrintStream;
import java.util.Set;

import qsoccer.match.Match;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Policy;
import qsoccer.replay.LiveMatch;
import qsoccer.sim.Simulation;
import qsoccer.view.Viewer;

/** {@code watch}: plays a match live in the viewer. */
final class WatchCommand implements Command {
    @Override
    public String name() {
        return "watch";
    }

    @Override
    public String summary() {
        return "play a match live in the viewer";
    }

    @Override
    public String help() {
        return """
            usage: watch [--home P] [--away P] [--home-sheet F.csv] [--away-sheet F.csv]
                         [--seed N] [--minutes M]

            Plays a match in the viewer as it is simulated, at real time times the
            viewer's speed (1/4x-16x); pausing the viewer pauses the match, and what
            has been played can be stepped back through. The options are match's,
            without --trace and --replay.

              --home P          home policy: rule, rule:LEVEL (easy, medium, hard or a
                                share P in [0, 1]), random or a model folder (default rule)
              --away P          away policy (default rule)
              --home-sheet F    team sheet CSV replacing the default home sheet
              --away-sheet F    team sheet CSV replacing the default away sheet
              --seed N          the match's seed (default 1)
              --minutes M       simulated minutes, two halves (default 10)
            """;
    }

    @Override
    public int run(String[] args, PrintStream out, PrintStream err) {
        Options o = Options.parse(name(), args,
                Set.of("home", "away", "home-sheet", "away-sheet", "seed", "minutes"), Set.of("quiet"));
        o.noPositional();
        long seed = o.integer("seed", MatchCommand.DEFAULT_SEED, Long.MIN_VALUE, Long.MAX_VALUE);
        double minutes = o.minutes(MatchCommand.DEFAULT_MINUTES);
        TeamSheet home = Teams.sheet(o, "home-sheet", true);
        TeamSheet away = Teams.sheet(o, "away-sheet", false);
        Policy[] policies = new Policy[Match.PLAYERS];
        Teams.fill(policies, 0, home, "home", o.string("home", "rule"));
        Teams.fill(policies, Match.TEAM_SIZE, away, "away", o.string("away", "rule"));
        Viewer.requireDisplay();
        Main.oneLineForWindowErrors(name(), err);
        LiveMatch live = new LiveMatch(new Simulation(home, away, minutes, seed, policies), seed).start();
        try {
            Viewer.showAndWait(live, "qsoccer - live, seed " + seed);
        } finally {
            live.close();
        }
        return 0;
    }
}
