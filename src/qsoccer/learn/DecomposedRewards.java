package qsoccer.learn;

import qsoccer.match.Role;

/**
 * Role-based goal decomposition, thesis Figure 5-1 as the SPEC states it. With the ball: scoring
 * 100 (defender 90), the ball into the opponent penalty area 90 (midfielder 80; the figure gives
 * defenders none, the SPEC names only the midfielder's exception, and the SPEC wins), a
 * successful pass 80 (midfielder 90, defender 90), losing the ball or an own goal 0. Without
 * the ball: winning it 100, reaching the right zone 90. And 100 to all when the team wins.
 * The team's goals and concessions as such earn nothing here: the subtasks stand in for them.
 */
public final class DecomposedRewards implements RewardScheme {
    @Override
    public double reward(Role role, boolean teamHasBall, RewardEvent event) {
        if (event == RewardEvent.TEAM_WIN) {
            return 100;
        }
        if (role == Role.GK) {
            // The keeper is never trained (thesis 1.2).
            return Double.NaN;
        }
        if (teamHasBall) {
            return switch (event) {
                case SCORE -> role == Role.DEF ? 90 : 100;
                case BALL_INTO_BOX -> role == Role.MID ? 80 : 90;
                case PASS_COMPLETED -> role == Role.ATT ? 80 : 90;
                case LOST_BALL, OWN_GOAL -> 0;
                default -> Double.NaN;
            };
        }
        return switch (event) {
            case WON_BALL -> 100;
            case RIGHT_ZONE -> 90;
            default -> Double.NaN;
        };
    }
}
