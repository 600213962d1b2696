package qsoccer.experiment;

import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

import qsoccer.learn.Variant;

/**
 * The arguments of an experiment: which variants, how many seeds and blocks, how many training
 * matches per block and evaluation matches after each, the match length and the run's seed.
 * Threads are not part of it: results do not depend on them.
 */
public record ExperimentConfig(List<Variant> variants, int seeds, int blocks, int trainPerBlock, int evalMatches,
                               double minutes, long seed) {
    /** The default experiment: about ten minutes on a 2-core machine (see the README). */
    public static ExperimentConfig defaults() {
        return new ExperimentConfig(List.of(Variant.PROPOSED, Variant.DECOMPOSITION, Variant.TRANSFER, Variant.PLAIN),
                4, 7, 10, 30, 10, 1);
    }

    /** The quick experiment: under a minute, for a first look and for tests. */
    public static ExperimentConfig quick() {
        return new ExperimentConfig(List.of(Variant.PROPOSED, Variant.DECOMPOSITION, Variant.TRANSFER, Variant.PLAIN),
                2, 2, 3, 6, 3, 1);
    }

    /** Training matches per variant and seed in all. */
    public int trainingMatches() {
        return blocks * trainPerBlock;
    }

    /** One line per argument, for the output folder's record of what it holds. */
    public String describe() {
        return "variants=" + variants.stream().map(Variant::name).collect(Collectors.joining(",")) + "\n"
                + "seeds=" + seeds + "\n"
                + "blocks=" + blocks + "\n"
                + "train_per_block=" + trainPerBlock + "\n"
                + "eval_matches=" + evalMatches + "\n"
                + "minutes=" + String.format(Locale.ROOT, "%s", minutes) + "\n"
                + "seed=" + seed + "\n";
    }
}
