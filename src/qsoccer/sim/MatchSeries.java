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

    /**
     * Wins, draws, losses, goals and shots, from the home team's side, and the sum over matches
     * of the squared goal difference (for the spread of the goal difference per match).
     */
    public record Result(int wins, int draws, int losses, int goalsFor, int goalsAgainst, int shotsFor,
                         int shotsAgainst, long goalDifferenceSquares) {
        public static final Result NONE = new Result(0, 0, 0, 0, 0, 0, 0, 0);

        public Result plus(Result o) {
            return new Result(wins + o.wins, draws + o.draws, losses + o.losses, goalsFor + o.goalsFor,
                    goalsAgainst + o.goalsAgainst, shotsFor + o.shotsFor, shotsAgainst + o.shotsAgainst,
                    goalDifferenceSquares + o.goalDifferenceSquares);
        }

        public int matches() {
            return wins + draws + losses;
        }

        /** Goals for minus against, per match (NaN with no matches). */
        public double goalDifferencePerMatch() {
            return matches() == 0 ? Double.NaN : (double) (goalsFor - goalsAgainst) / matches();
        }

        /**
         * Half the width of the 95 % interval of the goal difference per match (normal
         * approximation over the matches, which are independent; NaN with fewer than two).
         */
        public double goalDifferenceHalfWidth95() {
            int n = matches();
            if (n < 2) {
                return Double.NaN;
            }
            double mean = goalDifferencePerMatch();
            double variance = Math.max(0, (goalDifferenceSquares - n * mean * mean) / (n - 1));
            return 1.959963984540054 * Math.sqrt(variance / n);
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
        MatchStats stats = new MatchStats();
        sim.addMatchListener(stats);
        sim.run();
        int h = sim.match().goals(Side.HOME);
        int a = sim.match().goals(Side.AWAY);
        return new Result(h > a ? 1 : 0, h == a ? 1 : 0, h < a ? 1 : 0, h, a, stats.shots(Side.HOME),
                stats.shots(Side.AWAY), (long) (h - a) * (h - a));
    }
}
