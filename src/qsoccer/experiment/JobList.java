package qsoccer.experiment;

import java.io.PrintStream;
import java.util.List;
import java.util.Locale;

import qsoccer.io.Messages;
import qsoccer.learn.LearningTeam;
import qsoccer.learn.TrainingRun;
import qsoccer.learn.Variant;
import qsoccer.match.TeamSheet;
import qsoccer.policy.Lineups;
import qsoccer.sim.MatchSeries;

/**
 * The dry run of a sweep ({@code experiment ... --list-jobs N}): every job with the shard it
 * falls in, the matches of each shard, and what the sweep will cost, from this machine's speed
 * measured on a few matches of the experiment's own length.
 */
public final class JobList {
    private JobList() {}

    /** Seconds of one core per training match and per evaluation match, measured here. */
    record Speed(double training, double evaluation) {
    }

    /** Prints the jobs of {@code c} split into {@code shards} shards, and the estimate. */
    public static void print(ExperimentConfig c, int shards, PrintStream out) {
        List<Shard.Job> jobs = Shard.jobs(c, shards);
        int opponents = c.evaluationOpponents().size();
        long trainPerJob = c.trainingMatches();
        long evalLearning = (long) c.blocks() * c.evalMatches() * opponents;
        long evalReference = (long) c.evalMatches() * opponents;
        out.printf(Locale.ROOT, "%-5s %-28s %5s %6s %9s %11s%n", "job", "team", "seed", "shard", "training",
                "evaluation");
        int n = 0;
        for (Shard.Job j : jobs) {
            out.printf(Locale.ROOT, "%-5d %-28s %5d %6d %9d %11d%n", ++n, j.team(), j.seed() + 1, j.shard(),
                    j.learns() ? trainPerJob : 0, j.learns() ? evalLearning : evalReference);
        }
        Speed speed = measure(c);
        double longest = 0;
        double total = 0;
        for (int k = 1; k <= shards; k++) {
            final int shard = k;
            List<Shard.Job> mine = jobs.stream().filter(j -> j.shard() == shard).toList();
            long training = mine.stream().filter(Shard.Job::learns).count() * trainPerJob;
            long evaluation = mine.stream().mapToLong(j -> j.learns() ? evalLearning : evalReference).sum();
            double seconds = training * speed.training() + evaluation * speed.evaluation();
            longest = Math.max(longest, seconds);
            total += seconds;
            out.printf(Locale.ROOT, "shard %d/%d: %d %s, %,d training and %,d evaluation matches, about %s on one core%n",
                    k, shards, mine.size(), mine.size() == 1 ? "job" : "jobs", training, evaluation, Messages.duration(seconds));
        }
        long training = jobs.stream().filter(Shard.Job::learns).count() * trainPerJob;
        long evaluation = jobs.stream().mapToLong(j -> j.learns() ? evalLearning : evalReference).sum();
        out.printf(Locale.ROOT, "all: %d jobs, %,d training and %,d evaluation matches of %s minutes%n", jobs.size(),
                training, evaluation, c.minutes() == Math.rint(c.minutes()) ? Long.toString((long) c.minutes())
                        : Double.toString(c.minutes()));
        out.printf(Locale.ROOT, "estimate: %.2f core-hours in all, the longest shard about %s on one core (measured here:"
                + " %.2f s a training match, %.2f s an evaluation match; later training matches, with more experience"
                + " to filter and learn, cost more than these first ones)%n", total / 3600, Messages.duration(longest),
                speed.training(), speed.evaluation());
    }

    /**
     * Times a few matches of the experiment's length on the calling thread after one to warm up:
     * evaluation matches of the full rule team, and the first training matches of the
     * experiment's first variant.
     */
    static Speed measure(ExperimentConfig c) {
        TeamSheet home = TeamSheet.defaultHome();
        TeamSheet away = TeamSheet.defaultAway();
        MatchSeries.Lineup rule = i -> Lineups.side("rule", home);
        MatchSeries.Lineup opponent = i -> Lineups.side(c.opponent(), away);
        // Warm the compiler up on short matches first: a cold one is several times slower.
        MatchSeries.play(home, rule, away, opponent, 3, i -> 1 + i, Math.min(1, c.minutes()), 1);
        long t0 = System.nanoTime();
        MatchSeries.play(home, rule, away, opponent, 2, i -> 2 + i, c.minutes(), 1);
        double evaluation = (System.nanoTime() - t0) / 2e9;
        Variant v = c.variants().get(0);
        LearningTeam team = new LearningTeam(v, home, 1);
        team.retrainThreads(1);
        TrainingRun.trainOne(team, away, Lineups.side(c.opponent(), away), 1, c.minutes());
        long t1 = System.nanoTime();
        for (int m = 0; m < 2; m++) {
            TrainingRun.trainOne(team, away, Lineups.side(c.opponent(), away), 2 + m, c.minutes());
        }
        team.finishRetraining();
        double training = (System.nanoTime() - t1) / 2e9;
        return new Speed(training, evaluation);
    }

}
