package qsoccer.experiment;

import java.util.ArrayList;
import java.util.List;

import qsoccer.io.BadInputException;

/**
 * One of N deterministic shares of an experiment's jobs, for a batch scheduler (a Slurm job
 * array, GNU parallel): the learning jobs (one per variant and seed) are dealt round-robin, so
 * that no two shards differ by more than one of them, and the reference teams (cheap: no
 * training) go to the last shard, which has the fewest learning jobs whenever the shares are
 * uneven. Shard 1 of 1 is the whole experiment.
 */
public record Shard(int index, int count) {
    /** The whole experiment. */
    public static final Shard ALL = new Shard(1, 1);

    public Shard {
        if (count < 1 || index < 1 || index > count) {
            throw new IllegalArgumentException("shard " + index + "/" + count);
        }
    }

    /** Parses {@code K/N} with 1 <= K <= N; a user's error is one line naming the form. */
    public static Shard parse(String text) {
        String t = text.strip();
        int slash = t.indexOf('/');
        if (slash > 0 && t.substring(0, slash).matches("\\d{1,6}") && t.substring(slash + 1).matches("\\d{1,6}")) {
            int k = Integer.parseInt(t.substring(0, slash));
            int n = Integer.parseInt(t.substring(slash + 1));
            if (n >= 1 && k >= 1 && k <= n) {
                return new Shard(k, n);
            }
        }
        throw new BadInputException("expected K/N with 1 <= K <= N (e.g. 2/8), got \"" + text + "\"");
    }

    /** The experiment's jobs in their fixed order, each with the shard it falls in. */
    public static List<Job> jobs(ExperimentConfig c, int shards) {
        List<Job> out = new ArrayList<>();
        int learning = 0;
        for (var v : c.variants()) {
            for (int s = 0; s < c.seeds(); s++) {
                out.add(new Job(v.name(), s, learning++ % shards + 1));
            }
        }
        for (int s = 0; s < c.seeds(); s++) {
            out.add(new Job("rule", s, shards));
            out.add(new Job("random", s, shards));
        }
        return out;
    }

    /** Whether a job falls in this shard. */
    public boolean holds(Job j) {
        return j.shard() == index;
    }

    /** The shard as the user writes it. */
    @Override
    public String toString() {
        return index + "/" + count;
    }

    /** One job: a team (a variant, or the reference team {@code rule} or {@code random}) and a seed (0-based). */
    public record Job(String team, int seed, int shard) {
        /** Whether the job trains (a variant) rather than only being evaluated (a reference team). */
        public boolean learns() {
            return !team.equals("rule") && !team.equals("random");
        }
    }
}
