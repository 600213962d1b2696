package qsoccer.learn;

import qsoccer.match.Role;

/**
 * Only the global goal rewards (no decomposition): 100 to every learner of the team that scores,
 * 0 to those of the team that concedes, and 100 to all when the team wins.
 */
public final class GlobalRewards implements RewardScheme {
    @Override
    public double reward(Role role, boolean teamHasBall, RewardEvent event) {
        if (role == Role.GK) {
            return Double.NaN;
        }
        return switch (event) {
            case TEAM_SCORED, TEAM_WIN -> 100;
            case TEAM_CONCEDED -> 0;
            default -> Double.NaN;
        };
    }
}
