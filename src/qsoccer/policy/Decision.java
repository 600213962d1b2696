package qsoccer.policy;

import java.util.SplittableRandom;

import qsoccer.match.Role;

/**
 * What a policy sees when a player decides: the 35 encoded inputs, the legal actions, the
 * player's role and his own random stream. One instance per player is reused for every decision,
 * so deciding allocates nothing. A policy may leave its scores here for the viewer to explain.
 */
public final class Decision {
    /** The 35 inputs, input n at bit n-1. */
    public long inputs;
    /** Legal actions, bit id-1 set for each legal action id. */
    public int legalMask;
    /** The deciding player's role. */
    public Role role;
    /** The deciding player's match index (0-21). */
    public int player;
    /** Match time of the decision, seconds. */
    public double time;
    /** The deciding player's own stream, for exploration and tie-breaks. */
    public final SplittableRandom rng;
    /** Scores behind the choice (network outputs or Q values), index id-1; NaN where none. */
    public final double[] scores = new double[qsoccer.action.Action.COUNT];
    /** Whether {@link #scores} were filled by the last decision. */
    public boolean hasScores;

    public Decision(SplittableRandom rng) {
        this.rng = rng;
    }

    /** Whether input n (1-35) is set. */
    public boolean input(int n) {
        return (inputs >>> (n - 1) & 1L) != 0;
    }

    /** Whether action id (1-28) is legal now. */
    public boolean legal(int id) {
        return (legalMask >>> (id - 1) & 1) != 0;
    }
}
