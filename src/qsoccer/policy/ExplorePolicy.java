package qsoccer.policy;

import qsoccer.perception.Inputs;

/**
 * Epsilon-greedy exploration for training: with probability epsilon a uniformly random legal
 * action, otherwise the wrapped policy's choice. The rate may differ with the ball and without.
 */
public final class ExplorePolicy implements Policy {
    /** qsoccer's rates where decisions matter (switch {@code explore}): with the ball ... */
    public static final double WITH_BALL = 0.2;
    /** ... and without it, where a random action mostly costs a player his place in the shape. */
    public static final double WITHOUT_BALL = 0.02;

    private final Policy base;
    private final double epsilon;
    private final double epsilonWithoutBall;
    // Built once: a trace and a recorder ask every decision's policy for its name.
    private final String name;

    /** Wraps {@code base} with exploration rate {@code epsilon}, in [0, 1]. */
    public ExplorePolicy(Policy base, double epsilon) {
        this(base, epsilon, epsilon);
    }

    /** Wraps {@code base} with rate {@code withBall} when the player has the ball and {@code withoutBall} otherwise. */
    public ExplorePolicy(Policy base, double withBall, double withoutBall) {
        this(base, withBall, withoutBall, "explore-" + base.name());
    }

    /**
     * The same under another name: the rule team at a lower level is this rule on the rules,
     * named by its level ({@code rule:easy}).
     */
    public ExplorePolicy(Policy base, double withBall, double withoutBall, String name) {
        if (!(withBall >= 0 && withBall <= 1)) {
            throw new IllegalArgumentException("epsilon must be in [0, 1]: " + withBall);
        }
        if (!(withoutBall >= 0 && withoutBall <= 1)) {
            throw new IllegalArgumentException("epsilon must be in [0, 1]: " + withoutBall);
        }
        this.base = base;
        this.epsilon = withBall;
        this.epsilonWithoutBall = withoutBall;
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

    /** The exploration rate (with the ball, when the two differ). */
    public double epsilon() {
        return epsilon;
    }

    /** The exploration rate without the ball. */
    public double epsilonWithoutBall() {
        return epsilonWithoutBall;
    }

    @Override
    public int choose(Decision d) {
        double e = epsilon == epsilonWithoutBall || Inputs.get(d.inputs, Inputs.I_HAVE_BALL) ? epsilon
                : epsilonWithoutBall;
        if (d.rng.nextDouble() < e) {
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
