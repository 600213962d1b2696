package qsoccer.learn;

import qsoccer.match.Role;

/**
 * The goal difference as a reward, for clients of {@code serve} (qsoccer's scheme, not the
 * thesis's): +1 to every tracked player of the side that scores, -1 to those of the side that
 * concedes, nothing else; a match's rewards add up to its goal difference.
 */
public final class GoalRewards implements RewardScheme {
    @Override
    public double reward(Role role, boolean teamHasBall, RewardEvent event) {
        if (role == Role.GK) {
            return Double.NaN;
        }
        return switch (event) {
            case TEAM_SCORED -> 1;
            case TEAM_CONCEDED -> -1;
            default -> Double.NaN;
        };
    }
}
