package qsoccer.learn;

import qsoccer.match.Role;

/** Turns a reward event of a learner into a reward, or NaN when the scheme gives none for it. */
public interface RewardScheme {
    /**
     * @param role        the learner's role
     * @param teamHasBall whether his team had the ball when it happened
     * @param event       what happened
     * @return the reward (0-100), or NaN for no reward event at all
     */
    double reward(Role role, boolean teamHasBall, RewardEvent event);

    /** The scheme of a variant. */
    static RewardScheme of(Variant v) {
        return v.decompose() ? new DecomposedRewards() : new GlobalRewards();
    }
}
