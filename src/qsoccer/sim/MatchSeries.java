package qsoccer.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.IntFunction;
import java.util.function.IntToLongFunction;

import qsoccer.match.Match;
import qsoccer.match.Side;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Policy;

/**
 * Plays a series of matches of one team (home) against another (away) with no learning, each on
 * its own seed, on one or more threads; the totals do not depend on the number of threads.
 */
public final class MatchSeries {
    private MatchSeries() {}

    /** Wins, draws, losses and goals, from the home team's side. */
    public record Result(int wins, int draws, int losses, int goalsFor, int goalsAgainst) {
        public static final Result NONE = new Result(0, 0, 0, 0, 0);

        public Result plus(Result o) {
            return new Result(wins + o.wins, draws + o.draws, losses + o.losses, goalsFor + o.goalsFor,
                    goalsAgainst + o.goalsAgainst);
        }

        public int matches() {
            return wins + draws + losses;
        }

        /** The spec's last line of {@code evaluate}. */
        public String line() {
            return "wins " + wins + " draws " + draws + " losses " + losses + " goals_for " + goalsFor
                    + " goals_against " + goalsAgainst;
        }
    }

    /** A side's 11 policies for the match with this index; built fresh for each match. */
    @FunctionalInterface
    public interface Lineup extends IntFunction<Policy[]> {
    }

    /**
     * @param seedOf   the seed of match i
     * @param threads  1 to run on the calling thread
     */
    public static Result play(TeamSheet homeSheet, Lineup home, TeamSheet awaySheet, Lineup away, int matches,
                              IntToLongFunction seedOf, double minutes, int threads) {
        if (threads <= 1 || matches <= 1) {
            Result r = Result.NONE;
            for (int i = 0; i < matches; i++) {
                r = r.plus(one(homeSheet, home, awaySheet, away, i, seedOf.applyAsLong(i), minutes));
            }
            return r;
        }
        List<Callable<Result>> tasks = new ArrayList<>();
        for (int i = 0; i < matches; i++) {
            final int idx = i;
            tasks.add(() -> one(homeSheet, home, awaySheet, away, idx, seedOf.applyAsLong(idx), minutes));
        }
        Result r = Result.NONE;
        for (Result x : Parallel.all(threads, tasks)) {
            r = r.plus(x);
        }
        return r;
    }

    /** One match; its result from the home side. */
    public static Result one(TeamSheet homeSheet, Lineup home, TeamSheet awaySheet, Lineup away, int index,
                             long seed, double minutes) {
        Policy[] all = new Policy[Match.PLAYERS];
        System.arraycopy(home.apply(index), 0, all, 0, Match.TEAM_SIZE);
        System.arraycopy(away.apply(index), 0, all, Match.TEAM_SIZE, Match.TEAM_SIZE);
        Simulation sim = new Simulation(homeSheet, awaySheet, minutes, seed, all);
        sim.run();
        int h = sim.match().goals(Side.HOME);
        int a = sim.match().goals(Side.AWAY);
        return new Result(h > a ? 1 : 0, h == a ? 1 : 0, h < a ? 1 : 0, h, a);
    }
}
