package qsoccer.experiment;

import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

import qsoccer.learn.Variant;

/**
 * The arguments of an experiment: which variants, how many seeds and blocks, how many training
 * matches per block and evaluation matches after each, the match length, the run's seed, the
 * opponent the learners train against and are evaluated against (a canonical built-in team spec
 * such as {@code rule} or {@code rule:easy}), and whether each evaluation also climbs the
 * ladder of the rule team's levels. Threads are not part of it: results do not depend on them.
 */
public record ExperimentConfig(List<Variant> variants, int seeds, int blocks, int trainPerBlock, int evalMatches,
                               double minutes, long seed, String opponent, boolean ladder) {
    /** The default opponent: the full rule team. */
    public static final String DEFAULT_OPPONENT = "rule";
    /** The ladder's rungs, weakest first: the rule team's named levels. */
    public static final List<String> LADDER = List.of("rule:easy", "rule:medium", "rule");

    /** An experiment against the full rule team, without the ladder. */
    public ExperimentConfig(List<Variant> variants, int seeds, int blocks, int trainPerBlock, int evalMatches,
                            double minutes, long seed) {
        this(variants, seeds, blocks, trainPerBlock, evalMatches, minutes, seed, DEFAULT_OPPONENT, false);
    }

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

    /** This experiment against another opponent and with or without the ladder. */
    public ExperimentConfig with(String opponent, boolean ladder) {
        return new ExperimentConfig(variants, seeds, blocks, trainPerBlock, evalMatches, minutes, seed, opponent,
                ladder);
    }

    /**
     * The experiment an output folder's record describes ({@link #describe}'s keys; a record of
     * an older version without opponent or ladder ran with their defaults).
     *
     * @throws IllegalArgumentException naming the first key that is missing or not valid
     */
    public static ExperimentConfig fromRecord(java.util.Map<String, String> kv) {
        String key = "variants";
        try {
            List<Variant> vs = new java.util.ArrayList<>();
            for (String w : kv.get(key).split(",", -1)) {
                vs.add(Variant.parse(w.strip()));
            }
            key = "seeds";
            int seeds = Integer.parseInt(kv.get(key).strip());
            key = "blocks";
            int blocks = Integer.parseInt(kv.get(key).strip());
            key = "train_per_block";
            int train = Integer.parseInt(kv.get(key).strip());
            key = "eval_matches";
            int eval = Integer.parseInt(kv.get(key).strip());
            key = "minutes";
            double minutes = qsoccer.io.Numbers.decimal(kv.get(key).strip()) + 0.0;
            key = "seed";
            long seed = Long.parseLong(kv.get(key).strip());
            key = "opponent";
            String opponent = qsoccer.policy.Lineups.canonical(kv.getOrDefault(key, DEFAULT_OPPONENT).strip());
            key = "ladder";
            String ladder = kv.getOrDefault(key, "false").strip();
            if (!ladder.equals("true") && !ladder.equals("false")) {
                throw new IllegalArgumentException(key);
            }
            return new ExperimentConfig(List.copyOf(vs), seeds, blocks, train, eval, minutes, seed, opponent,
                    ladder.equals("true"));
        } catch (RuntimeException e) {
            throw new IllegalArgumentException(key, e);
        }
    }

    /** Training matches per variant and seed in all. */
    public int trainingMatches() {
        return blocks * trainPerBlock;
    }

    /**
     * The opponents each evaluation plays, the experiment's own first, then the ladder's other
     * rungs (each once: a ladder rung that is the experiment's opponent is its own evaluation).
     */
    public List<String> evaluationOpponents() {
        List<String> all = new java.util.ArrayList<>(List.of(opponent));
        if (ladder) {
            for (String rung : LADDER) {
                if (!all.contains(rung)) {
                    all.add(rung);
                }
            }
        }
        return all;
    }

    /** One line per argument, for the output folder's record of what it holds. */
    public String describe() {
        return "variants=" + variants.stream().map(Variant::name).collect(Collectors.joining(",")) + "\n"
                + "seeds=" + seeds + "\n"
                + "blocks=" + blocks + "\n"
                + "train_per_block=" + trainPerBlock + "\n"
                + "eval_matches=" + evalMatches + "\n"
                + "minutes=" + String.format(Locale.ROOT, "%s", minutes) + "\n"
                + "seed=" + seed + "\n"
                + "opponent=" + opponent + "\n"
                + "ladder=" + ladder + "\n";
    }
}
