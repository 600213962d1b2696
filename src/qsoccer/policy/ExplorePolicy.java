package qsoccer.policy;

/**
 * Epsilon-greedy exploration for training: with probability epsilon a uniformly random legal
 * action, otherwise the wrapped policy's choice.
 */
public final class ExplorePolicy implements Policy {
    private final Policy base;
    private final double epsilon;
    // Built once: a trace and a recorder ask every decision's policy for its name.
    private final String name;

    /** Wraps {@code base} with exploration rate {@code epsilon}, in [0, 1]. */
    public ExplorePolicy(Policy base, double epsilon) {
        this(base, epsilon, "explore-" + base.name());
    }

    /**
     * The same under another name: the rule team at a lower level is this rule on the rules,
     * named by its level ({@code rule:easy}).
     */
    public ExplorePolicy(Policy base, double epsilon, String name) {
        if (!(epsilon >= 0 && epsilon <= 1)) {
            throw new IllegalArgumentException("epsilon must be in [0, 1]: " + epsilon);
        }
        this.base = base;
        this.epsilon = epsilon;
        this.name = name;
    }

    /**
     * The exploration rate after {@code matchesTrained} training matches: all random at first
     * (the thesis's untrained agents "choose every action at random"), halved after 5 matches,
     * and never below 0.1 so that learning goes on finding new states.
     */
    public static double scheduledEpsilon(int matchesTrained) {
        return Math.max(0.1, 1.0 / (1.0 + matchesTrained / 5.0));
    }

    /** The exploration rate. */
    public double epsilon() {
        return epsilon;
    }

    @Override
    public int choose(Decision d) {
        if (d.rng.nextDouble() < epsilon) {
            d.hasScores = false;
            return RandomPolicy.pickUniform(d.legalMask, d.rng.nextInt(Integer.bitCount(d.legalMask)));
        }
        return base.choose(d);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public boolean readsInputs() {
        return base.readsInputs();
    }
}
